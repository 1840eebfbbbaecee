// Moldings: strips standing proud of a wall by a centimetre or two (Valero et al. 2011, ref. [29]
// of 000). Every one of them is a band that starts at an edge the earlier stages already know (the
// floor, the ceiling, an opening's rectangle) and runs outward from it, so each is found the same
// way: take the wall-plane points in a strip beside that edge, look at how far they stand proud as
// a function of the distance from the edge, and find where the offset falls back to the wall.
// Nothing else on a wall makes such a profile: a poster is millimetres thick and does not start at
// an edge, a wardrobe stands too far out to be on the plane at all.
#include "core/structure/Stages.h"

#include "core/structure/WallReturns.h"

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

constexpr double kBinM = 0.005;      // profile resolution across the strip (full-resolution points)
constexpr double kRunBinM = 0.02;    // resolution along a skirting or crown
constexpr double kEdgeSkipM = 0.02;  // the first bin beside the floor or ceiling mixes both surfaces
constexpr double kInsideM = 0.06;    // how far an opening's frame strips reach into the opening
constexpr double kMinIncidenceCos = 0.5; // returns more than 60 deg off the wall's normal are left out
constexpr double kMinProfileM = 0.03;
constexpr double kMaxSpreadOfDepth = 0.6; // interquartile range of a face's offsets, over its depth
constexpr double kMinRunM = 0.1;     // a skirting return beside a door frame is ~0.3 m; shorter is noise
constexpr std::size_t kMinBinPoints = 3;

// A wall-plane point in one strip: s across the strip from its base edge, t along it, o how far
// it stands proud of the wall's reference plane.
struct StripPoint { float s, t, o; };

// The q-quantile of v (reorders v); NaN when v is empty.
double quantile(std::vector<float>& v, double q) {
    if (v.empty()) return std::nan("");
    const auto at = v.begin() + std::ptrdiff_t(std::min(v.size() - 1, std::size_t(q * double(v.size()))));
    std::nth_element(v.begin(), at, v.end());
    return *at;
}
double median(std::vector<float>& v) { return quantile(v, 0.5); }

struct Profile { bool found = false; double innerM = 0, outerM = 0, depthM = 0; };

// Where a strip stands proud, across it: s runs from s0 (before the base edge, for an opening's
// frame, so that the frame's own inner edge is measured rather than taken from the opening) out
// to s1. The proud run must start within `startWithinM` of s = 0 and end in an observed flat bin;
// each edge is where the median offset crosses half the run's depth, interpolated between bins,
// which puts it at the face's edge whatever the depth.
Profile profileOf(const std::vector<StripPoint>& pts, double s0, double s1, double startWithinM, double minDepthM) {
    const int bins = int(std::ceil((s1 - s0) / kBinM));
    if (bins < 3) return {};
    auto byBin = std::vector<std::vector<float>>(std::size_t(bins));
    for (const StripPoint& p : pts) {
        const int b = int(std::floor((p.s - s0) / kBinM));
        if (b >= 0 && b < bins) byBin[std::size_t(b)].push_back(p.o);
    }
    std::vector<double> med(std::size_t(bins), std::nan(""));
    for (int b = 0; b < bins; ++b)
        if (byBin[std::size_t(b)].size() >= kMinBinPoints) med[std::size_t(b)] = median(byBin[std::size_t(b)]);
    auto centre = [&](int b) { return s0 + (b + 0.5) * kBinM; };
    int first = -1, flat = -1;
    for (int b = 0; b < bins && flat < 0; ++b) {
        const double m = med[std::size_t(b)];
        if (std::isnan(m)) continue;
        if (m >= minDepthM) { if (first < 0) first = b; }
        else if (first >= 0) flat = b;
    }
    if (first < 0 || flat < 0 || centre(first) - 0.5 * kBinM > startWithinM) return {};
    // The depth from the run's interior: its first and last bins straddle the edges.
    std::vector<float> proud;
    const int in0 = flat - first > 3 ? first + 1 : first, in1 = flat - first > 3 ? flat - 2 : flat - 1;
    for (int b = in0; b <= in1; ++b) proud.insert(proud.end(), byBin[std::size_t(b)].begin(), byBin[std::size_t(b)].end());
    if (proud.size() < kMinBinPoints) return {};
    Profile r;
    r.depthM = median(proud);
    // A face stands proud by one depth, give or take the noise. A horizontal surface meeting the
    // wall (a ceiling that sags towards it, a floor that is not flat) also has returns in front of
    // the plane, but spread over the whole on-plane band, with a median that looks like a depth.
    if (quantile(proud, 0.75) - quantile(proud, 0.25) > kMaxSpreadOfDepth * r.depthM) return {};
    const double half = 0.5 * r.depthM;
    auto crossing = [&](int below, int above) { // below: median < half, above: >= half
        const double mb = med[std::size_t(below)], ma = med[std::size_t(above)];
        // A run whose bins never straddle half (a shallow strip with a flat bin just under the
        // proud threshold) has no crossing to interpolate: the edge is between the two bins.
        if (!(mb < half && ma >= half)) return 0.5 * (centre(below) + centre(above));
        return centre(below) + (half - mb) / (ma - mb) * (centre(above) - centre(below));
    };
    // Inner edge: the last observed bin under half before the run, else the run's first bin's start.
    int before = -1;
    for (int b = first - 1; b >= 0; --b)
        if (!std::isnan(med[std::size_t(b)])) { before = b; break; }
    int firstHalf = first;
    while (firstHalf < flat && (std::isnan(med[std::size_t(firstHalf)]) || med[std::size_t(firstHalf)] < half)) ++firstHalf;
    r.innerM = before >= 0 && med[std::size_t(before)] < half ? crossing(before, firstHalf) : centre(first) - 0.5 * kBinM;
    // Outer edge: between the last bin at or over half and the flat bin.
    int lastHalf = flat - 1;
    while (lastHalf > first && (std::isnan(med[std::size_t(lastHalf)]) || med[std::size_t(lastHalf)] < half)) --lastHalf;
    int under = lastHalf + 1;
    while (under < flat && (std::isnan(med[std::size_t(under)]) || med[std::size_t(under)] >= half)) ++under;
    r.outerM = crossing(under, lastHalf);
    if (s0 >= 0) r.innerM = 0; // a strip from the floor or the ceiling starts at that edge
    r.found = r.outerM - r.innerM >= kMinProfileM;
    return r;
}

