// Furniture, clutter and wall decor. Each piece is placed by rejection sampling against the room
// polygon and the floor and wall space already taken, so the same seed always gives the same room.
#include "core/sim/SceneDraft.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace scantag::sim::detail {

namespace {

constexpr double kPi = std::numbers::pi;

struct Piece {
    FurnitureSpec spec;
    std::vector<Primitive> parts;
};

Eigen::Vector3d at(const Eigen::Vector2d& c, double z) { return {c.x(), c.y(), z}; }

// A box given in the piece's local frame (x width, y depth, z up from the floor).
Primitive localBox(const plan::Footprint& f, double lx, double ly, double z0, double sx, double sy, double sz,
                   const Material& m, SurfaceRole role, const std::string& id) {
    const Eigen::Vector2d ux(std::cos(f.yawRad), std::sin(f.yawRad)), uy(-std::sin(f.yawRad), std::cos(f.yawRad));
    return makeBox(at(f.centre + lx * ux + ly * uy, z0 + 0.5 * sz), {sx, sy, sz}, f.yawRad, m, role, id);
}

std::string nextId(const SceneDraft& d) { return "F" + std::to_string(d.spec.furniture.size() + 1); }

void commit(SceneDraft& d, Piece piece, const plan::Footprint& f) {
    piece.spec.centre = at(f.centre, 0.5 * piece.spec.dimsM.z());
    piece.spec.yawDeg = f.yawRad * 180.0 / kPi;
    for (auto& p : piece.parts) d.spec.primitives.push_back(std::move(p));
    d.spec.furniture.push_back(std::move(piece.spec));
    d.occupied.push_back(f);
}

// Free-standing placement: random position and yaw, wallClearanceM from walls, clearanceM from
// other pieces.
bool placeFree(SceneDraft& d, double widthM, double depthM, double wallClearanceM, double clearanceM,
               plan::Footprint& out) {
    Eigen::AlignedBox2d box;
    for (const auto& v : d.spec.roomPolygon) box.extend(v);
    for (int attempt = 0; attempt < 200; ++attempt) {
        plan::Footprint f;
        f.centre = Eigen::Vector2d(d.rng.uniform(box.min().x(), box.max().x()), d.rng.uniform(box.min().y(), box.max().y()));
        f.yawRad = d.rng.uniform(0, 2 * kPi);
        f.width = widthM;
        f.depth = depthM;
        if (plan::fitsInside(d.spec.roomPolygon, f, wallClearanceM) && d.floorFree(f, clearanceM)) {
            out = f;
            return true;
        }
    }
    return false;
}

Piece table(SceneDraft& d, const plan::Footprint& f, double topM) {
    Piece p;
    p.spec.id = nextId(d);
    p.spec.type = "table";
    p.spec.dimsM = {f.width, f.depth, topM};
    p.spec.topHeightM = topM;
    p.spec.topAreaM2 = f.width * f.depth;
    const Material wood{0.5, {d.rng.chance(0.5) ? std::uint8_t(181) : std::uint8_t(120), 140, 100}, false};
    p.spec.colour = wood.colour;
    const double top = 0.03, leg = 0.05, inset = 0.06;
    p.parts.push_back(localBox(f, 0, 0, topM - top, f.width, f.depth, top, wood, SurfaceRole::Furniture, p.spec.id));
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            p.parts.push_back(localBox(f, sx * (0.5 * f.width - inset), sy * (0.5 * f.depth - inset), 0, leg, leg,
                                       topM - top, wood, SurfaceRole::Furniture, p.spec.id));
    return p;
}

Piece chair(SceneDraft& d, const plan::Footprint& f, bool starBase) {
    Piece p;
    p.spec.id = nextId(d);
    p.spec.type = "chair";
    p.spec.kind = starBase ? "star_base" : "four_legs";
    const Material frame{0.35, starBase ? Rgb8{40, 40, 45} : Rgb8{130, 90, 60}, false};
    const Material seat{0.4, starBase ? Rgb8{30, 60, 120} : Rgb8{150, 110, 80}, false};
    p.spec.colour = seat.colour;
    const double seatW = starBase ? 0.48 : 0.44, seatTop = starBase ? 0.48 : 0.46, seatT = 0.04, back = 0.42;
    const double seatBottom = seatTop - seatT;
    p.parts.push_back(localBox(f, 0, 0, seatBottom, seatW, seatW, seatT, seat, SurfaceRole::Furniture, p.spec.id));
    p.parts.push_back(localBox(f, 0, -0.5 * seatW + 0.015, seatTop, seatW, 0.03, back, seat, SurfaceRole::Furniture, p.spec.id));
    p.spec.legLengthM = seatBottom;
    if (starBase) {
        const double arm = 0.30;
        p.parts.push_back(makeCylinder(f.centre, 0.06, seatBottom, 0.025, frame, SurfaceRole::Furniture, p.spec.id));
        for (int k = 0; k < 5; ++k) {
            const double a = f.yawRad + k * 2 * kPi / 5;
            const Eigen::Vector2d c = f.centre + 0.5 * arm * Eigen::Vector2d(std::cos(a), std::sin(a));
            p.parts.push_back(makeBox(at(c, 0.04), {arm, 0.04, 0.04}, a, frame, SurfaceRole::Furniture, p.spec.id));
        }
        p.spec.legSeparationM = 2 * arm * std::sin(kPi / 5);
        p.spec.dimsM = {2 * arm, 2 * arm, seatTop + back};
    } else {
        const double leg = 0.03, off = 0.5 * seatW - 0.03;
        for (int sx : {-1, 1})
            for (int sy : {-1, 1})
                p.parts.push_back(localBox(f, sx * off, sy * off, 0, leg, leg, seatBottom, frame, SurfaceRole::Furniture, p.spec.id));
        p.spec.legSeparationM = 2 * off;
        p.spec.dimsM = {seatW, seatW, seatTop + back};
    }
    return p;
}

Piece sofa(SceneDraft& d, const plan::Footprint& f) {
    Piece p;
    p.spec.id = nextId(d);
    p.spec.type = "sofa";
    const Material fabric{0.35, {d.rng.chance(0.5) ? std::uint8_t(90) : std::uint8_t(150), 70, 60}, false};
    p.spec.colour = fabric.colour;
    const double w = f.width, dep = f.depth, arm = 0.15, seatH = 0.42, backH = 0.85, backD = 0.2, armH = 0.62;
    p.parts.push_back(localBox(f, 0, 0.5 * backD, 0, w - 2 * arm, dep - backD, seatH, fabric, SurfaceRole::Furniture, p.spec.id));
    p.parts.push_back(localBox(f, 0, -0.5 * dep + 0.5 * backD, 0, w, backD, backH, fabric, SurfaceRole::Furniture, p.spec.id));
    for (int sx : {-1, 1})
        p.parts.push_back(localBox(f, sx * (0.5 * w - 0.5 * arm), 0.5 * backD, 0, arm, dep - backD, armH, fabric,
                                   SurfaceRole::Furniture, p.spec.id));
    p.spec.dimsM = {w, dep, backH};
    p.spec.seatAreaM2 = (w - 2 * arm) * (dep - backD);
    p.spec.volumeM3 = (w - 2 * arm) * (dep - backD) * seatH + w * backD * backH + 2 * arm * (dep - backD) * armH;
    return p;
}

bool placeWardrobe(SceneDraft& d) {
    const double w = d.rng.uniform(0.8, 1.6), dep = d.rng.uniform(0.5, 0.6);
    const double h = std::min(d.rng.uniform(1.8, 2.2), d.spec.ceilingZ - 0.2);
    for (int attempt = 0; attempt < 60; ++attempt) {
        const std::size_t wi = std::size_t(d.rng.integer(0, int(d.spec.walls.size()) - 1));
        const double len = d.wallLength(wi);
        if (len < w + 0.6) continue;
        const double u = d.rng.uniform(0.3 + 0.5 * w, len - 0.3 - 0.5 * w);
        if (!d.wallFree(wi, u - 0.5 * w, u + 0.5 * w, 0.1)) continue;
        const Eigen::Vector2d e = d.wallDir(wi);
        plan::Footprint f;
        // 1 mm off the wall: touching but not coincident faces, so the nearest hit is unambiguous.
        f.centre = d.spec.walls[wi].start + u * e + (0.001 + 0.5 * dep) * d.wallInward(wi);
        f.yawRad = std::atan2(e.y(), e.x());
        f.width = w;
        f.depth = dep;
        if (!plan::fitsInside(d.spec.roomPolygon, f, 0.0005) || !d.floorFree(f, 0.15)) continue;
        Piece p;
        p.spec.id = nextId(d);
        p.spec.type = "wardrobe";
        p.spec.dimsM = {w, dep, h};
        const Material m{0.55, {d.rng.chance(0.5) ? std::uint8_t(230) : std::uint8_t(110), 200, 170}, false};
        p.spec.colour = m.colour;
        p.parts.push_back(localBox(f, 0, 0, 0, w, dep, h, m, SurfaceRole::Furniture, p.spec.id));
        d.wallBusy[wi].push_back({u - 0.5 * w, u + 0.5 * w});
        commit(d, std::move(p), f);
        return true;
    }
    return false;
}

void placeColumn(SceneDraft& d) {
    const bool round = d.rng.chance(0.5);
    const double size = round ? d.rng.uniform(0.3, 0.44) : d.rng.uniform(0.3, 0.4);
    plan::Footprint f;
    if (!placeFree(d, size, size, 1.0, 0.6, f)) return;
    if (!round) f.yawRad = 0;
    Piece p;
    p.spec.id = nextId(d);
    p.spec.type = "column";
    p.spec.kind = round ? "cylinder" : "square";
    p.spec.dimsM = {size, size, d.spec.ceilingZ};
    const Material m{0.7, {225, 225, 220}, false};
    p.spec.colour = m.colour;
    if (round)
        p.parts.push_back(makeCylinder(f.centre, -0.05, d.spec.ceilingZ + 0.05, 0.5 * size, m, SurfaceRole::Column, p.spec.id));
    else
        p.parts.push_back(makeBox(at(f.centre, 0.5 * d.spec.ceilingZ), {size, size, d.spec.ceilingZ + 0.1}, 0, m,
                                  SurfaceRole::Column, p.spec.id));
    commit(d, std::move(p), f);
}

void placePosters(SceneDraft& d) {
    const int count = d.rng.integer(1, 3);
    for (int k = 0, attempts = 0; k < count && attempts < 60; ++attempts) {
        const std::size_t wi = std::size_t(d.rng.integer(0, int(d.spec.walls.size()) - 1));
        const double w = d.rng.uniform(0.5, 0.9), h = d.rng.uniform(0.6, 1.0);
        const double zc = std::min(d.rng.uniform(1.3, 1.7), d.spec.ceilingZ - 0.15 - 0.5 * h);
        const double len = d.wallLength(wi);
        if (len < w + 0.6) continue;
        const double u = d.rng.uniform(0.3 + 0.5 * w, len - 0.3 - 0.5 * w);
        if (!d.wallFree(wi, u - 0.5 * w, u + 0.5 * w, 0.1)) continue;
        DecorSpec poster;
        poster.id = "P" + std::to_string(k + 1);
        poster.type = "poster";
        poster.wall = d.spec.walls[wi].id;
        poster.widthM = w;
        poster.heightM = h;
        poster.standoffM = 0.002;
        poster.centre = d.onWall(wi, u, zc, poster.standoffM);
        const bool dark = d.rng.chance(0.5);
        poster.colour = dark ? Rgb8{40, 50, 90} : Rgb8{250, 200, 40};
        const Eigen::Vector2d e = d.wallDir(wi);
        d.spec.primitives.push_back(makeQuad(poster.centre, {e.x(), e.y(), 0}, Eigen::Vector3d::UnitZ(), 0.5 * w, 0.5 * h,
                                             Material{dark ? 0.15 : 0.95, poster.colour, false}, SurfaceRole::Poster,
                                             poster.id));
        d.wallBusy[wi].push_back({u - 0.5 * w, u + 0.5 * w});
        d.spec.decor.push_back(poster);
        ++k;
    }
}

// A pleated curtain over the start side of the first window: a zig-zag of narrow panels whose
// mean plane stands a few centimetres in front of the wall.
void placeCurtain(SceneDraft& d) {
    for (const OpeningSpec& o : d.spec.openings) {
        if (o.type != OpeningType::Window) continue;
        std::size_t wi = 0;
        while (d.spec.walls[wi].id != o.wall) ++wi;
        const double u0 = o.offsetM - 0.5 * o.widthM - 0.15, u1 = o.offsetM - 0.5 * o.widthM + 0.45 * o.widthM;
        const double z0 = std::max(0.3, o.sillM - 0.1), z1 = std::min(d.spec.ceilingZ - 0.05, o.sillM + o.heightM + 0.2);
        const double standoff = 0.08, amplitude = 0.025, pleat = 0.05;
        DecorSpec c;
        c.id = "C1";
        c.type = "curtain";
        c.wall = o.wall;
        c.widthM = u1 - u0;
        c.heightM = z1 - z0;
        c.standoffM = standoff;
        c.centre = d.onWall(wi, 0.5 * (u0 + u1), 0.5 * (z0 + z1), standoff);
        c.colour = Rgb8{170, 40, 50};
        const Eigen::Vector2d e = d.wallDir(wi), in = d.wallInward(wi);
        const int panels = int(std::ceil((u1 - u0) / pleat));
        const double step = (u1 - u0) / panels;
        for (int k = 0; k < panels; ++k) {
            const double sa = (k % 2 == 0) ? -amplitude : amplitude;
            const Eigen::Vector2d a = d.spec.walls[wi].start + (u0 + k * step) * e + (standoff + sa) * in;
            const Eigen::Vector2d b = d.spec.walls[wi].start + (u0 + (k + 1) * step) * e + (standoff - sa) * in;
            const Eigen::Vector2d mid = 0.5 * (a + b), dir = (b - a).normalized();
            d.spec.primitives.push_back(makeQuad(at(mid, 0.5 * (z0 + z1)), {dir.x(), dir.y(), 0}, Eigen::Vector3d::UnitZ(),
                                                 0.5 * (b - a).norm(), 0.5 * (z1 - z0), Material{0.5, c.colour, false},
                                                 SurfaceRole::Curtain, c.id));
        }
        plan::Footprint f;
        f.centre = d.spec.walls[wi].start + 0.5 * (u0 + u1) * e + standoff * in;
        f.yawRad = std::atan2(e.y(), e.x());
        f.width = u1 - u0;
        f.depth = 2 * amplitude + 0.02;
        d.occupied.push_back(f);
        d.spec.decor.push_back(c);
        return;
    }
}

} // namespace

