#pragma once
// Analytic ray-intersection primitives of the scene simulator. All coordinates are world metres,
// z up. A primitive is a plain value: build it with the factory functions, then intersect it from
// any number of threads (intersect() is const and allocation-free).
#include "core/sim/Material.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace scantag::sim {

enum class PrimitiveKind : std::uint8_t {
    Box,        // oriented box: centre, axes (columns), half extents
    HoledSlab,  // oriented box with rectangular through-holes along its local y (walls with openings)
    VCylinder,  // vertical cylinder with caps: centre xy, z range, radius
    Sphere,     // centre, radius
    Quad,       // two-sided rectangle: centre, axes (x, y in the plane, z the normal), half extents x, y
    HPolygon,   // two-sided horizontal polygon at centre.z(), any simple polygon in plan
    Ground,     // infinite horizontal plane at centre.z()
};

// A rectangular through-hole of a HoledSlab in the slab's local (x, z) coordinates, metres.
struct SlabHole {
    double x0, x1, z0, z1;
};

struct RayHit {
    double t = 0;                     // distance along the unit ray direction, metres
    Eigen::Vector3d normal;           // unit geometric normal of the surface hit, facing the ray
    bool mainFace = false;            // HoledSlab: the local -y face (the room side of a wall)
};

struct Primitive {
    PrimitiveKind kind = PrimitiveKind::Box;
    Material material;
    SurfaceRole role = SurfaceRole::Furniture;
    std::string element;              // ground-truth id of what this belongs to: "W1", "F3", "T2", ...

    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // columns: local x, y, z in world
    Eigen::Vector3d half = Eigen::Vector3d::Zero();     // half extents along the local axes
    double radius = 0;                                  // VCylinder, Sphere
    double z0 = 0, z1 = 0;                              // VCylinder
    std::vector<SlabHole> holes;                        // HoledSlab
    std::vector<Eigen::Vector2d> polygon;               // HPolygon, in plan

    // World-space bounds; Ground is unbounded in x and y.
    Eigen::AlignedBox3d bounds() const;

    // Nearest intersection with t in (tMin, tMax) of the ray origin + t * dir (dir unit length).
    std::optional<RayHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double tMin,
                                    double tMax) const;

    // True when p lies strictly inside the solid by more than marginM (Box, HoledSlab, VCylinder,
    // Sphere; surfaces have no interior and return false).
    bool containsStrictly(const Eigen::Vector3d& p, double marginM) const;
};

// A box of size (w, d, h) centred at centre, rotated by yawRad about z.
Primitive makeBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& sizeM, double yawRad, Material m,
                  SurfaceRole role, std::string element);
Primitive makeCylinder(const Eigen::Vector2d& centreXy, double z0, double z1, double radiusM, Material m,
                       SurfaceRole role, std::string element);
Primitive makeSphere(const Eigen::Vector3d& centre, double radiusM, Material m, SurfaceRole role,
                     std::string element);
// A rectangle centred at centre spanning +-halfU along u and +-halfV along v (u, v orthonormal).
Primitive makeQuad(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double halfU,
                   double halfV, Material m, SurfaceRole role, std::string element);
Primitive makeHPolygon(std::vector<Eigen::Vector2d> polygon, double z, Material m, SurfaceRole role,
                       std::string element);
Primitive makeGround(double z, Material m, SurfaceRole role, std::string element);

} // namespace scantag::sim
