#include "core/view/LevelOfDetail.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace scantag::view {

std::vector<std::uint32_t> stratifiedSubset(std::size_t pointCount, std::size_t budget, std::uint64_t seed) {
    std::vector<std::uint32_t> out;
    if (budget >= pointCount) {
        out.resize(pointCount);
        std::iota(out.begin(), out.end(), 0u);
        return out;
    }
    out.reserve(budget);
    // mt19937_64's output is specified bit-exactly by the standard (unlike the distributions), and
    // the modulo below is ours, so the subset is the same with every standard library.
    std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
    for (std::size_t k = 0; k < budget; ++k) {
        // Integer stratum bounds [begin, end), exact for any pointCount (no float rounding gaps).
        const std::size_t begin = std::size_t((unsigned __int128)(k) * pointCount / budget);
        const std::size_t end = std::size_t((unsigned __int128)(k + 1) * pointCount / budget);
        const std::size_t width = end - begin; // >= 1 because budget < pointCount
        out.push_back(std::uint32_t(begin + std::size_t(rng() % width)));
    }
    return out;
}

std::vector<std::size_t> splitBudget(std::span<const std::size_t> cloudSizes, std::size_t budget) {
    const std::size_t total = std::accumulate(cloudSizes.begin(), cloudSizes.end(), std::size_t(0));
    std::vector<std::size_t> share(cloudSizes.size(), 0);
    if (total <= budget) {
        std::copy(cloudSizes.begin(), cloudSizes.end(), share.begin());
        return share;
    }
    std::vector<std::pair<unsigned __int128, std::size_t>> remainders; // (remainder, cloud)
    std::size_t assigned = 0;
    for (std::size_t i = 0; i < cloudSizes.size(); ++i) {
        const unsigned __int128 exact = (unsigned __int128)cloudSizes[i] * budget;
        share[i] = std::size_t(exact / total);
        assigned += share[i];
        remainders.emplace_back(exact % total, i);
    }
    // Ties go to the earlier cloud so the split is deterministic.
    std::stable_sort(remainders.begin(), remainders.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; assigned < budget && k < remainders.size(); ++k) {
        const std::size_t i = remainders[k].second;
        if (share[i] < cloudSizes[i]) { ++share[i]; ++assigned; }
    }
    return share;
}

} // namespace scantag::view
