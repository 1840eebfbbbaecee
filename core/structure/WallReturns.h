#pragma once
// Internal: one pass over the scans' full-resolution returns near the walls, for the stages that
// measure edges a 2 cm voxel would blur (opening edges, moldings). Each scan's points are taken to
// the world by its pose and tested against every wall on `threads` threads; the caller decides
// what to keep of each return, and gets it per wall, in scan and point order.
#include "core/structure/Parallel.h"
#include "core/structure/StructureTypes.h"
#include "core/tasks/TaskContext.h"

#include <atomic>
#include <cmath>
#include <span>
#include <vector>

namespace scantag::structure::detail {

struct WallFrame {
    const Wall* wall;
    Eigen::Vector2d a, e; // start and unit direction
    double len;
};

inline std::vector<WallFrame> wallFrames(const StructureResult& out) {
    std::vector<WallFrame> frames;
    for (const Wall& w : out.walls) {
        const double len = (w.end - w.start).norm();
        frames.push_back({&w, w.start, (w.end - w.start) / len, len});
    }
    return frames;
}

// A return near a wall, in the wall's frame: u along it from its start, v above the floor, below
// under the ceiling plane, o in front of the plane (negative behind); index is the point's index
// in its scan, ray the line of sight from the scanner to the point, in the world.
struct WallReturn {
    double u, v, below, o;
    std::size_t index;
    Eigen::Vector3d ray;
};

// visit(w, r, kept) for every return between floor and ceiling, along wall w and with
// oMin <= o <= oMax; visit appends to kept (a std::vector<T>) what it keeps of r, any number of
// entries. visit runs on several threads at once, each with its own `kept`: it may only read
// shared state. Empty lists if cancelled (the caller checks ctx).
template <typename T, typename Visit>
std::vector<std::vector<T>> gatherWallReturns(std::span<const Scan> scans, const std::vector<WallFrame>& frames,
                                              const StructureResult& out, double oMin, double oMax, int threads,
                                              const TaskContext& ctx, Visit&& visit) {
    const int nt = std::max(1, threads);
    std::vector<std::vector<T>> per(frames.size());
    for (const Scan& scan : scans) {
        if (ctx.cancelled()) return std::vector<std::vector<T>>(frames.size());
        const Eigen::Matrix3d R = scan.worldFromScan.linear();
        const Eigen::Vector3d t = scan.worldFromScan * scan.cloud.origin, eye = scan.scannerInWorld();
        const auto& pos = scan.cloud.positions;
        std::vector<std::vector<std::vector<T>>> mine(std::size_t(nt), std::vector<std::vector<T>>(frames.size()));
        std::atomic<bool> stop{false};
        parallelChunks(pos.size(), nt, [&](std::size_t b, std::size_t e, std::size_t k) {
            for (std::size_t i = b; i < e; ++i) {
                if (((i - b) & 0xffff) == 0 && ctx.cancelled()) { stop = true; return; }
                const Eigen::Vector3d q = R * pos[i].cast<double>() + t;
                const double v = out.floor.heightAbove(q), below = -out.ceiling.heightAbove(q);
                if (!(v >= 0 && below >= 0)) continue; // floor and ceiling returns themselves, and NaN
                for (std::size_t w = 0; w < frames.size(); ++w) {
                    const Wall& wall = *frames[w].wall;
                    const double o = wall.plane.x() * q.x() + wall.plane.y() * q.y() + wall.plane.w();
                    if (o < oMin || o > oMax) continue;
                    const double u = frames[w].e.dot(q.head<2>() - frames[w].a);
                    if (u < 0 || u > frames[w].len) continue;
                    visit(w, WallReturn{u, v, below, o, i, q - eye}, mine[k][w]);
                }
            }
        });
        if (stop) return std::vector<std::vector<T>>(frames.size());
        for (auto& m : mine)
            for (std::size_t w = 0; w < frames.size(); ++w) per[w].insert(per[w].end(), m[w].begin(), m[w].end());
    }
    return per;
}

} // namespace scantag::structure::detail
