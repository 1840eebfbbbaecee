#pragma once
// What a project file holds besides the scans' points (docs/formats/project.md). Pure values.
// Stages that come later (detection, fitting, review) store their results as typed JSON
// documents, so the file format need not change each time their structures grow.
#include "core/geometry/Scan.h"
#include "core/registration/PickRegistration.h"
#include "core/rfid/TagRecord.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace scantag::project {

// The ScanTag magic in the SQLite header's application_id field: "STAG" as a big-endian int.
inline constexpr std::int32_t kApplicationId = 0x53544147;
// PRAGMA user_version of files this build writes.
inline constexpr int kSchemaVersion = 1;

// A fiducial target as the operator sees it: renamed for display, or excluded from solves.
struct Target {
    std::string id;          // as in the picks, e.g. "T1"
    std::string displayName; // empty: show the id
    bool excluded = false;
    bool operator==(const Target&) const = default;
};

struct RegisteredPose {
    std::string scan;
    std::optional<Eigen::Isometry3d> worldFromScan; // nullopt: not registered (reason says why)
    std::string reason;
};

// One solve: which method, its per-scan poses and per-target residuals.
struct RegistrationRecord {
    std::int64_t id = 0; // assigned on save
    std::string label;   // e.g. "picks, 3 scans"
    std::string method;  // e.g. "pick-chain"
    double rmsM = 0;
    std::vector<RegisteredPose> poses;
    std::vector<registration::TargetReport> targets;
};

// A detected element, a manual correction of one, or a fitted object: typed JSON.
struct JsonRecord {
    std::int64_t id = 0;     // caller-chosen, unique in its table
    std::string type;        // e.g. "wall", "opening", "table"
    std::string json;        // must parse as JSON (checked on save and load)
    bool operator==(const JsonRecord&) const = default;
};
struct Correction {
    std::int64_t id = 0;        // order of application
    std::int64_t elementId = 0; // the detected element it corrects
    std::string type;           // e.g. "move-wall", "delete-opening"
    std::string json;
    bool operator==(const Correction&) const = default;
};

enum class Decision { Pending, Accepted, Rejected };
std::string_view toString(Decision d);
struct ReviewDecision {
    std::int64_t objectId = 0;
    Decision decision = Decision::Pending;
    std::string note;
    bool operator==(const ReviewDecision&) const = default;
};

// An opaque undo-stack checkpoint written by the GUI; sequence orders them.
struct UndoCheckpoint {
    std::int64_t sequence = 0;
    std::string label; // the command's readable name, e.g. "Rename target T3"
    std::string data;  // bytes, not text
    bool operator==(const UndoCheckpoint&) const = default;
};

// A scan as stored, without its points.
struct ScanInfo {
    std::string name;
    std::string sourcePath;
    std::string sourceChecksum; // "xxh64:..." or empty when the source was not checksummed
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
    Eigen::Vector3d scannerOrigin = Eigen::Vector3d::Zero();
    std::uint64_t pointCount = 0;
    std::vector<std::string> fields; // "xyz", "intensity", "rgb", "normals", "grid"
    int gridRows = 0, gridCols = 0;
    std::uint64_t storedBytes = 0; // compressed point data
};

struct ProjectSummary {
    std::string file;
    int schemaVersion = 0;
    std::size_t scans = 0;
    std::uint64_t points = 0;
    std::uint64_t pointBytes = 0; // compressed point data in the file
    std::size_t picks = 0, targets = 0, registrations = 0, tags = 0, corrections = 0, reviewDecisions = 0,
                parameterSets = 0, undoCheckpoints = 0;
    std::map<std::string, std::size_t> elementsByType, objectsByType;
};

// Everything a project holds, for whole-project saves (one transaction) and loads.
// Scans are shared and immutable, so a session's 20 M-point scans go to a save (on a worker
// thread) without a copy, and a loaded project's scans are handed to the session as they are.
struct ProjectContent {
    std::map<std::string, std::string> metadata;
    std::vector<std::shared_ptr<const Scan>> scans;
    std::map<std::string, std::string> sourceChecksums; // by scan name
    // By scan name: the pose to store instead of the scan's own worldFromScan (the GUI keeps
    // solved poses beside its immutable scans). Empty after a load: the scans carry the poses.
    std::map<std::string, Eigen::Isometry3d> poses;
    std::vector<registration::Pick> picks;
    std::vector<Target> targets;
    std::vector<RegistrationRecord> registrations;
    std::vector<rfid::TagRecord> tags;
    std::vector<JsonRecord> elements;
    std::vector<Correction> corrections;
    std::vector<JsonRecord> fittedObjects;
    std::vector<ReviewDecision> reviewDecisions;
    std::map<std::string, std::string> parameterSets; // name -> ParameterSet::toJson()
    std::vector<UndoCheckpoint> undoCheckpoints;
};

// How saveAll treats scans the file already holds.
struct SaveOptions {
    // Names of scans whose points the file already holds exactly (the caller saved or loaded these
    // very immutable scans to or from this file): only their row (pose, source, order) is
    // rewritten. A name whose stored point count or fields differ is saved in full.
    std::set<std::string> pointsUnchanged;
};

} // namespace scantag::project
