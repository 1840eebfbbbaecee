#pragma once
// Private to core/registration: the known-radius sphere model shared by snapping and proposals.
#include <Eigen/Core>

#include <vector>

namespace scantag::registration::detail {

// The centre of the sphere of radius r through a, b, c that lies farther from `viewpoint` than the
// triangle (a scanner only sees the cap facing it). False when no such sphere exists or the triangle is
// too thin to define one.
bool sphereThrough3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double r,
                    const Eigen::Vector3d& viewpoint, Eigen::Vector3d& centre);

struct SphereRefinement {
    Eigen::Vector3d centre;
    double rmsM = 0;         // RMS of |p - c| - r over the inliers
    std::size_t inliers = 0; // points with a non-zero Tukey weight
    double meanRangeM = 0;   // mean distance of the inliers from the viewpoint
};
// Gauss-Newton on the radial residual with Tukey weights (cut-off tukeyM), known radius.
SphereRefinement refineSphere(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d centre, double r, double tukeyM,
                              int maxIterations, const Eigen::Vector3d& viewpoint);

// RMS distance from their best-fitting plane of the points within tukeyM of the sphere's shell
// (infinity with fewer than 3): small when the "sphere" is a flat patch it touches.
double planeRmsOfShell(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& centre, double r, double tukeyM);

} // namespace scantag::registration::detail