// A wall's on-plane points as (u, height above floor, offset into the room).
struct PlanePoint { float u, v, below, o; }; // below: distance under the ceiling plane

// The on-plane points of every wall at full resolution: a 2 cm voxel's centroid mixes a frame's
// face with the reveal beside it and moves the edges it should measure by a centimetre. Only the
// strips where a molding can be (beside floor, ceiling and openings) are kept, plus every 16th
// point of the rest for the wall's own zero, so memory stays a fraction of the scans'.
std::vector<std::vector<PlanePoint>> planePoints(std::span<const Scan> scans, const StructureResult& out,
                                                 const std::vector<WallFrame>& frames, const StructureParams& p, const TaskContext& ctx) {
    // Wide enough for the deepest molding looked for, never narrower than the labeller's plane.
    const double tol = std::max(p.labelOnPlaneM, p.moldingMaxDepthM + 0.005), reach = p.moldingMaxProfileM + kInsideM, height = out.ceiling.z - out.floor.z;
    struct Zone { double u0, u1, v0, v1; };
    std::vector<std::vector<Zone>> zones(frames.size());
    for (std::size_t w = 0; w < frames.size(); ++w)
        for (const Opening& o : out.openings)
            if (o.wall == frames[w].wall->id) zones[w].push_back({o.u0 - reach, o.u1 + reach, o.z0 - reach, o.z1 + reach});
    return gatherWallReturns<PlanePoint>(scans, frames, out, -tol, tol, p.threads, ctx, [&](std::size_t w, const WallReturn& r, std::vector<PlanePoint>& kept) {
        // Grazing returns are smeared along the wall by their range noise, and the wall just past
        // a strip's far edge lies in the strip's shadow for them, so nothing offsets the smear:
        // they would move every edge outward by millimetres.
        const Wall& wall = *frames[w].wall;
        if (std::abs(wall.plane.x() * r.ray.x() + wall.plane.y() * r.ray.y()) < kMinIncidenceCos * r.ray.norm()) return;
        bool keep = r.v < reach || r.below < reach || (r.index & 15) == 0;
        for (std::size_t z = 0; z < zones[w].size() && !keep; ++z)
            keep = r.u > zones[w][z].u0 && r.u < zones[w][z].u1 && r.v > zones[w][z].v0 && r.v < zones[w][z].v1;
        if (keep && r.v <= height) kept.push_back({float(r.u), float(r.v), float(r.below), float(r.o)});
    });
}

