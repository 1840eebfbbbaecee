#include "core/geometry/Cloud.h"

#include <algorithm>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace scantag {

std::size_t GridLayout::validCount() const {
    return std::size_t(std::count_if(cellToPoint.begin(), cellToPoint.end(), [](std::int32_t i) { return i >= 0; }));
}

namespace {

// Large attribute arrays are first touched while a reader fills them, and first-touch page faults
// dominate load times in our VMs (docs/benchmarks.md); 2 MiB pages take 512 times fewer faults.
// Only whole huge pages inside the untouched capacity are advised; a hint, never a requirement.
template <typename T>
void adviseHugePages(const std::vector<T>& v) {
#if defined(__linux__)
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const std::size_t bytes = v.capacity() * sizeof(T);
    if (bytes < 4 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(v.data()) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)v;
#endif
}

} // namespace

void Cloud::reserve(std::size_t n, bool withIntensity, bool withRgb, bool withNormals) {
    const bool fresh = positions.capacity() < n;
    positions.reserve(n);
    if (withIntensity) intensity.reserve(n);
    if (withRgb) rgb.reserve(n);
    if (withNormals) normals.reserve(n);
    if (fresh && positions.empty()) {
        adviseHugePages(positions);
        if (withIntensity) adviseHugePages(intensity);
        if (withRgb) adviseHugePages(rgb);
        if (withNormals) adviseHugePages(normals);
    }
}

Eigen::AlignedBox3d Cloud::bounds() const {
    Eigen::AlignedBox3f box;
    for (const auto& p : positions) box.extend(p);
    if (box.isEmpty()) return Eigen::AlignedBox3d();
    return Eigen::AlignedBox3d(box.min().cast<double>() + origin, box.max().cast<double>() + origin);
}

std::vector<std::string> Cloud::fieldNames() const {
    std::vector<std::string> f{"x", "y", "z"};
    if (hasIntensity()) f.push_back("intensity");
    if (hasRgb()) f.push_back("rgb");
    if (hasNormals()) f.push_back("normals");
    return f;
}

Status Cloud::validate(const std::string& subject) const {
    const std::size_t n = size();
    auto bad = [&](const std::string& what) { return makeError(ErrorCode::Internal, subject + ": " + what); };
    if (hasIntensity() && intensity.size() != n) return bad("intensity array length differs from point count");
    if (hasRgb() && rgb.size() != n) return bad("rgb array length differs from point count");
    if (hasNormals() && normals.size() != n) return bad("normal array length differs from point count");
    if (!grid.empty()) {
        if (grid.rows < 0 || grid.cols < 0 || grid.cellToPoint.size() != std::size_t(grid.rows) * grid.cols)
            return bad("grid size differs from rows x cols");
        std::vector<bool> seen(n, false);
        for (std::int32_t idx : grid.cellToPoint) {
            if (idx < 0) continue;
            if (std::size_t(idx) >= n) return bad("grid cell points past the end of the cloud");
            if (seen[idx]) return bad("two grid cells point at the same point");
            seen[idx] = true;
        }
    }
    return {};
}

} // namespace scantag
