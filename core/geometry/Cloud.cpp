#include "core/geometry/Cloud.h"

#include <algorithm>
#include <cstdint>

namespace scantag {

std::size_t GridLayout::validCount() const {
    return std::size_t(std::count_if(cellToPoint.begin(), cellToPoint.end(), [](std::int32_t i) { return i >= 0; }));
}

// No transparent-huge-page advice here: it once halved first-touch costs, but with this VM's THP
// defrag mode ("madvise") a fault in an advised range compacts memory synchronously, and once
// memory is fragmented that made PCD loads 1.3-2.3x slower (docs/benchmarks.md, import run 4).
void Cloud::reserve(std::size_t n, bool withIntensity, bool withRgb, bool withNormals) {
    positions.reserve(n);
    if (withIntensity) intensity.reserve(n);
    if (withRgb) rgb.reserve(n);
    if (withNormals) normals.reserve(n);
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
