// An opening's edges, measured on the reveal. The label image places an edge inside its
// 2 cm boundary cell by the share of rays that went through there, which leaves the openings
// 0.5-1.5 cm narrower per edge than they are. The full-resolution returns show the edge itself:
// the reveal (the face of the wall's thickness around the hole) is perpendicular to the wall and
// starts at the edge, so its returns just behind the wall's face all lie on the edge line, within
// the range noise, while the solid wall beside the edge has nothing behind its face at all.
// What else can stand just behind the face is spread across the opening (a closed door's leaf,
// from 5 cm back), or further back still (an open leaf, the space beyond), and so stays out of
// the band used. An edge whose reveal is hidden from every scanner (it faces away from all of
// them, or a curtain covers it) keeps the label image's estimate, and a soft edge stays soft.
#include "core/structure/Stages.h"

#include "core/structure/WallReturns.h"

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

// The band behind the wall's face where a return can only be the reveal: beyond four sigma of
// 3 mm range noise, and in front of a closed door's leaf.
constexpr double kRevealNearM = 0.012;
constexpr double kRevealFarM = 0.045;
constexpr double kBinM = 0.002;
constexpr double kPeakHalfM = 0.005;      // reveal returns kept around the peak
constexpr std::size_t kMinRevealPoints = 15;
constexpr double kPeakOverBackground = 4; // the wall side's 'behind the face' level (a plane off by noise)
// How far onto the wall the label image's edge can lie from the reveal. A return on the reveal
// within label_on_plane_m of the plane counts as wall, so a reveal seen at angle a from the
// wall's normal fills a strip of label_on_plane_m * tan(a) inside the opening with wall: 3 cm at
// 45 degrees, 8 cm at 70. The label image's edge is therefore never further out than a cell and
// a half, but it can be that far in.
constexpr double kWallSideSearchM = 0.09;
constexpr double kBackgroundM = 0.03;     // the wall side's level is read this far beyond the search

enum class Side { Left, Right, Bottom, Top };

// Where on the edge's normal s (positive into the opening, 0 at the current edge) the reveal
// lies, within [-outM, inM], or NaN. pts: s of the reveal-band returns with s in [-reach, inM];
// the wall side beyond -outM, where there is any, gives the level a reveal must stand above.
double revealOffset(const std::vector<float>& pts, double inM, double outM, double reachM) {
    if (pts.size() < kMinRevealPoints) return std::nan("");
    const double lo = -reachM;
    const int bins = int(std::ceil((inM - lo) / kBinM));
    std::vector<int> h(std::size_t(bins), 0);
    for (float s : pts) {
        const int b = int(std::floor((s - lo) / kBinM));
        if (b >= 0 && b < bins) ++h[std::size_t(b)];
    }
    auto window = [&](int b) { // three bins, 6 mm: the reveal's spread in s
        int n = h[std::size_t(b)];
        if (b > 0) n += h[std::size_t(b - 1)];
        if (b + 1 < bins) n += h[std::size_t(b + 1)];
        return n;
    };
    auto centre = [&](int b) { return lo + (b + 0.5) * kBinM; };
    double background = 0;
    int nb = 0;
    for (int b = 0; b < bins && centre(b) < -outM - kPeakHalfM; ++b, ++nb) background += window(b);
    background = nb ? background / nb : 0.0;
    const double need = std::max(double(kMinRevealPoints), kPeakOverBackground * std::max(1.0, background));
    // The first peak from the wall's side: anything further in is behind the reveal's start.
    for (int b = 0; b < bins; ++b) {
        if (centre(b) < -outM || centre(b) > inM) continue;
        const int n = window(b);
        if (n < need || (b > 0 && window(b - 1) > n) || (b + 1 < bins && window(b + 1) > n)) continue;
        std::vector<float> near;
        for (float s : pts)
            if (std::abs(s - centre(b)) <= kPeakHalfM) near.push_back(s);
        const auto mid = near.begin() + std::ptrdiff_t(near.size() / 2);
        std::nth_element(near.begin(), mid, near.end());
        return *mid;
    }
    return std::nan("");
}

} // namespace

