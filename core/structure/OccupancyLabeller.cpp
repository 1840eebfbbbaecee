// Occupancy labelling after Adan & Huber (2011): every return is the end of a ray from a scanner
// that saw it. Against each wall's rectangle a ray either ends on the plane (occupied), passes
// through it to a return behind (empty: an opening, open or glazed), or ends in front of it, in
// which case the cell it was heading for is hidden (occluded). Rays run from each scanner that
// contributed to a voxel to the voxel's centroid, so a 2 cm grid keeps one ray per surface patch
// and scanner instead of one per raw return.
#include "core/structure/Stages.h"

#include "core/structure/Parallel.h"

#include <atomic>
#include <cmath>

namespace scantag::structure::detail {

namespace {

struct WallFrame {
    Eigen::Vector3d n;   // unit normal into the room (horizontal)
    double d = 0;        // n.x + d = 0
    Eigen::Vector3d a;   // start at floor height
    Eigen::Vector3d e;   // unit along the wall
    double len = 0, height = 0;
    int cols = 0, rows = 0;
};

struct Counts { std::vector<std::uint32_t> occ, emp, ocl; std::vector<float> depth; };

} // namespace

Status labelWalls(const MergedCloud& m, const StructureParams& p, StructureResult& out,
                  std::vector<WallEvidence>& evidence, const TaskContext& ctx) {
    const double cell = p.labelCellM, tol = p.labelOnPlaneM;
    std::vector<WallFrame> frames;
    for (const Wall& w : out.walls) {
        WallFrame f;
        f.n = Eigen::Vector3d(w.plane.x(), w.plane.y(), 0);
        f.d = w.plane.w();
        f.a = Eigen::Vector3d(w.start.x(), w.start.y(), out.floor.z);
        f.len = (w.end - w.start).norm();
        f.e = Eigen::Vector3d((w.end - w.start).x(), (w.end - w.start).y(), 0) / f.len;
        f.height = out.ceiling.z - out.floor.z;
        f.cols = std::max(1, int(std::ceil(f.len / cell)));
        f.rows = std::max(1, int(std::ceil(f.height / cell)));
        if (double(f.cols) * f.rows > 5e7)
            return makeError(ErrorCode::Degenerate, "structure: labelling: wall " + w.id + " needs more than 5e7 cells; raise label_cell_m");
        frames.push_back(f);
    }
    const int nt = std::max(1, p.threads);
    // Per thread and wall counts, summed afterwards (walls are few, cells are small).
    std::vector<std::vector<Counts>> perThread(std::size_t(nt), std::vector<Counts>(frames.size()));
    for (auto& t : perThread)
        for (std::size_t w = 0; w < frames.size(); ++w) {
            const std::size_t cells = std::size_t(frames[w].cols) * std::size_t(frames[w].rows);
            t[w].occ.assign(cells, 0); t[w].emp.assign(cells, 0); t[w].ocl.assign(cells, 0); t[w].depth.assign(cells, 0.f);
        }
    std::atomic<bool> stop{false};
    const Cloud& c = m.cloud;
    detail::parallelChunks(c.size(), nt, [&](std::size_t b, std::size_t e, std::size_t k) {
        auto& mine = perThread[k];
        for (std::size_t i = b; i < e; ++i) {
            if (((i - b) & 0xffff) == 0 && ctx.cancelled()) { stop = true; return; }
            const Eigen::Vector3d q = c.positions[i].cast<double>() + c.origin;
            for (std::uint32_t mask = m.scanMask[i]; mask; mask &= mask - 1) {
                const Eigen::Vector3d& s = m.scanners[std::size_t(__builtin_ctz(mask))];
                for (std::size_t w = 0; w < frames.size(); ++w) {
                    const WallFrame& f = frames[w];
                    const double so = f.n.dot(s) + f.d, sq = f.n.dot(q) + f.d;
                    if (so <= tol) continue; // the scanner is not in front of this wall
                    Eigen::Vector3d x;
                    int kind;
                    if (std::abs(sq) <= tol) { x = q; kind = 0; }
                    else if (sq < -tol) { x = s + (so / (so - sq)) * (q - s); kind = 1; }
                    else if (sq < so) { x = s + (so / (so - sq)) * (q - s); kind = 2; }
                    else continue; // the ray runs away from the wall
                    const double u = f.e.dot(x - f.a), v = x.z() - f.a.z();
                    if (u < 0 || v < 0 || u >= f.len || v >= f.height) continue;
                    const std::size_t idx = std::size_t(int(v / cell)) * std::size_t(f.cols) + std::size_t(int(u / cell));
                    if (kind == 0) ++mine[w].occ[idx];
                    else if (kind == 1) { ++mine[w].emp[idx]; mine[w].depth[idx] += float(-sq); }
                    else ++mine[w].ocl[idx];
                }
            }
        }
    });
    if (stop) return makeError(ErrorCode::Cancelled, "structure: labelling cancelled");
    evidence.assign(frames.size(), {});
    for (std::size_t w = 0; w < frames.size(); ++w) {
        const WallFrame& f = frames[w];
        LabelImage& img = out.walls[w].labels;
        img.cols = f.cols;
        img.rows = f.rows;
        img.cellM = cell;
        const std::size_t cells = std::size_t(f.cols) * std::size_t(f.rows);
        img.cells.assign(cells, CellLabel::Unseen);
        evidence[w].depthBehind.assign(cells, 0.f);
        evidence[w].onPlane.assign(cells, 0);
        evidence[w].through.assign(cells, 0);
        for (std::size_t i = 0; i < cells; ++i) {
            std::uint32_t occ = 0, emp = 0, ocl = 0;
            float depth = 0;
            for (const auto& t : perThread) { occ += t[w].occ[i]; emp += t[w].emp[i]; ocl += t[w].ocl[i]; depth += t[w].depth[i]; }
            // A surface return outweighs a ray grazing past the rim of an opening.
            evidence[w].onPlane[i] = occ;
            evidence[w].through[i] = emp;
            if (emp > 0) evidence[w].depthBehind[i] = depth / float(emp);
            if (occ > 0 && occ >= emp) img.cells[i] = CellLabel::Occupied;
            else if (emp > 0) img.cells[i] = CellLabel::Empty;
            else if (ocl > 0) img.cells[i] = CellLabel::Occluded;
        }
    }
    return {};
}

} // namespace scantag::structure::detail
