#pragma once
// A hand-made room with known geometry for structure tests (widgets and GUI): no detection needed.
#include "core/model/StructureSection.h"

#include <cmath>
#include <string>

namespace scantag::testing {

// A 4 m x 3 m room, 2.5 m high, floor at z = 0.1; wall W1 along y = 0 with a door O1 at 1.0..1.9 m.
inline model::StructureSection handMadeRoom() {
    model::StructureSection s;
    s.floor.z = 0.1;
    s.ceiling.z = 2.6;
    s.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    const Eigen::Vector2d c[4] = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    for (int i = 0; i < 4; ++i) {
        structure::Wall w;
        w.id = "W" + std::to_string(i + 1);
        w.start = c[i];
        w.end = c[(i + 1) % 4];
        const Eigen::Vector2d d = (w.end - w.start).normalized(), n(-d.y(), d.x());
        w.plane = {n.x(), n.y(), 0, -n.dot(w.start)};
        w.heightM = 2.5;
        w.labels.cellM = 0.1;
        w.labels.cols = int(std::ceil((w.end - w.start).norm() / 0.1 - 1e-9));
        w.labels.rows = 25;
        for (int r = 0; r < w.labels.rows; ++r)
            for (int col = 0; col < w.labels.cols; ++col)
                w.labels.cells.push_back(structure::CellLabel((r * 7 + col * 3 + i) % 4));
        s.walls.push_back(w);
    }
    structure::Opening o;
    o.id = "O1";
    o.wall = "W1";
    o.kind = structure::OpeningKind::Door;
    o.u0 = 1.0, o.u1 = 1.9, o.z0 = 0, o.z1 = 2.1;
    o.seenU0 = o.u0, o.seenU1 = o.u1, o.seenZ0 = o.z0, o.seenZ1 = o.z1;
    o.centre = {1.45, 0, 0.1 + 1.05};
    s.openings.push_back(o);
    return s;
}

// The same room with moldings: an architrave M1 framing the door (8 cm faces), skirting runs M2
// and M3 on W1 either side of it, a crown M4 along W1 and a skirting M5 along W3.
inline model::StructureSection handMadeRoomWithMoldings() {
    model::StructureSection s = handMadeRoom();
    auto add = [&](std::string id, structure::MoldingKind k, std::string wall, double u0, double u1, double z0, double z1,
                   double profile, std::string opening = {}) {
        structure::Molding m;
        m.id = std::move(id);
        m.kind = k;
        m.wall = std::move(wall);
        m.opening = std::move(opening);
        m.u0 = u0, m.u1 = u1, m.z0 = z0, m.z1 = z1;
        m.profileM = profile;
        m.depthM = 0.015;
        m.lengthM = k == structure::MoldingKind::Architrave ? 2 * (2.1 + 0.04) + (0.9 + 0.08) : u1 - u0;
        m.tag = "3034000000000000000000" + std::to_string(10 + s.moldings.size());
        s.moldings.push_back(m);
    };
    using K = structure::MoldingKind;
    add("M1", K::Architrave, "W1", 0.92, 1.98, 0.0, 2.18, 0.08, "O1");
    add("M2", K::Skirting, "W1", 0.0, 0.92, 0.0, 0.1, 0.1);
    add("M3", K::Skirting, "W1", 1.98, 4.0, 0.0, 0.1, 0.1);
    add("M4", K::Crown, "W1", 0.0, 4.0, 2.42, 2.5, 0.08);
    add("M5", K::Skirting, "W3", 0.0, 4.0, 0.0, 0.1, 0.1);
    return s;
}

} // namespace scantag::testing
