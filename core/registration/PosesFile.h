#pragma once
// Reading poses.json (schema scantag.poses/1, docs/formats/registration-report.md), the file
// `scantag-cli register --out` writes, so later stages (`detect --poses`) can place the scans.
// Errors: IoError (file), MalformedFile naming the file and the field (bad JSON, wrong schema,
// a pose that is not rigid, a duplicate name). Never throws.
#include "core/base/Result.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::registration {

struct PoseEntry {
    std::string name;
    std::optional<Eigen::Isometry3d> worldFromScan; // empty: the scan was not registered
    std::string reason;                              // why not, when unregistered
};

Result<std::vector<PoseEntry>> parsePosesJson(const std::string& text, const std::string& fileName);
Result<std::vector<PoseEntry>> readPosesJson(const std::filesystem::path& file);

} // namespace scantag::registration