// The runs along t of a strip [0, widthM) where it stands proud by at least half its depth.
// Stretches with no points (hidden by furniture) inside a run are bridged, and a run goes on
// through those at its ends too, up to a wall end or to an observed flat stretch; those end
// stretches are its `hidden` length. Observed flat stretches and the spans in `breaks` end a run.
struct Run { double t0, t1, hidden; };
std::vector<Run> runsOf(const std::vector<StripPoint>& pts, double widthM, double depthM, double t0, double t1,
                        const std::vector<std::pair<double, double>>& breaks) {
    const int bins = std::max(1, int(std::ceil((t1 - t0) / kRunBinM)));
    auto byBin = std::vector<std::vector<float>>(std::size_t(bins));
    for (const StripPoint& p : pts) {
        if (p.s < kEdgeSkipM || p.s > widthM - 0.5 * kBinM) continue;
        const int b = int((p.t - t0) / kRunBinM);
        if (b >= 0 && b < bins) byBin[std::size_t(b)].push_back(p.o);
    }
    enum State { Unknown, Proud, Flat };
    std::vector<State> st(std::size_t(bins), Unknown);
    for (int b = 0; b < bins; ++b) {
        const double lo = t0 + b * kRunBinM, hi = lo + kRunBinM;
        if (std::any_of(breaks.begin(), breaks.end(), [&](const auto& k) { return lo < k.second && hi > k.first; })) {
            st[std::size_t(b)] = Flat;
            continue;
        }
        if (byBin[std::size_t(b)].size() >= 2) st[std::size_t(b)] = median(byBin[std::size_t(b)]) >= 0.5 * depthM ? Proud : Flat;
    }
    std::vector<Run> runs;
    int first = -1, last = -1;
    auto close = [&] {
        if (first < 0) return;
        int a = first, b = last;
        while (a > 0 && st[std::size_t(a - 1)] == Unknown) --a;
        while (b + 1 < bins && st[std::size_t(b + 1)] == Unknown) ++b;
        // The bins right at a wall end are often unobserved or mixed (two walls meet there); a
        // run that reaches a break (a door's frame) ends where the break starts.
        double r0 = a <= 2 ? t0 : t0 + a * kRunBinM;
        double r1 = b >= bins - 3 ? t1 : std::min(t1, t0 + (b + 1) * kRunBinM);
        for (const auto& [k0, k1] : breaks) {
            if (std::abs(k1 - r0) <= kRunBinM) r0 = k1;
            if (std::abs(k0 - r1) <= kRunBinM) r1 = k0;
        }
        const double seen0 = t0 + first * kRunBinM, seen1 = std::min(t1, t0 + (last + 1) * kRunBinM);
        runs.push_back({r0, r1, std::max(0.0, seen0 - r0 - 2 * kRunBinM) + std::max(0.0, r1 - seen1 - 2 * kRunBinM)});
        first = last = -1;
    };
    for (int b = 0; b < bins; ++b) {
        if (st[std::size_t(b)] == Flat) close();
        else if (st[std::size_t(b)] == Proud) { if (first < 0) first = b; last = b; }
    }
    close();
    return runs;
}

} // namespace

