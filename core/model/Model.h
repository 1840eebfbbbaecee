#pragma once
// The semantic model of a surveyed room as the pipeline fills it in, and its model.json form
// (schema "scantag.model/1", documented in docs/formats/model-json.md). Stages that have not run
// are absent (std::nullopt / empty) and are left out of the JSON; nothing is ever made up.
#include "core/base/Result.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::model {

struct ScanEntry {
    std::string name;
    std::string file;                 // as given, or relative to model.json's folder
    std::size_t points = 0;
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
};

struct TargetResidual {
    std::string id;
    double residualM = 0;             // RMS distance of the target's observations from their mean, in world
    bool rejected = false;
};

struct RegistrationSummary {
    double rmsM = 0;
    std::vector<TargetResidual> targets;
};

struct Model {
    std::vector<ScanEntry> scans;
    std::optional<RegistrationSummary> registration;
};

inline constexpr const char* kModelSchema = "scantag.model/1";

// Pretty-printed JSON text.
std::string toJson(const Model& model);
// Parses model.json text. `subject` (usually the file name) prefixes error messages.
// Unknown keys are kept out of the struct but not an error, so newer stages don't break readers.
Result<Model> fromJson(const std::string& text, const std::string& subject);

Result<Model> readModelFile(const std::filesystem::path& file);
// Atomic: writes FILE.tmp then renames, so a crash never leaves a half-written model.json.
Status writeModelFile(const std::filesystem::path& file, const Model& model);

} // namespace scantag::model
