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

} // namespace scantag::testing
