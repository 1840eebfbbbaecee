// The structural shell: room polygon, thick walls with through-holes, openings, floor, ceiling, a
// corridor behind the open door and an outdoor scene behind the windows.
#include "core/sim/SceneDraft.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace scantag::sim::detail {

namespace {

const Rgb8 kPaints[] = {{236, 232, 220}, {222, 230, 238}, {240, 226, 214}, {214, 228, 214}, {232, 232, 232},
                        {244, 236, 200}};

plan::Polygon roomPolygon(SceneDraft& d) {
    auto& r = d.rng;
    switch (d.spec.options.layout) {
    case RoomLayout::Rectangular: {
        const double w = r.uniform(4.5, 8.0), dep = r.uniform(3.5, 6.5);
        return {{0, 0}, {w, 0}, {w, dep}, {0, dep}};
    }
    case RoomLayout::LShaped: {
        const double w = r.uniform(7.0, 9.0), dep = r.uniform(6.0, 8.0);
        const double x = w * r.uniform(0.5, 0.62), y = dep * r.uniform(0.45, 0.58);
        return {{0, 0}, {w, 0}, {w, y}, {x, y}, {x, dep}, {0, dep}};
    }
    case RoomLayout::Skewed: {
        const double w = r.uniform(5.0, 7.5), dep = r.uniform(4.0, 6.0);
        const double skewRad = r.uniform(8.0, 18.0) * std::numbers::pi / 180.0 * (r.chance(0.5) ? 1.0 : -1.0);
        return {{0, 0}, {w, 0}, {w + dep * std::tan(skewRad), dep}, {0, dep}};
    }
    }
    return {};
}

Eigen::Vector3d lift(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

// Extension of a wall slab past a convex corner so that neighbouring slabs overlap and no ray can
// slip between them; reflex corners need none (the slabs already overlap outside the room).
double cornerExtension(const plan::Polygon& poly, std::size_t vertex, double thicknessM) {
    if (!plan::isConvexVertex(poly, vertex)) return 0;
    const std::size_t n = poly.size();
    const Eigen::Vector2d a = (poly[(vertex + n - 1) % n] - poly[vertex]).normalized();
    const Eigen::Vector2d b = (poly[(vertex + 1) % n] - poly[vertex]).normalized();
    const double interior = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    return thicknessM * std::max(1.0, 1.0 / std::tan(0.5 * interior)) + 0.01;
}

struct OpeningPlan {
    std::size_t wall;
    OpeningType type;
    bool open;
    double u0, u1, z0, z1;
};

// Finds a free stretch of width widthM on wall w, at least endMarginM from the ends.
bool pickSpan(SceneDraft& d, std::size_t w, double widthM, double endMarginM, double& u0) {
    const double len = d.wallLength(w);
    if (len < widthM + 2 * endMarginM) return false;
    for (int attempt = 0; attempt < 40; ++attempt) {
        u0 = d.rng.uniform(endMarginM, len - endMarginM - widthM);
        if (d.wallFree(w, u0, u0 + widthM, 0.3)) return true;
    }
    return false;
}

} // namespace

void buildShell(SceneDraft& d) {
    SceneSpec& s = d.spec;
    auto& rng = d.rng;
    const plan::Polygon poly = roomPolygon(d);
    const std::size_t n = poly.size();
    s.roomPolygon = poly;
    s.floorZ = 0;
    s.ceilingZ = std::round(rng.uniform(2.5, 3.2) * 1000.0) / 1000.0;
    s.wallThicknessM = 0.15;
    s.floorAreaM2 = plan::signedArea(poly);
    s.outdoorGroundZ = -0.45;
    const double h = s.ceilingZ, t = s.wallThicknessM;

    const int paint = rng.integer(0, 5);
    for (std::size_t i = 0; i < n; ++i) {
        WallSpec w;
        w.id = "W" + std::to_string(i + 1);
        w.start = poly[i];
        w.end = poly[(i + 1) % n];
        w.heightM = h;
        w.thicknessM = t;
        const Eigen::Vector2d e = (w.end - w.start).normalized();
        const Eigen::Vector2d inward(-e.y(), e.x());
        // + 0.0 turns -0 into 0, so the JSON never shows "-0.0".
        w.plane = Eigen::Vector4d(inward.x() + 0.0, inward.y() + 0.0, 0, 0.0 - inward.dot(w.start));
        // Mostly one paint, with an accent wall now and then, as in real rooms.
        w.colour = kPaints[rng.chance(0.2) ? rng.integer(0, 5) : paint];
        s.walls.push_back(w);
    }
    d.wallBusy.assign(n, {});

    // Corridor door (and sometimes a pass-through hatch) on a hull wall with two convex corners,
    // so the corridor box behind it cannot intersect the room.
    std::vector<std::size_t> corridorCandidates, windowCandidates;
    for (std::size_t i = 0; i < n; ++i) {
        if (!plan::isHullEdge(poly, i)) continue;
        if (plan::isConvexVertex(poly, i) && plan::isConvexVertex(poly, (i + 1) % n) && d.wallLength(i) >= 3.0)
            corridorCandidates.push_back(i);
        windowCandidates.push_back(i);
    }
    std::vector<OpeningPlan> plans;
    std::size_t corridorWall = n;
    if (!corridorCandidates.empty()) {
        corridorWall = corridorCandidates[std::size_t(rng.integer(0, int(corridorCandidates.size()) - 1))];
        const double width = rng.uniform(0.8, 1.0), height = std::min(rng.uniform(2.0, 2.1), h - 0.25);
        double u0 = 0;
        if (pickSpan(d, corridorWall, width, 0.5, u0)) {
            plans.push_back({corridorWall, OpeningType::Door, true, u0, u0 + width, 0, height});
            d.wallBusy[corridorWall].push_back({u0, u0 + width});
        }
        const double hatchW = rng.uniform(0.6, 0.9), hatchH = rng.uniform(0.45, 0.6), sill = rng.uniform(1.0, 1.2);
        if (rng.chance(0.5) && pickSpan(d, corridorWall, hatchW, 0.4, u0)) {
            plans.push_back({corridorWall, OpeningType::Hole, true, u0, u0 + hatchW, sill, sill + hatchH});
            d.wallBusy[corridorWall].push_back({u0, u0 + hatchW});
        }
    }
    windowCandidates.erase(std::remove(windowCandidates.begin(), windowCandidates.end(), corridorWall),
                           windowCandidates.end());
    const int windowCount = std::min<int>(int(windowCandidates.size()), rng.integer(1, 2));
    std::vector<std::size_t> windowWalls;
    for (int k = 0; k < windowCount; ++k) {
        const std::size_t pickIdx = std::size_t(rng.integer(0, int(windowCandidates.size()) - 1));
        const std::size_t w = windowCandidates[pickIdx];
        windowCandidates.erase(windowCandidates.begin() + std::ptrdiff_t(pickIdx));
        const double width = std::min(rng.uniform(1.0, 1.8), d.wallLength(w) - 1.6);
        const double sill = rng.uniform(0.85, 1.0), height = std::min(rng.uniform(1.1, 1.4), h - 0.3 - sill);
        double u0 = 0;
        if (width < 0.6 || !pickSpan(d, w, width, 0.8, u0)) continue;
        plans.push_back({w, OpeningType::Window, false, u0, u0 + width, sill, sill + height});
        // Room for the curtain beside the window.
        d.wallBusy[w].push_back({u0 - 0.25, u0 + width + 0.25});
        windowWalls.push_back(w);
    }
    if (rng.chance(0.6)) {
        // A closed door: anywhere there is space, including the walls of an L's inner corner.
        for (int attempt = 0; attempt < 8; ++attempt) {
            const std::size_t w = std::size_t(rng.integer(0, int(n) - 1));
            if (w == corridorWall) continue;
            const double width = rng.uniform(0.8, 0.9), height = std::min(2.0, h - 0.25);
            double u0 = 0;
            if (!pickSpan(d, w, width, 0.4, u0)) continue;
            plans.push_back({w, OpeningType::Door, false, u0, u0 + width, 0, height});
            d.wallBusy[w].push_back({u0, u0 + width});
            break;
        }
    }
    std::sort(plans.begin(), plans.end(), [](const OpeningPlan& a, const OpeningPlan& b) {
        return a.wall != b.wall ? a.wall < b.wall : a.u0 < b.u0;
    });

    // Openings in ground truth, and their leaves and panes.
    const Material frameWood{0.45, {150, 105, 70}, false};
    const Material glass{0.05, {200, 220, 235}, true};
    std::vector<std::vector<SlabHole>> holesLocal(n);
    for (const OpeningPlan& p : plans) {
        OpeningSpec o;
        o.id = "O" + std::to_string(s.openings.size() + 1);
        o.wall = s.walls[p.wall].id;
        o.type = p.type;
        o.open = p.open;
        o.widthM = p.u1 - p.u0;
        o.heightM = p.z1 - p.z0;
        o.sillM = p.z0;
        o.offsetM = 0.5 * (p.u0 + p.u1);
        o.centre = d.onWall(p.wall, o.offsetM, 0.5 * (p.z0 + p.z1));
        o.colour = p.type == OpeningType::Window ? Rgb8{245, 245, 245} : frameWood.colour;
        s.walls[p.wall].openings.push_back(o.id);
        const Eigen::Vector2d e = d.wallDir(p.wall), out = -d.wallInward(p.wall);
        const double yaw = std::atan2(e.y(), e.x());
        const Eigen::Vector2d mid = s.walls[p.wall].start + o.offsetM * e + 0.5 * t * out;
        if (p.type == OpeningType::Window) {
            s.primitives.push_back(makeBox(lift(mid, 0.5 * (p.z0 + p.z1)), {o.widthM, 0.01, o.heightM}, yaw, glass,
                                           SurfaceRole::Glass, o.id));
        } else if (p.type == OpeningType::Door && !p.open) {
            s.primitives.push_back(makeBox(lift(mid, 0.5 * p.z1), {o.widthM - 0.004, 0.04, o.heightM - 0.004}, yaw,
                                           frameWood, SurfaceRole::DoorLeaf, o.id));
        } else if (p.type == OpeningType::Door) {
            // The open leaf stands at right angles in the corridor, hinged at the door's start side.
            const double leaf = o.widthM - 0.02;
            const Eigen::Vector2d c = s.walls[p.wall].start + (p.u0 + 0.03) * e + (t + 0.5 * leaf + 0.01) * out;
            s.primitives.push_back(makeBox(lift(c, 0.5 * (o.heightM - 0.01)), {0.04, leaf, o.heightM - 0.01}, yaw,
                                           frameWood, SurfaceRole::DoorLeaf, o.id));
        }
        holesLocal[p.wall].push_back({p.u0, p.u1, p.type == OpeningType::Window || p.type == OpeningType::Hole ? p.z0 : -1.0, p.z1});
        s.openings.push_back(o);
    }

    // Wall slabs: local x along the wall, local y outward through the thickness, z up.
    for (std::size_t i = 0; i < n; ++i) {
        const WallSpec& w = s.walls[i];
        const Eigen::Vector2d e = d.wallDir(i), out = -d.wallInward(i);
        const double len = d.wallLength(i);
        const double extStart = cornerExtension(poly, i, t), extEnd = cornerExtension(poly, (i + 1) % n, t);
        const double x0 = -extStart, x1 = len + extEnd, zLo = -0.1, zHi = h + 0.1;
        Primitive slab;
        slab.kind = PrimitiveKind::HoledSlab;
        slab.material = Material{0.75, w.colour, false};
        slab.role = SurfaceRole::WallFace;
        slab.element = w.id;
        const double xc = 0.5 * (x0 + x1), zc = 0.5 * (zLo + zHi);
        slab.centre = lift(w.start + xc * e + 0.5 * t * out, zc);
        slab.axes.col(0) = Eigen::Vector3d(e.x(), e.y(), 0);
        slab.axes.col(1) = Eigen::Vector3d(out.x(), out.y(), 0);
        slab.axes.col(2) = Eigen::Vector3d::UnitZ();
        slab.half = Eigen::Vector3d(0.5 * (x1 - x0), 0.5 * t, 0.5 * (zHi - zLo));
        for (const SlabHole& hole : holesLocal[i]) slab.holes.push_back({hole.x0 - xc, hole.x1 - xc, hole.z0 - zc, hole.z1 - zc});
        s.primitives.push_back(slab);
    }

    // Floor and ceiling reach under the walls' full thickness, so door reveals show floor.
    const plan::Polygon outer = plan::offsetOutward(poly, t);
    s.primitives.push_back(makeHPolygon(outer, 0.0, Material{0.45, {168, 140, 110}, false}, SurfaceRole::Floor, "FLOOR"));
    s.primitives.push_back(makeHPolygon(outer, h, Material{0.85, {246, 246, 246}, false}, SurfaceRole::Ceiling, "CEILING"));

    if (corridorWall < n && std::any_of(plans.begin(), plans.end(), [&](const OpeningPlan& p) { return p.wall == corridorWall && p.open; })) {
        s.corridorWall = s.walls[corridorWall].id;
        const Eigen::Vector2d e = d.wallDir(corridorWall), out = -d.wallInward(corridorWall);
        const double yaw = std::atan2(e.y(), e.x());
        const double len = d.wallLength(corridorWall), widthC = 1.8, wt = 0.15;
        const Eigen::Vector2d a = s.walls[corridorWall].start;
        const Material corridorWallM{0.7, {210, 214, 205}, false}, corridorFloor{0.35, {120, 120, 128}, false};
        auto box = [&](double ua, double ub, double va, double vb, double za, double zb, const Material& m) {
            const Eigen::Vector2d c = a + 0.5 * (ua + ub) * e + 0.5 * (va + vb) * out;
            s.primitives.push_back(makeBox(lift(c, 0.5 * (za + zb)), {ub - ua, vb - va, zb - za}, yaw, m,
                                           SurfaceRole::Corridor, "CORRIDOR"));
        };
        box(-t - wt, len + t + wt, t + widthC, t + widthC + wt, -0.1, h + 0.1, corridorWallM); // far wall
        box(-t - wt, -t, t, t + widthC, -0.1, h + 0.1, corridorWallM);                         // end walls
        box(len + t, len + t + wt, t, t + widthC, -0.1, h + 0.1, corridorWallM);
        box(-t, len + t, t, t + widthC, -0.1, 0.0, corridorFloor);
        box(-t, len + t, t, t + widthC, h, h + 0.1, Material{0.8, {235, 235, 235}, false});
    }

    // Outdoors: a ground plane below the raised floor and a facade ~10 m beyond each window wall.
    s.primitives.push_back(makeGround(s.outdoorGroundZ, Material{0.3, {96, 110, 80}, false}, SurfaceRole::Outdoor, "OUTDOOR"));
    for (std::size_t w : windowWalls) {
        const Eigen::Vector2d e = d.wallDir(w), out = -d.wallInward(w);
        const Eigen::Vector2d mid = 0.5 * (s.walls[w].start + s.walls[w].end) + (t + 10.5) * out;
        const double zLo = s.outdoorGroundZ, zHi = zLo + 15.0;
        s.primitives.push_back(makeBox(lift(mid, 0.5 * (zLo + zHi)), {40.0, 1.0, zHi - zLo}, std::atan2(e.y(), e.x()),
                                       Material{0.5, {170, 120, 100}, false}, SurfaceRole::Outdoor, "OUTDOOR"));
    }
}

} // namespace scantag::sim::detail
