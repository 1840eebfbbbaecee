#pragma once
// Least-squares rigid transform (rotation + translation, no scale) mapping `from` points onto `to`
// points (Umeyama/Horn via SVD). Degenerate configurations are errors, never a pose:
// fewer than 3 pairs, (nearly) collinear points judged by the spread's singular values, duplicate
// points. A reflection is never returned (the SVD sign is corrected, as Umeyama prescribes).
#include "core/base/Result.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace scantag::registration {

struct RigidFit {
    Eigen::Isometry3d toFromFrom = Eigen::Isometry3d::Identity();
    double rmsM = 0;
};

Result<RigidFit> solveRigid(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                            const std::string& subject);

} // namespace scantag::registration
