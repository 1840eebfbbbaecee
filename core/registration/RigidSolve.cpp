#include "core/registration/RigidSolve.h"

#include <Eigen/SVD>

#include <cmath>
#include <sstream>

namespace scantag::registration {

namespace {
// Ratio of the 2nd to the 1st singular value of the centred points: ~0 means collinear.
double collinearity(const std::vector<Eigen::Vector3d>& pts) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= double(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov);
    const auto s = svd.singularValues();
    return s(0) <= 0 ? 0 : std::sqrt(s(1) / s(0));
}
} // namespace

Result<RigidFit> solveRigid(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                            const std::string& subject) {
    if (from.size() != to.size())
        return makeError(ErrorCode::InvalidArgument, subject + ": point lists differ in length");
    if (from.size() < 3)
        return makeError(ErrorCode::Degenerate, subject + ": " + std::to_string(from.size()) +
                                                    " common targets; a rigid pose needs at least 3");
    for (std::size_t i = 0; i < from.size(); ++i)
        for (std::size_t j = i + 1; j < from.size(); ++j)
            if ((from[i] - from[j]).norm() < 1e-6 || (to[i] - to[j]).norm() < 1e-6)
                return makeError(ErrorCode::Degenerate, subject + ": targets " + std::to_string(i) + " and " +
                                                            std::to_string(j) + " are at the same place");
    // 2% spread ratio: a 10 m baseline with targets within 20 cm of its line cannot fix the roll.
    constexpr double kMinSpreadRatio = 0.02;
    const double c = std::min(collinearity(from), collinearity(to));
    if (c < kMinSpreadRatio) {
        std::ostringstream os;
        os << subject << ": targets are (nearly) collinear (spread ratio " << c << " < " << kMinSpreadRatio
           << "); add a target off their line";
        return makeError(ErrorCode::Degenerate, os.str());
    }
    const std::size_t n = from.size();
    Eigen::Matrix3Xd a(3, n), b(3, n);
    for (std::size_t i = 0; i < n; ++i) { a.col(Eigen::Index(i)) = from[i]; b.col(Eigen::Index(i)) = to[i]; }
    const Eigen::Vector3d ma = a.rowwise().mean(), mb = b.rowwise().mean();
    const Eigen::Matrix3d h = (b.colwise() - mb) * (a.colwise() - ma).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1; // no reflections
    RigidFit fit;
    fit.toFromFrom.linear() = svd.matrixU() * d * svd.matrixV().transpose();
    fit.toFromFrom.translation() = mb - fit.toFromFrom.linear() * ma;
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) ss += (fit.toFromFrom * from[i] - to[i]).squaredNorm();
    fit.rmsM = std::sqrt(ss / double(n));
    return fit;
}

} // namespace scantag::registration
