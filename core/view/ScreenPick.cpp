#include "core/view/ScreenPick.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace scantag::view {
namespace {

// Small enough to balance across threads, large enough that the atomic hand-out is negligible.
constexpr std::size_t kChunkPoints = std::size_t(1) << 18;

struct Job {
    std::size_t target;
    std::size_t begin;
    std::size_t end;
};

struct Candidate {
    float linearDepth; // clip w for perspective, NDC z for orthographic: monotonic in distance
    float ndcDepth;
    float distancePx2;
    std::uint32_t target;
    std::size_t point;
};

// Collects every point within the radius. Works in NDC, so the pixel radius becomes an ellipse
// (the viewport need not be square) and the test needs no square root per point.
void searchRange(const Cloud& cloud, const Eigen::Matrix4f& clipFromCloud, std::uint32_t target, std::size_t begin,
                 std::size_t end, float ndcX, float ndcY, float sx, float sy, float radiusPx2, bool perspective,
                 std::vector<Candidate>& out) {
    const Eigen::Matrix4f& m = clipFromCloud;
    const Eigen::Vector3f* p = cloud.positions.data();
    for (std::size_t i = begin; i < end; ++i) {
        const float x = p[i].x(), y = p[i].y(), z = p[i].z();
        const float w = m(3, 0) * x + m(3, 1) * y + m(3, 2) * z + m(3, 3);
        if (!(w > 0.0f)) continue;
        const float invW = 1.0f / w;
        const float dx = ((m(0, 0) * x + m(0, 1) * y + m(0, 2) * z + m(0, 3)) * invW - ndcX) * sx;
        const float dy = ((m(1, 0) * x + m(1, 1) * y + m(1, 2) * z + m(1, 3)) * invW - ndcY) * sy;
        const float d2 = dx * dx + dy * dy;
        if (d2 > radiusPx2) continue;
        const float depth = (m(2, 0) * x + m(2, 1) * y + m(2, 2) * z + m(2, 3)) * invW;
        if (depth < -1.0f || depth > 1.0f) continue;
        out.push_back({perspective ? w : depth, depth, d2, target, i});
    }
}

} // namespace

std::optional<ScreenPoint> projectToScreen(const PickCamera& camera, const Eigen::Vector3d& framePoint) {
    const Eigen::Vector4d clip = camera.ndcFromFrame * framePoint.homogeneous();
    if (!(clip.w() > 0.0)) return std::nullopt;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
    ScreenPoint out;
    out.pixel = {(ndc.x() + 1.0) * 0.5 * camera.viewportWidthPx, (1.0 - ndc.y()) * 0.5 * camera.viewportHeightPx};
    out.ndcDepth = ndc.z();
    return out;
}

std::optional<ScreenHit> pickFrontMost(std::span<const PickTarget> targets, const PickCamera& camera,
                                       const Eigen::Vector2d& pixel, double radiusPx) {
    if (camera.viewportWidthPx <= 0 || camera.viewportHeightPx <= 0 || !(radiusPx >= 0.0)) return std::nullopt;
    // Pixel -> NDC, and the NDC-to-pixel scale per axis for the distance test.
    const float ndcX = float(pixel.x() / camera.viewportWidthPx * 2.0 - 1.0);
    const float ndcY = float(1.0 - pixel.y() / camera.viewportHeightPx * 2.0);
    const float sx = 0.5f * float(camera.viewportWidthPx);
    const float sy = 0.5f * float(camera.viewportHeightPx);
    const float r2 = float(radiusPx * radiusPx);

    std::vector<Eigen::Matrix4f> clipFromCloud(targets.size());
    std::vector<Job> jobs;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        if (!targets[t].cloud || targets[t].cloud->empty()) continue;
        clipFromCloud[t] = (camera.ndcFromFrame * targets[t].frameFromCloud).cast<float>();
        const std::size_t n = targets[t].cloud->size();
        for (std::size_t b = 0; b < n; b += kChunkPoints) jobs.push_back({t, b, std::min(n, b + kChunkPoints)});
    }
    if (jobs.empty()) return std::nullopt;

    const unsigned threads = std::clamp<unsigned>(std::thread::hardware_concurrency(), 1u, 16u);
    const unsigned workers = unsigned(std::min<std::size_t>(threads, jobs.size()));
    // A perspective matrix has a non-constant last row; its clip w is then the view depth in metres.
    const bool perspective = camera.ndcFromFrame.row(3).head<3>().squaredNorm() > 0.0;
    std::vector<std::vector<Candidate>> found(workers);
    std::atomic<std::size_t> next{0};
    auto work = [&](unsigned w) {
        for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            const Job& job = jobs[j];
            searchRange(*targets[job.target].cloud, clipFromCloud[job.target], std::uint32_t(job.target), job.begin,
                        job.end, ndcX, ndcY, sx, sy, r2, perspective, found[w]);
        }
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
        work(0);
    }

    float front = std::numeric_limits<float>::infinity();
    for (const auto& list : found)
        for (const Candidate& c : list) front = std::min(front, c.linearDepth);
    if (!std::isfinite(front)) return std::nullopt;
    const float band = perspective ? float(kSurfaceBandFraction * front + kSurfaceBandM) : 0.0f;
    const Candidate* best = nullptr;
    const auto better = [](const Candidate& a, const Candidate& b) {
        if (a.distancePx2 != b.distancePx2) return a.distancePx2 < b.distancePx2;
        if (a.target != b.target) return a.target < b.target;
        return a.point < b.point;
    };
    for (const auto& list : found)
        for (const Candidate& c : list)
            if (c.linearDepth <= front + band && (!best || better(c, *best))) best = &c;
    ScreenHit hit;
    hit.target = best->target;
    hit.point = best->point;
    hit.ndcDepth = best->ndcDepth;
    hit.viewDepthM = perspective ? best->linearDepth : 1.0;
    hit.distancePx = std::sqrt(double(best->distancePx2));
    return hit;
}

} // namespace scantag::view
