#pragma once
// Surface properties of simulated geometry and the role a surface plays in the scene, so every
// simulated point can be traced back to what it hit (semantic ground truth per point).
#include "core/geometry/Cloud.h"

#include <cstdint>
#include <string_view>

namespace scantag::sim {

struct Material {
    double albedo = 0.6;          // 0..1, scales the simulated intensity
    Rgb8 colour{200, 200, 200};   // what the scanner's camera would see
    bool transparent = false;     // glass: the laser passes straight through
};

// What a simulated return hit. WallFace is only the room-facing surface of a room wall, so tests
// can check those points against the wall's plane; reveals, edges and outer faces are WallOther.
enum class SurfaceRole : std::uint8_t {
    WallFace,
    WallOther,
    Floor,
    Ceiling,
    DoorLeaf,
    Glass,
    Furniture,
    Column,
    Clutter,
    Poster,
    Curtain,
    Target,
    TargetMount,
    Corridor,
    Outdoor,
    Molding,
};

std::string_view toString(SurfaceRole role);

} // namespace scantag::sim