Status detectMoldings(std::span<const Scan> scans, const StructureParams& p, StructureResult& out, const TaskContext& ctx) {
    out.moldings.clear();
    if (!p.detectMoldings || out.walls.empty()) return {};
    if (!(p.moldingMinDepthM < p.moldingMaxDepthM))
        return makeError(ErrorCode::InvalidArgument, "structure: molding_min_depth_m must be below molding_max_depth_m");
    const std::vector<WallFrame> frames = wallFrames(out);
    const auto pts = planePoints(scans, out, frames, p, ctx);
    if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "structure: moldings cancelled");
    const double maxW = p.moldingMaxProfileM, minD = p.moldingMinDepthM;
    const double height = out.ceiling.z - out.floor.z;
    int next = 1;
    auto add = [&](Molding m) {
        m.id = "M" + std::to_string(next++);
        out.moldings.push_back(std::move(m));
    };
    for (std::size_t w = 0; w < frames.size(); ++w) {
        const Wall& wall = *frames[w].wall;
        // The wall's own surface, away from floor, ceiling and openings, is the zero of "proud":
        // the fitted plane sits a little in front of it when moldings pulled the fit.
        std::vector<float> mid;
        for (const PlanePoint& q : pts[w])
            if (q.v > maxW + 0.1 && q.v < height - maxW - 0.1) mid.push_back(q.o);
        if (mid.size() < 20) continue;
        const float ref = float(median(mid));

        std::vector<std::pair<double, double>> doorSpans; // where a skirting cannot run
        // Architraves first: a skirting stops at a door's architrave.
        for (const Opening& o : out.openings) {
            if (o.wall != wall.id) continue;
            struct Side { std::vector<StripPoint> pts; Profile prof; };
            Side left, right, top, bottom;
            const bool door = o.kind == OpeningKind::Door;
            const double vLo = door ? o.z0 + 0.25 : o.z0 + kEdgeSkipM, vHi = o.z1 - kEdgeSkipM;
            // Each side's strip reaches kInsideM into the opening, so the frame's inner edge is
            // measured, not taken from the opening's (which may be a centimetre or two off).
            for (const PlanePoint& q : pts[w]) {
                const float off = q.o - ref;
                if (q.v >= vLo && q.v <= vHi) {
                    if (q.u < o.u0 + kInsideM && q.u > o.u0 - maxW) left.pts.push_back({float(o.u0 - q.u), q.v, off});
                    if (q.u > o.u1 - kInsideM && q.u < o.u1 + maxW) right.pts.push_back({float(q.u - o.u1), q.v, off});
                }
                if (q.u >= o.u0 + kInsideM && q.u <= o.u1 - kInsideM) {
                    if (q.v > o.z1 - kInsideM && q.v < o.z1 + maxW) top.pts.push_back({float(q.v - o.z1), q.u, off});
                    if (!door && q.v < o.z0 + kInsideM && q.v > o.z0 - maxW) bottom.pts.push_back({float(o.z0 - q.v), q.u, off});
                }
            }
            std::vector<Side*> sides{&left, &right, &top};
            if (!door) sides.push_back(&bottom);
            std::vector<float> widths, depths;
            for (Side* sd : sides) {
                sd->prof = profileOf(sd->pts, -kInsideM, maxW, kInsideM, minD);
                if (sd->prof.found) {
                    widths.push_back(float(sd->prof.outerM - sd->prof.innerM));
                    depths.push_back(float(sd->prof.depthM));
                }
            }
            // One proud side can be anything standing by the opening (a shelf edge, a radiator);
            // a frame shows on two.
            if (widths.size() >= 2) {
                Molding m;
                m.kind = MoldingKind::Architrave;
                m.wall = wall.id;
                m.opening = o.id;
                m.profileM = median(widths);
                m.depthM = median(depths);
                // A side not seen (behind a curtain) is placed from the opening's edge, and is as
                // uncertain as that edge.
                auto outer = [&](const Side& sd) { return sd.prof.found ? sd.prof.outerM : m.profileM; };
                m.u0 = o.u0 - outer(left);
                m.u1 = o.u1 + outer(right);
                m.z1 = o.z1 + outer(top);
                m.z0 = door ? o.z0 : o.z0 - outer(bottom);
                // The run along the centre line of the sides, from the measured outer rectangle.
                const double wd = m.profileM, ow = m.u1 - m.u0, oh = m.z1 - m.z0;
                m.lengthM = door ? 2 * (oh - 0.5 * wd) + (ow - wd) : 2 * (oh - wd) + 2 * (ow - wd);
                if (door) doorSpans.emplace_back(m.u0, m.u1);
                add(m);
            } else if (door) {
                doorSpans.emplace_back(o.u0, o.u1);
            }
        }
        // Skirting along the floor, crown along the ceiling.
        for (MoldingKind kind : {MoldingKind::Skirting, MoldingKind::Crown}) {
            const bool skirting = kind == MoldingKind::Skirting;
            std::vector<StripPoint> strip;
            for (const PlanePoint& q : pts[w]) {
                const double s = skirting ? q.v : q.below;
                if (s < maxW) strip.push_back({float(s), q.u, q.o - ref});
            }
            const Profile prof = profileOf(strip, kEdgeSkipM, maxW, kEdgeSkipM + kBinM, minD);
            if (!prof.found) continue;
            for (const Run& run : runsOf(strip, prof.outerM, prof.depthM, 0.0, frames[w].len,
                                         skirting ? doorSpans : std::vector<std::pair<double, double>>{})) {
                const double t0 = run.t0, t1 = run.t1;
                if (t1 - t0 - run.hidden < kMinRunM) continue;
                Molding m;
                m.kind = kind;
                m.wall = wall.id;
                m.u0 = t0;
                m.u1 = t1;
                m.z0 = skirting ? 0.0 : height - prof.outerM;
                m.z1 = skirting ? prof.outerM : height;
                m.profileM = prof.outerM;
                m.depthM = prof.depthM;
                m.lengthM = t1 - t0;
                m.hiddenM = run.hidden;
                add(m);
            }
        }
    }
    return {};
}

} // namespace scantag::structure::detail
