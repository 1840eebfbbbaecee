#pragma once
// The simulated scene: a furnished room (world frame = room frame, z up, floor at z = 0) with its
// ground truth, the primitives that realise it for ray casting, and the scanner set-ups.
// Produced by makeScene (SceneGenerator.h); a plain value, safe to share as const between threads.
#include "core/geometry/SphereTarget.h"
#include "core/sim/Primitive.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace scantag::sim {

enum class RoomLayout { Rectangular, LShaped, Skewed };

std::string_view toString(RoomLayout layout); // "rect", "L", "skew"

struct SceneOptions {
    std::uint64_t seed = 1;
    RoomLayout layout = RoomLayout::Rectangular;
    int scannerCount = 3;          // 2..4
    bool furnished = true;         // false: walls, openings, targets and scanners only
    int targetCount = 5;           // 4..8; the first four are placed where every scanner sees them
    // Skirting boards, crown moldings and architraves. Drawn from a random source of their own, so
    // a scene with moldings is the same scene as without, plus the moldings.
    bool moldings = false;
};

// One tag as it would be read from the RFID reader; rssi etc. are simulated from the reader
// carried on the nearest scanner set-up.
struct TagRecord {
    std::string epc;               // 24 hex digits, SGTIN-96
    std::string element;           // wall, floor, ceiling, opening, molding, column, table, wardrobe, chair, sofa
    std::string kind;              // door|window|hole (opening), door|window|wall (molding), cylinder|square (column), chair, sofa
    double lengthM = -1, widthM = -1, heightM = -1, depthM = -1; // negative: does not apply
    double areaM2 = -1, volumeM3 = -1, legLengthM = -1, legSeparationM = -1;
    int openings = -1;
    Rgb8 colour{0, 0, 0};
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); // where the tag is stuck, world metres
    std::string label;             // the ground-truth id it belongs to: "W1", "O2", "F3", "FLOOR"
    double rssiDbm = 0;
    int antenna = 1;
    int readCount = 0;
};

struct WallSpec {
    std::string id;                // W1..Wn, in polygon order
    Eigen::Vector2d start, end;    // room-facing surface line in plan; the room is on the left
    double heightM = 0;
    double thicknessM = 0;
    Eigen::Vector4d plane;         // a x + b y + c z + d = 0, unit normal pointing into the room
    Rgb8 colour{0, 0, 0};
    std::vector<std::string> openings;
    std::string tag;               // EPC
};

enum class OpeningType { Door, Window, Hole };
std::string_view toString(OpeningType type);

struct OpeningSpec {
    std::string id;                // O1..
    std::string wall;              // W id
    OpeningType type = OpeningType::Door;
    bool open = true;              // doors: open onto the corridor or closed by a leaf
    double offsetM = 0;            // centre of the opening along the wall from its start
    Eigen::Vector3d centre;        // centre of the opening rectangle on the wall's room-facing plane
    double widthM = 0, heightM = 0, sillM = 0;
    Rgb8 colour{0, 0, 0};
    std::string tag;
};

// A strip standing proud of a wall: skirting (along the floor), crown (along the ceiling) or
// architrave (framing an opening). A straight run is one box; an architrave is its sides' boxes.
struct MoldingSpec {
    std::string id;                // M1..
    std::string kind;              // skirting|crown|architrave
    std::string wall;              // W id
    std::string opening;           // O id an architrave frames, empty otherwise
    double u0 = 0, u1 = 0, z0 = 0, z1 = 0; // outer rectangle on the wall: along it from its start, above the floor
    double profileM = 0;           // skirting / crown height; architrave face width
    double depthM = 0;             // proud of the wall's room-facing plane
    double lengthM = 0;            // run along the centre line (all sides of an architrave)
    Rgb8 colour{0, 0, 0};
    std::string tag;
};

struct FurnitureSpec {
    std::string id;                // F1..
    std::string type;              // table|wardrobe|chair|sofa|column|box
    std::string kind;              // chair: four_legs|star_base; column: cylinder|square
    Eigen::Vector3d centre;        // centre of the bounding box (z = height / 2 for floor-standing)
    double yawDeg = 0;             // rotation of the width axis from world x
    Eigen::Vector3d dimsM;         // width (local x), depth (local y), height
    Rgb8 colour{0, 0, 0};
    std::string tag;               // empty for untagged clutter boxes
    // Type-specific truth, negative when it does not apply.
    double topHeightM = -1, topAreaM2 = -1;     // table
    double legLengthM = -1, legSeparationM = -1; // chair
    double seatAreaM2 = -1, volumeM3 = -1;       // sofa
};

struct DecorSpec {
    std::string id;                // P1.. (posters), C1 (curtain)
    std::string type;              // poster|curtain
    std::string wall;
    Eigen::Vector3d centre;        // world
    double widthM = 0, heightM = 0;
    double standoffM = 0;          // distance in front of the wall's room-facing plane
    Rgb8 colour{0, 0, 0};
};

struct TargetSpec {
    std::string id;                // T1..
    Eigen::Vector3d centre;
    double radiusM = kSphereTargetRadiusM;
    std::string mount;             // wall|stand
};

struct ScannerSpec {
    std::string name;              // scan_00..
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity(); // yaw + translation only
    double yawDeg = 0;
};

struct SceneSpec {
    SceneOptions options;
    double floorZ = 0, ceilingZ = 0, wallThicknessM = 0.15;
    std::vector<Eigen::Vector2d> roomPolygon; // inner polygon, counter-clockwise
    std::vector<WallSpec> walls;
    std::vector<OpeningSpec> openings;
    std::vector<MoldingSpec> moldings;
    std::vector<FurnitureSpec> furniture;
    std::vector<DecorSpec> decor;
    std::vector<TargetSpec> targets;
    std::vector<ScannerSpec> scanners;
    std::string floorTag, ceilingTag;
    double floorAreaM2 = 0;
    std::string corridorWall;       // W id the open door leads from, empty if none
    double outdoorGroundZ = 0;
    std::vector<TagRecord> tags;    // one per wall, floor, ceiling, opening and tagged furniture
    std::vector<Primitive> primitives;
};

} // namespace scantag::sim
