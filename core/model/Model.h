#pragma once
// The semantic model of a surveyed room as the pipeline fills it in, and its model.json form
// (schema "scantag.model/1", documented in docs/formats/model-json.md). Stages that have not run
// are absent (std::nullopt / empty) and are left out of the JSON; nothing is ever made up.
#include "core/base/Result.h"
#include "core/model/StructureSection.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::model {

struct ScanEntry {
    std::string name;                 // read: defaults to the file's stem
    std::string file;                 // as written: absolute, or relative to model.json's folder
    std::optional<std::size_t> points;
    std::optional<Eigen::Isometry3d> worldFromScan; // absent: keep the pose the scan file gives
};

struct TargetResidual {
    std::string id;
    double residualM = 0;             // RMS distance of the target's observations from their mean, in world
    bool rejected = false;
};

// Per-scan registration quality (absent fields: not computed, e.g. no network adjustment or no ICP).
struct ScanRegistration {
    std::string name;
    bool registered = false;
    std::optional<double> sigmaTranslationM;  // 1-sigma of the scanner position (norm over axes)
    std::optional<double> sigmaRotationDeg;   // 1-sigma of the rotation (norm over axes)
    struct Icp {
        double fitness = 0, inlierRmseM = 0, shiftM = 0, rotationDeg = 0;
        int iterations = 0;
    };
    std::optional<Icp> icp;
    std::string note;                         // why not registered, or the ICP warning
};

struct RegistrationSummary {
    double rmsM = 0;
    std::vector<TargetResidual> targets;
    std::string method;                       // "greedy" or "network"; empty in older files
    std::vector<ScanRegistration> scans;      // empty in older files
};

// The run's canonical tag table (docs/formats/tags-csv.md), copied next to model.json by
// `scantag-cli run --tags`. Only a reference: the records stay in the CSV, which is their one home.
struct TagTableRef {
    std::string file;                 // as written: absolute, or relative to model.json's folder
    std::optional<std::size_t> count; // number of tags the run wrote; a reader may warn on a mismatch
};

struct Model {
    std::vector<ScanEntry> scans;
    std::optional<RegistrationSummary> registration;
    std::optional<TagTableRef> tags;
    std::optional<StructureSection> structure; // "structure": floor, ceiling, walls, openings, columns
    // Read only: scan entries (and a tags entry) that could not be used, each naming the file and
    // the entry. They are skipped so that one broken entry never drops the others.
    std::vector<Error> problems;
};

inline constexpr const char* kModelSchema = "scantag.model/1";

// Pretty-printed JSON text.
std::string toJson(const Model& model);
// Parses model.json text. `subject` (usually the file name) prefixes error messages. Fails only when
// the document as a whole is unusable (not JSON, wrong schema, no scans array); bad scan entries
// go to Model::problems, and so does an unusable "tags" entry (the scans are still worth opening
// without their tags). Unknown keys are ignored, so newer stages don't break readers.
Result<Model> fromJson(const std::string& text, const std::string& subject);

// `path` is a model.json or a folder holding one. Errors: NotFound, IoError, MalformedFile,
// UnsupportedFormat (another schema), each naming the file.
Result<Model> readModelFile(const std::filesystem::path& path);
// The model.json beside which relative scan paths resolve, for a file or folder argument.
std::filesystem::path modelFileFor(const std::filesystem::path& path);
// A file named in model.json as a usable path: absolute as is, relative against model.json's folder.
std::filesystem::path resolveModelPath(const std::filesystem::path& modelFile, const std::string& file);
std::filesystem::path resolveScanFile(const std::filesystem::path& modelFile, const ScanEntry& entry);
// Atomic (core/base OutputFile: FILE.partial, then a rename), so a crash never leaves a
// half-written model.json. Errors: IoError naming the file.
Status writeModelFile(const std::filesystem::path& file, const Model& model);

} // namespace scantag::model
