#pragma once
// Target picks: the centre of fiducial `target` as observed in scan `scan`, in that scan's local
// frame. CSV form (docs/formats/picks-csv.md): header `target,scan,x_m,y_m,z_m`, one row per pick.
#include "core/base/Result.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace scantag::registration {

struct Pick {
    std::string target; // e.g. "T1"
    std::string scan;   // scan name, e.g. "scan_00"
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
};

// Errors name the file and line; a target picked twice in one scan is an error (ambiguous).
Result<std::vector<Pick>> parsePicksCsv(const std::string& text, const std::string& subject);
Result<std::vector<Pick>> readPicksCsv(const std::filesystem::path& file);

} // namespace scantag::registration
