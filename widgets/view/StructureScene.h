#pragma once
// What the 3D view draws of a room's structure: planar shapes in world metres, each with the id
// of the element it shows (the caller's key, e.g. "W1"). Patches are filled translucently
// (floor, ceiling, walls, columns); frames are outlines (openings). Plain values.
#include <Eigen/Core>

#include <QString>

#include <array>
#include <vector>

namespace scantag::widgets {

struct StructureShape {
    enum class Style { Patch, Frame };
    QString id;
    Style style = Style::Patch;
    std::vector<Eigen::Vector3d> outline; // world metres, a closed planar polygon (may be concave)
    std::array<double, 3> rgb{0.6, 0.7, 0.8};
    double opacity = 0.3;                 // patches only
};

struct StructureScene {
    std::vector<StructureShape> shapes;
};

} // namespace scantag::widgets