Status refineOpeningEdges(std::span<const Scan> scans, const StructureParams& p, StructureResult& out, const TaskContext& ctx) {
    if (out.openings.empty()) return {};
    const std::vector<WallFrame> frames = wallFrames(out);
    // Each edge's search strip: across it, the reveal is looked for from `out` onto the wall
    // to `in` into the opening, and the wall side's level read on to `reach`; along it, the
    // opening's middle (its corners are where two reveals and their shadows meet). A strip
    // reaches no further into its opening than a quarter of it, so an edge cannot find the
    // opposite reveal, and no further onto the wall than half way to the next opening beyond
    // it, so it cannot find that opening's reveal (a pier between a door and a window).
    // A soft edge (the label image's box grew over cells nothing saw, up to the growth's bound) is
    // looked for from where the seen extent ends back to the bound: when its reveal was seen there
    // after all (a closed door whose jamb a scanner saw through the opening, with the wall beside
    // it hidden), it is measured and firm. Behind a curtain there is no reveal to find.
    struct Strip { std::size_t opening; Side side; double edge, in, out, reach, a0, a1; };
    std::vector<std::vector<Strip>> strips(frames.size());
    for (std::size_t w = 0; w < frames.size(); ++w) {
        const Wall& wall = *frames[w].wall;
        const double cellSearch = std::max(0.03, 1.5 * wall.labels.cellM);
        for (std::size_t i = 0; i < out.openings.size(); ++i) {
            const Opening& o = out.openings[i];
            if (o.wall != wall.id) continue;
            // The gap from edge `side` of o to the nearest opening beyond it on this wall.
            auto gap = [&](Side side) {
                double g = 1e9;
                for (const Opening& n : out.openings) {
                    if (&n == &o || n.wall != o.wall) continue;
                    const bool vertical = side == Side::Left || side == Side::Right;
                    const bool overlaps = vertical ? n.z0 < o.z1 && n.z1 > o.z0 : n.u0 < o.u1 && n.u1 > o.u0;
                    if (!overlaps) continue;
                    const double d = side == Side::Left ? o.u0 - n.u1 : side == Side::Right ? n.u0 - o.u1
                                   : side == Side::Bottom ? o.z0 - n.z1 : n.z0 - o.z1;
                    if (d > -1e-9) g = std::min(g, std::max(0.0, d));
                }
                return g;
            };
            const double mu = std::min(0.1, 0.2 * o.widthM()), mz = std::min(0.1, 0.2 * o.heightM());
            const double su = std::min(cellSearch, 0.25 * o.widthM()), sz = std::min(cellSearch, 0.25 * o.heightM());
            auto add = [&](Side side, bool firm, double bound, double seen, double in, double a0, double a1) {
                const double out = firm ? kWallSideSearchM : std::min(kWallSideSearchM, std::abs(seen - bound) + 0.01);
                const double reach = std::min(std::max(in, out) + kBackgroundM, 0.5 * gap(side));
                if (a1 > a0) strips[w].push_back({i, side, seen, in, std::min(std::max(in, out), reach), reach, a0, a1});
            };
            const double seenSu = std::min(cellSearch, 0.25 * (o.seenU1 - o.seenU0));
            const double seenSz = std::min(cellSearch, 0.25 * (o.seenZ1 - o.seenZ0));
            add(Side::Left, o.firmLeft, o.u0, o.firmLeft ? o.u0 : o.seenU0, o.firmLeft ? su : seenSu, o.seenZ0 + mz, o.seenZ1 - mz);
            add(Side::Right, o.firmRight, o.u1, o.firmRight ? o.u1 : o.seenU1, o.firmRight ? su : seenSu, o.seenZ0 + mz, o.seenZ1 - mz);
            if (o.kind != OpeningKind::Door)
                add(Side::Bottom, o.firmBottom, o.z0, o.firmBottom ? o.z0 : o.seenZ0, o.firmBottom ? sz : seenSz, o.seenU0 + mu, o.seenU1 - mu);
            add(Side::Top, o.firmTop, o.z1, o.firmTop ? o.z1 : o.seenZ1, o.firmTop ? sz : seenSz, o.seenU0 + mu, o.seenU1 - mu);
        }
    }
    // Where a return lies across the strip, if it is in the strip's middle along the edge.
    auto across = [&](const Strip& st, double u, double v, float& s) {
        const bool vertical = st.side == Side::Left || st.side == Side::Right;
        const double along = vertical ? v : u;
        if (along < st.a0 || along > st.a1) return false;
        const double x = st.side == Side::Left ? u - st.edge : st.side == Side::Right ? st.edge - u
                       : st.side == Side::Bottom ? v - st.edge : st.edge - v;
        if (x < -st.reach || x > st.in) return false;
        s = float(x);
        return true;
    };
    struct Hit { std::uint32_t strip; float s; };
    const auto hits = gatherWallReturns<Hit>(scans, frames, out, -kRevealFarM, -kRevealNearM, p.threads, ctx,
                                             [&](std::size_t w, const WallReturn& r, std::vector<Hit>& kept) {
                                                 float s = 0;
                                                 for (std::size_t k = 0; k < strips[w].size(); ++k)
                                                     if (across(strips[w][k], r.u, r.v, s)) kept.push_back({std::uint32_t(k), s});
                                             });
    if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "structure: opening edges cancelled");
    for (std::size_t w = 0; w < frames.size(); ++w) {
        std::vector<std::vector<float>> byStrip(strips[w].size());
        for (const Hit& h : hits[w]) byStrip[h.strip].push_back(h.s);
        for (std::size_t k = 0; k < strips[w].size(); ++k) {
            const Strip& st = strips[w][k];
            const double s = revealOffset(byStrip[k], st.in, st.out, st.reach);
            if (std::isnan(s)) continue;
            // At a firm edge the wall is seen up to the edge, so the seen extent is the edge.
            Opening& o = out.openings[st.opening];
            switch (st.side) {
            case Side::Left: o.u0 = o.seenU0 = st.edge + s; o.firmLeft = true; break;
            case Side::Right: o.u1 = o.seenU1 = st.edge - s; o.firmRight = true; break;
            case Side::Bottom: o.z0 = o.seenZ0 = st.edge + s; o.firmBottom = true; break;
            case Side::Top: o.z1 = o.seenZ1 = st.edge - s; o.firmTop = true; break;
            }
        }
    }
    for (Opening& o : out.openings) placeOpening(o, out);
    return {};
}

} // namespace scantag::structure::detail
