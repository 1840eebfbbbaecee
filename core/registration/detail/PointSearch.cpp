#include "core/registration/detail/PointSearch.h"

#include "core/geometry/PcaNormal.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace scantag::registration::detail {

Downsampled voxelDownsample(const std::vector<Eigen::Vector3f>& pts, float voxelM) {
    Downsampled out;
    if (voxelM <= 0) {
        out.points = pts;
        out.sourceOfPoint.resize(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) out.sourceOfPoint[i] = std::uint32_t(i);
        return out;
    }
    // 21 bits per axis around a 2^20 offset covers +-10 km at 1 cm, more than any indoor scan.
    const float inv = 1.0f / voxelM;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(pts.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pts.size(), 1 << 14), [&](const auto& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
            const auto& p = pts[i];
            auto cell = [&](float v) {
                const std::int64_t c = std::int64_t(std::floor(v * inv)) + (1 << 20);
                return std::uint64_t(std::clamp<std::int64_t>(c, 0, (1 << 21) - 1));
            };
            keyed[i] = {(cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z()), std::uint32_t(i)};
        }
    });
    tbb::parallel_sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < keyed.size();) {
        std::size_t j = i;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        while (j < keyed.size() && keyed[j].first == keyed[i].first) sum += pts[keyed[j++].second].cast<double>();
        out.points.push_back((sum / double(j - i)).cast<float>());
        out.sourceOfPoint.push_back(keyed[i].second);
        i = j;
    }
    return out;
}

namespace {

Eigen::Vector3f normalOf(const std::vector<Eigen::Vector3f>& pts, const std::uint32_t* idx, std::size_t n,
                         const Eigen::Vector3f& viewpoint, const Eigen::Vector3f& at) {
    Eigen::Vector3f nrm = pcaNormal(pts, idx, n);
    if (nrm.dot(viewpoint - at) < 0) nrm = -nrm;
    return nrm;
}

} // namespace

Eigen::Vector3f pointNormal(const std::vector<Eigen::Vector3f>& pts, const KdIndex& index, int k, const Eigen::Vector3f& viewpoint,
                            std::size_t i) {
    constexpr std::size_t kMax = 128;
    const std::size_t kk = std::size_t(std::clamp(k, 3, int(kMax)));
    std::uint32_t idx[kMax];
    float d2[kMax];
    const std::size_t n = index.knn(pts[i], kk, idx, d2);
    return normalOf(pts, idx, n, viewpoint, pts[i]);
}

bool estimateNormals(const std::vector<Eigen::Vector3f>& pts, const KdIndex& index, int k, const Eigen::Vector3f& viewpoint,
                     std::vector<Eigen::Vector3f>& normals, const TaskContext& ctx) {
    normals.assign(pts.size(), Eigen::Vector3f::Zero());
    std::atomic<bool> stop{false};
    const std::size_t kk = std::size_t(std::max(3, k));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pts.size(), 4096), [&](const auto& r) {
        if (stop.load(std::memory_order_relaxed)) return;
        if (ctx.cancelled()) { stop = true; return; }
        std::vector<std::uint32_t> idx(kk);
        std::vector<float> d2(kk);
        for (std::size_t i = r.begin(); i < r.end(); ++i)
            normals[i] = normalOf(pts, idx.data(), index.knn(pts[i], kk, idx.data(), d2.data()), viewpoint, pts[i]);
    });
    return !stop && !ctx.cancelled();
}

} // namespace scantag::registration::detail
