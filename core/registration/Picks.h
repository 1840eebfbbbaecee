#pragma once
// Target picks: the centre of fiducial `target` as observed in scan `scan`, in that scan's local
// frame. CSV forms (docs/formats/picks-csv.md), one row per pick:
//   `target,scan,x_m,y_m,z_m` (simulator, model), `scan,target,x,y,z` (operator clicks, metres) and
//   `scan,target,row,col` (a cell of an organised scan's grid). `scan` is a name or a 0-based index
//   in command-line order; resolving it is the caller's business.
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
    int row = -1, col = -1; // >= 0: a grid-cell pick; `local` is then filled from the scan's grid
    bool isCell() const { return row >= 0; }
};

// Errors name the file and line; a target picked twice in one scan is an error (ambiguous).
Result<std::vector<Pick>> parsePicksCsv(const std::string& text, const std::string& subject);
Result<std::vector<Pick>> readPicksCsv(const std::filesystem::path& file);

} // namespace scantag::registration
