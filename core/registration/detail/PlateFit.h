#pragma once
// Private to core/registration: the pieces that the planar target fits (disc, checkerboard) share:
// the points near a click, a robust plane through them, Otsu's brightness split, and the in-plane
// frame around the click.
#include "core/geometry/Cloud.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace scantag::registration::detail {

// Indices of the points within radiusM of `click` (scan frame). A linear pass is a few milliseconds
// even on million-point scans, and a click is a one-off, so no index is built for it.
std::vector<std::size_t> pointsNear(const Cloud& cloud, const Eigen::Vector3d& click, double radiusM);

struct PlaneFit {
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
    double rmsM = 0;
    std::vector<std::size_t> inliers; // indices into the points given
};
// Iteratively reweighted (Tukey, cut-off cutM) PCA plane; inliers within cutM / 2.
PlaneFit robustPlane(const std::vector<Eigen::Vector3d>& pts, double cutM);

// Otsu's threshold over 128 bins between the extremes.
double otsu(const std::vector<float>& v);

// "12.3 mm" for messages.
std::string mm(double m);

} // namespace scantag::registration::detail
