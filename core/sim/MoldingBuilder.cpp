// Moldings of the simulated room (Valero et al. 2011, ref. [29] of 000): skirting boards along the
// floor, a crown molding along the ceiling in most rooms, and architraves framing the doors and
// most windows. Sizes are those of common timber profiles: faces 6-12 cm, 1.2-2.2 cm proud.
#include "core/sim/SceneDraft.h"

#include <algorithm>
#include <cmath>

namespace scantag::sim::detail {

namespace {

// Their own random source: turning moldings on must not move any other element of the scene.
constexpr std::uint64_t kMoldingStream = 0x6d6f6c64696e6773ull; // "moldings"

} // namespace

void addMoldings(SceneDraft& d) {
    SceneSpec& s = d.spec;
    SceneRandom rng(s.options.seed ^ kMoldingStream);
    const double h = s.ceilingZ;
    const Material paint{0.8, {244, 242, 236}, false};
    const double skirtH = rng.uniform(0.07, 0.12), skirtD = rng.uniform(0.012, 0.018);
    const bool crown = rng.chance(0.7);
    const double crownH = rng.uniform(0.06, 0.10), crownD = rng.uniform(0.015, 0.022);

    auto box = [&](std::size_t w, double u0, double u1, double z0, double z1, double depth, const std::string& id) {
        const Eigen::Vector2d e = d.wallDir(w);
        s.primitives.push_back(makeBox(d.onWall(w, 0.5 * (u0 + u1), 0.5 * (z0 + z1), 0.5 * depth), {u1 - u0, depth, z1 - z0},
                                       std::atan2(e.y(), e.x()), paint, SurfaceRole::Molding, id));
    };
    auto nextId = [&] { return "M" + std::to_string(s.moldings.size() + 1); };

    for (std::size_t w = 0; w < s.walls.size(); ++w) {
        const WallSpec& wall = s.walls[w];
        std::vector<std::pair<double, double>> doorSpans;
        for (const OpeningSpec& o : s.openings) {
            if (o.wall != wall.id) continue;
            const double u0 = o.offsetM - 0.5 * o.widthM, u1 = o.offsetM + 0.5 * o.widthM;
            const double z0 = o.sillM, z1 = o.sillM + o.heightM;
            const bool door = o.type == OpeningType::Door;
            const bool framed = door || (o.type == OpeningType::Window && rng.chance(0.8));
            if (!framed) {
                if (door) doorSpans.emplace_back(u0, u1);
                continue;
            }
            const double wd = rng.uniform(0.06, 0.09), dp = rng.uniform(0.012, 0.02);
            MoldingSpec m;
            m.id = nextId();
            m.kind = "architrave";
            m.wall = wall.id;
            m.opening = o.id;
            m.u0 = u0 - wd;
            m.u1 = u1 + wd;
            m.z0 = door ? 0.0 : z0 - wd;
            m.z1 = z1 + wd;
            m.profileM = wd;
            m.depthM = dp;
            m.lengthM = door ? 2 * (o.heightM + 0.5 * wd) + (o.widthM + wd) : 2 * (o.heightM + wd) + 2 * (o.widthM + wd);
            m.colour = paint.colour;
            box(w, m.u0, u0, m.z0, m.z1, dp, m.id);      // jambs, full height
            box(w, u1, m.u1, m.z0, m.z1, dp, m.id);
            box(w, u0, u1, z1, m.z1, dp, m.id);          // head
            if (!door) box(w, u0, u1, m.z0, z0, dp, m.id); // under the sill
            if (door) doorSpans.emplace_back(m.u0, m.u1);
            s.moldings.push_back(m);
        }
        // Skirting in runs between the doors' frames.
        std::sort(doorSpans.begin(), doorSpans.end());
        const double len = d.wallLength(w);
        double from = 0;
        doorSpans.emplace_back(len, len);
        for (const auto& [a, b] : doorSpans) {
            if (a - from >= 0.05) {
                MoldingSpec m;
                m.id = nextId();
                m.kind = "skirting";
                m.wall = wall.id;
                m.u0 = from;
                m.u1 = a;
                m.z0 = 0;
                m.z1 = skirtH;
                m.profileM = skirtH;
                m.depthM = skirtD;
                m.lengthM = a - from;
                m.colour = paint.colour;
                box(w, from, a, 0, skirtH, skirtD, m.id);
                s.moldings.push_back(m);
            }
            from = std::max(from, b);
        }
        if (crown) {
            MoldingSpec m;
            m.id = nextId();
            m.kind = "crown";
            m.wall = wall.id;
            m.u0 = 0;
            m.u1 = len;
            m.z0 = h - crownH;
            m.z1 = h;
            m.profileM = crownH;
            m.depthM = crownD;
            m.lengthM = len;
            m.colour = paint.colour;
            box(w, 0, len, h - crownH, h, crownD, m.id);
            s.moldings.push_back(m);
        }
    }
}

} // namespace scantag::sim::detail
