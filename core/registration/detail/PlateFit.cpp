#include "core/registration/detail/PlateFit.h"

#include "core/registration/detail/PointSearch.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scantag::registration::detail {

std::vector<std::size_t> pointsNear(const Cloud& cloud, const Eigen::Vector3d& click, double radiusM) {
    std::vector<std::size_t> out;
    const Eigen::Vector3f q = (click - cloud.origin).cast<float>();
    const float r2 = float(radiusM * radiusM);
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if ((cloud.positions[i] - q).squaredNorm() <= r2) out.push_back(i);
    return out;
}

PlaneFit robustPlane(const std::vector<Eigen::Vector3d>& pts, double cutM) {
    std::vector<double> w(pts.size(), 1.0);
    PlaneFit f;
    for (int it = 0; it < 8; ++it) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        double sw = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) { mean += w[i] * pts[i]; sw += w[i]; }
        if (sw <= 0) break;
        mean /= sw;
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (std::size_t i = 0; i < pts.size(); ++i) cov += w[i] * (pts[i] - mean) * (pts[i] - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
        f.point = mean;
        f.normal = es.eigenvectors().col(0);
        for (std::size_t i = 0; i < pts.size(); ++i) w[i] = tukeyWeight(f.normal.dot(pts[i] - mean), cutM);
    }
    double ss = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double d = f.normal.dot(pts[i] - f.point);
        if (std::abs(d) < 0.5 * cutM) { f.inliers.push_back(i); ss += d * d; }
    }
    f.rmsM = f.inliers.empty() ? 0 : std::sqrt(ss / double(f.inliers.size()));
    return f;
}

double otsu(const std::vector<float>& v) {
    if (v.empty()) return 0;
    const auto [mnIt, mxIt] = std::minmax_element(v.begin(), v.end());
    const double mn = *mnIt, mx = *mxIt;
    if (mx - mn < 1e-9) return mx;
    constexpr int kBins = 128;
    std::vector<double> hist(kBins, 0);
    for (float x : v) hist[std::size_t(std::min(kBins - 1, int((x - mn) / (mx - mn) * kBins)))] += 1;
    double total = double(v.size()), sumAll = 0;
    for (int b = 0; b < kBins; ++b) sumAll += b * hist[std::size_t(b)];
    double w0 = 0, sum0 = 0, bestVar = -1;
    int bestBin = 0;
    for (int b = 0; b < kBins; ++b) {
        w0 += hist[std::size_t(b)];
        sum0 += b * hist[std::size_t(b)];
        if (w0 == 0 || w0 == total) continue;
        const double m0 = sum0 / w0, m1 = (sumAll - sum0) / (total - w0);
        const double var = w0 * (total - w0) * (m0 - m1) * (m0 - m1);
        if (var > bestVar) { bestVar = var; bestBin = b; }
    }
    return mn + (bestBin + 1) * (mx - mn) / kBins;
}

std::string mm(double m) {
    std::ostringstream os;
    os.precision(3);
    os << m * 1000 << " mm";
    return os.str();
}

} // namespace scantag::registration::detail
