#pragma once
// What structure detection finds in a room (Valero et al. 2012, §5.1; Adan & Huber 2011):
// floor, ceiling, walls with their occupancy label images, openings, moldings and free-standing
// columns, plus what the RFID tags confirmed or changed. World frame, metres, z up. Plain values.
#include "core/geometry/Cloud.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scantag::structure {

struct HorizontalPlane {
    double z = 0;          // height at the centroid of the fitted points
    Eigen::Vector2d centroidXY = Eigen::Vector2d::Zero(); // where z was taken
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // least-squares normal, pointing up
    double rmsM = 0;       // RMS distance of the fitted points
    std::size_t points = 0;
    std::string tag;       // EPC of the matched floor/ceiling tag, empty if none

    // Height of q above the fitted plane (negative below it). Scans from an unlevelled rig tilt the
    // floor and ceiling by a degree or more, 17 cm over a 10 m room (PCL's room_scan1), which a
    // band about the flat height z would cut through.
    double heightAbove(const Eigen::Vector3d& q) const {
        return normal.dot(q - Eigen::Vector3d(centroidXY.x(), centroidXY.y(), z));
    }
};

// One cell per cellM x cellM square of the wall's room-facing plane: u along the wall from its
// start, v up from the floor. Row 0 is the floor row.
enum class CellLabel : std::uint8_t { Unseen = 0, Empty = 1, Occupied = 2, Occluded = 3 };

struct LabelImage {
    int cols = 0, rows = 0;
    double cellM = 0.02;
    std::vector<CellLabel> cells; // rows * cols, row-major, row 0 at the floor
    CellLabel at(int col, int row) const { return cells[std::size_t(row) * cols + col]; }
    std::size_t count(CellLabel l) const;
};

struct Wall {
    std::string id;                   // W1.. in polygon order (counter-clockwise)
    Eigen::Vector2d start, end;       // room-facing surface line in plan; room on the left
    Eigen::Vector4d plane;            // unit normal into the room: a x + b y + d = 0, c = 0
    double heightM = 0;               // ceiling - floor
    double rmsM = 0;                  // RMS point distance of the final fit
    std::size_t points = 0;
    LabelImage labels;
    std::string tag;                  // EPC of the matched wall tag, empty if none
    std::optional<double> taggedLengthM; // the matched tag's length
};

enum class OpeningKind { Door, Window, Hole };
std::string_view toString(OpeningKind k); // "door", "window", "hole"

struct Opening {
    std::string id;                   // O1..
    std::string wall;                 // Wall::id
    OpeningKind kind = OpeningKind::Door;
    double u0 = 0, u1 = 0;            // along the wall from its start, metres
    double z0 = 0, z1 = 0;            // above the floor (z0 = sill height; 0 for doors)
    // Which edges are bounded by wall surface (true) rather than by occlusion (false, the edge
    // may lie further out: a curtain, a wardrobe in front).
    bool firmLeft = true, firmRight = true, firmBottom = true, firmTop = true;
    // The extent of the cells actually seen through; equals [u0, u1] x [z0, z1] at firm edges and
    // lies inside it at soft ones, so the true size is between the two.
    double seenU0 = 0, seenU1 = 0, seenZ0 = 0, seenZ1 = 0;
    double depthBehindM = 0;          // median distance behind the wall plane of points seen through
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // world, on the wall plane
    double widthM() const { return u1 - u0; }
    double heightM() const { return z1 - z0; }
    std::string tag;
};

// An opening's centre follows its rectangle: on the wall's line, halfway up (floorZ: the floor's
// height, which the rectangle's z are measured from).
void placeOpening(Opening& o, const Wall& w, double floorZ);

// A molding is a strip standing proud of a wall: a skirting board along the floor, a crown molding
// along the ceiling, or an architrave framing an opening (Valero et al. 2011, ref. [29] of 000).
enum class MoldingKind { Skirting, Crown, Architrave };
std::string_view toString(MoldingKind k); // "skirting", "crown", "architrave"
std::optional<MoldingKind> parseMoldingKind(std::string_view name); // the inverse; nullopt for any other name

struct Molding {
    std::string id;                   // M1..
    MoldingKind kind = MoldingKind::Skirting;
    std::string wall;                 // Wall::id
    std::string opening;              // Opening::id an architrave frames, empty otherwise
    // Outer rectangle on the wall, in the wall's (u, z above floor) frame. An architrave's inner
    // edge is the opening's rectangle.
    double u0 = 0, u1 = 0, z0 = 0, z1 = 0;
    double profileM = 0;              // skirting / crown: height; architrave: face width
    double depthM = 0;                // how far it stands proud of the wall plane
    double lengthM = 0;               // run along its centre line (all sides of an architrave)
    // Of lengthM, how much was not seen at the run's ends (hidden behind furniture, assumed to go
    // on to the corner or the next opening): the true length lies in [lengthM - hiddenM, lengthM].
    double hiddenM = 0;
    std::string tag;
};

enum class ColumnKind { Cylinder, Square };
std::string_view toString(ColumnKind k); // "cylinder", "square"

struct Column {
    std::string id;                   // C1..
    ColumnKind kind = ColumnKind::Cylinder;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double sizeM = 0;                 // diameter or side
    double yawDeg = 0;                // square: rotation of a side from world x
    double rmsM = 0;
    std::string tag;
};

// One line per element and tag: what the tags confirmed, changed or could not place.
struct TagOutcome {
    std::string epc;
    std::string element;              // "wall", "opening", "molding", "column", "floor", "ceiling"
    std::string matched;              // element id, empty when unmatched
    std::string status;               // "matched", "unmatched", "count-mismatch", "ignored"
    std::string change;               // human-readable: "width 0.842 -> 0.850 m"
};

// Per point of StructureResult::cloud: what the point was explained by.
enum class PointUse : std::uint8_t { Free = 0, Floor, Ceiling, Wall, Column, Outside };

struct StageTimes {
    double preprocessS = 0, voxelS = 0, outliersS = 0; // preprocess = voxel + outliers
    double floorCeilingS = 0, wallsS = 0, labellingS = 0, openingsS = 0, openingEdgesS = 0, moldingsS = 0, columnsS = 0, tagsS = 0;
    double totalS() const { return preprocessS + floorCeilingS + wallsS + labellingS + openingsS + openingEdgesS + moldingsS + columnsS + tagsS; }
};

struct StructureResult {
    HorizontalPlane floor, ceiling;
    std::vector<Eigen::Vector2d> polygon;  // room polygon, counter-clockwise
    std::vector<Wall> walls;
    std::vector<Opening> openings;
    std::vector<Molding> moldings;
    std::vector<Column> columns;
    std::vector<TagOutcome> tags;
    // The merged, downsampled, outlier-free cloud in the world frame and what each point is.
    Cloud cloud;
    std::vector<PointUse> use;
    std::size_t inputPoints = 0;
    StageTimes times;
};

// placeOpening on the result's wall of that id and its floor (nothing if the wall is not there).
void placeOpening(Opening& o, const StructureResult& r);

} // namespace scantag::structure
