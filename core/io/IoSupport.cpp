#include "core/io/IoSupport.h"

#include <cmath>

namespace scantag::io::detail {

Eigen::Vector3d chooseOrigin(const Eigen::Vector3d& first) {
    // A float has 24 bits of mantissa: at 1 km its step is 61 µm, at 8 km 0.5 mm. Past 1 km we
    // move the origin so positions stay small.
    constexpr double kLocalLimitM = 1000.0;
    if (!first.allFinite() || first.cwiseAbs().maxCoeff() < kLocalLimitM) return Eigen::Vector3d::Zero();
    return Eigen::Vector3d(std::round(first.x()), std::round(first.y()), std::round(first.z()));
}

std::size_t dropNonFinitePoints(Cloud& cloud, std::size_t from, std::int32_t* slotToPoint) {
    const std::size_t n = cloud.positions.size();
    const bool hasI = cloud.hasIntensity(), hasRgb = cloud.hasRgb(), hasN = cloud.hasNormals();
    std::size_t k = from;
    for (std::size_t i = from; i < n; ++i) {
        if (!cloud.positions[i].allFinite()) continue;
        if (k != i) {
            cloud.positions[k] = cloud.positions[i];
            if (hasI) cloud.intensity[k] = cloud.intensity[i];
            if (hasRgb) cloud.rgb[k] = cloud.rgb[i];
            if (hasN) cloud.normals[k] = cloud.normals[i];
        }
        if (slotToPoint) slotToPoint[i - from] = std::int32_t(k);
        ++k;
    }
    cloud.positions.resize(k);
    if (hasI) cloud.intensity.resize(k);
    if (hasRgb) cloud.rgb.resize(k);
    if (hasN) cloud.normals.resize(k);
    return n - k;
}

} // namespace scantag::io::detail