Status furnish(SceneDraft& d) {
    if (!d.spec.options.furnished) return {};
    // The wardrobe first: it needs the longest free stretch of wall.
    if (!placeWardrobe(d))
        return makeError(ErrorCode::Degenerate, "scene generator: seed " + std::to_string(d.spec.options.seed) +
                                                    ": no wall has room for the wardrobe");
    placeCurtain(d);
    placePosters(d);
    if (d.rng.chance(0.5)) placeColumn(d);
    // Big pieces shrink when the room is crowded: a smaller table beats no table.
    const int tables = d.rng.integer(1, 2);
    for (int k = 0; k < tables; ++k) {
        plan::Footprint f;
        const double w = d.rng.uniform(1.2, 1.8), dep = d.rng.uniform(0.7, 0.9), top = d.rng.uniform(0.72, 0.76);
        for (double scale : {1.0, 0.8, 0.65})
            if (placeFree(d, w * scale, dep * scale, 0.3, 0.35, f)) {
                commit(d, table(d, f, top), f);
                break;
            }
    }
    {
        plan::Footprint f;
        const double w = d.rng.uniform(1.6, 2.2), dep = d.rng.uniform(0.85, 0.95);
        for (double scale : {1.0, 0.85, 0.75})
            if (placeFree(d, w * scale, dep, 0.2, 0.35, f)) {
                commit(d, sofa(d, f), f);
                break;
            }
    }
    const int chairs = d.rng.integer(2, 4);
    for (int k = 0; k < chairs; ++k) {
        const bool star = d.rng.chance(0.5);
        plan::Footprint f;
        const double size = star ? 0.6 : 0.44;
        if (placeFree(d, size, size, 0.3, 0.25, f)) commit(d, chair(d, f, star), f);
    }
    const int boxes = d.rng.integer(2, 4);
    for (int k = 0; k < boxes; ++k) {
        plan::Footprint f;
        const double w = d.rng.uniform(0.25, 0.6), dep = d.rng.uniform(0.25, 0.6), h = d.rng.uniform(0.2, 0.6);
        if (!placeFree(d, w, dep, 0.15, 0.2, f)) continue;
        Piece p;
        p.spec.id = nextId(d);
        p.spec.type = "box";
        p.spec.dimsM = {w, dep, h};
        const Material card{0.5, {190, 150, 100}, false};
        p.spec.colour = card.colour;
        p.parts.push_back(localBox(f, 0, 0, 0, w, dep, h, card, SurfaceRole::Clutter, p.spec.id));
        commit(d, std::move(p), f);
    }
    int tablesPlaced = 0, chairsPlaced = 0;
    for (const auto& f : d.spec.furniture) {
        tablesPlaced += f.type == "table";
        chairsPlaced += f.type == "chair";
    }
    if (tablesPlaced == 0 || chairsPlaced == 0)
        return makeError(ErrorCode::Degenerate, "scene generator: seed " + std::to_string(d.spec.options.seed) +
                                                    ": room too crowded for a table and a chair");
    return {};
}

} // namespace scantag::sim::detail
