#include "core/registration/detail/SphereModel.h"

#include "core/registration/detail/PointSearch.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::registration::detail {

bool sphereThrough3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double r,
                    const Eigen::Vector3d& viewpoint, Eigen::Vector3d& centre) {
    const Eigen::Vector3d ab = b - a, ac = c - a;
    const Eigen::Vector3d n = ab.cross(ac);
    const double n2 = n.squaredNorm();
    // Triangles with sides under a tenth of r or nearly degenerate give centres dominated by noise.
    if (n2 < 1e-4 * r * r * r * r) return false;
    const Eigen::Vector3d circ = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n2);
    const double rho2 = (circ - a).squaredNorm();
    if (rho2 > r * r) return false;
    const double h = std::sqrt(r * r - rho2);
    const Eigen::Vector3d un = n / std::sqrt(n2);
    const Eigen::Vector3d c1 = circ + h * un, c2 = circ - h * un;
    centre = (c1 - viewpoint).squaredNorm() >= (c2 - viewpoint).squaredNorm() ? c1 : c2;
    return true;
}

SphereRefinement refineSphere(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d centre, double r, double tukeyM,
                              int maxIterations, const Eigen::Vector3d& viewpoint) {
    for (int it = 0; it < maxIterations; ++it) {
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for (const auto& p : pts) {
            const Eigen::Vector3d d = p - centre;
            const double dist = d.norm();
            if (dist < 1e-9) continue;
            const double res = dist - r;
            const double w = tukeyWeight(res, tukeyM);
            if (w == 0) continue;
            const Eigen::Vector3d j = -d / dist; // d res / d centre
            h.noalias() += w * j * j.transpose();
            g.noalias() += w * j * res;
        }
        if (h.determinant() < 1e-12) break;
        const Eigen::Vector3d step = -h.ldlt().solve(g);
        centre += step;
        if (step.norm() < 1e-7) break;
    }
    SphereRefinement out{centre, 0, 0, 0};
    double ss = 0, range = 0;
    for (const auto& p : pts) {
        const double res = (p - centre).norm() - r;
        if (tukeyWeight(res, tukeyM) == 0) continue;
        ss += res * res;
        range += (p - viewpoint).norm();
        ++out.inliers;
    }
    if (out.inliers) {
        out.rmsM = std::sqrt(ss / double(out.inliers));
        out.meanRangeM = range / double(out.inliers);
    }
    return out;
}

double planeRmsOfShell(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& centre, double r, double tukeyM) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    std::size_t n = 0;
    for (const auto& p : pts) {
        if (std::abs((p - centre).norm() - r) >= tukeyM) continue;
        const Eigen::Vector3d q = p - centre; // centred for conditioning
        sum += q;
        outer += q * q.transpose();
        ++n;
    }
    if (n < 3) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d mean = sum / double(n);
    const Eigen::Matrix3d cov = outer / double(n) - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    return std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
}

} // namespace scantag::registration::detail
