#include "core/view/RobustBounds.h"

#include "core/view/Colouring.h"

namespace scantag::view {

Eigen::AlignedBox3d robustBounds(const Cloud& cloud, double lowFraction, double highFraction) {
    if (cloud.empty()) return Eigen::AlignedBox3d();
    // robustRange samples at most ~1M values itself; strided copies keep this pass cheap as well.
    constexpr std::size_t kMaxSamples = std::size_t(1) << 18;
    const std::size_t stride = std::max<std::size_t>(1, cloud.size() / kMaxSamples);
    std::vector<float> axis[3];
    for (auto& a : axis) a.reserve(cloud.size() / stride + 1);
    for (std::size_t i = 0; i < cloud.size(); i += stride)
        for (int k = 0; k < 3; ++k) axis[k].push_back(cloud.positions[i][k]);
    Eigen::Vector3d lo, hi;
    for (int k = 0; k < 3; ++k) {
        const ValueRange r = robustRange(axis[k], lowFraction, highFraction);
        lo[k] = r.low;
        hi[k] = r.high;
    }
    // Quantiles clip the bulk's own edges (walls are thin tails of the distribution), so widen by a
    // tenth of the span, but never past the true extent.
    const Eigen::AlignedBox3d full = cloud.bounds();
    const Eigen::Vector3d margin = 0.1 * (hi - lo);
    lo = (lo - margin + cloud.origin).cwiseMax(full.min());
    hi = (hi + margin + cloud.origin).cwiseMin(full.max());
    return Eigen::AlignedBox3d(lo, hi);
}

} // namespace scantag::view
