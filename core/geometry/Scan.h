#pragma once
// Scan: one scanner set-up. The cloud is in the scanner's local frame; world_from_scan maps it into
// the project's world frame (scan 0's frame after registration, z up).
#include "core/geometry/Cloud.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>

namespace scantag {

struct Scan {
    std::string name;
    std::filesystem::path sourceFile;
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
    Eigen::Vector3d scannerOrigin = Eigen::Vector3d::Zero(); // in the scan's local frame
    Cloud cloud;

    // World position of the scanner, i.e. worldFromScan * scannerOrigin.
    Eigen::Vector3d scannerInWorld() const { return worldFromScan * scannerOrigin; }
};

// Row-major 16 numbers, the form used in model.json and `info` output.
std::array<double, 16> toRowMajor(const Eigen::Isometry3d& pose);
// Rejects non-rigid matrices (|det R - 1| or orthogonality error > 1e-6, last row not 0 0 0 1).
Result<Eigen::Isometry3d> fromRowMajor(const std::array<double, 16>& m, const std::string& subject);

} // namespace scantag
