#include "core/sim/Primitive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::sim {

std::string_view toString(SurfaceRole role) {
    switch (role) {
    case SurfaceRole::WallFace: return "wall_face";
    case SurfaceRole::WallOther: return "wall_other";
    case SurfaceRole::Floor: return "floor";
    case SurfaceRole::Ceiling: return "ceiling";
    case SurfaceRole::DoorLeaf: return "door_leaf";
    case SurfaceRole::Glass: return "glass";
    case SurfaceRole::Furniture: return "furniture";
    case SurfaceRole::Column: return "column";
    case SurfaceRole::Clutter: return "clutter";
    case SurfaceRole::Poster: return "poster";
    case SurfaceRole::Curtain: return "curtain";
    case SurfaceRole::Target: return "target";
    case SurfaceRole::TargetMount: return "target_mount";
    case SurfaceRole::Corridor: return "corridor";
    case SurfaceRole::Outdoor: return "outdoor";
    case SurfaceRole::Molding: return "molding";
    }
    return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test on one local axis: narrows [t0, t1]; remembers which axis bounds the entry.
inline bool clipAxis(double o, double d, double lo, double hi, double& t0, double& t1, int axis, int& enterAxis,
                     int& exitAxis) {
    if (d == 0.0) return o >= lo && o <= hi;
    const double inv = 1.0 / d;
    double a = (lo - o) * inv, b = (hi - o) * inv;
    if (a > b) std::swap(a, b);
    if (a > t0) { t0 = a; enterAxis = axis; }
    if (b < t1) { t1 = b; exitAxis = axis; }
    return t0 <= t1;
}

bool pointInPolygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto& a = poly[i];
        const auto& b = poly[j];
        if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) inside = !inside;
    }
    return inside;
}

Eigen::Vector3d facing(const Eigen::Vector3d& n, const Eigen::Vector3d& dir) { return n.dot(dir) > 0 ? -n : n; }

std::optional<RayHit> intersectBoxLike(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double tMin, double tMax) {
    const Eigen::Vector3d o = p.axes.transpose() * (origin - p.centre);
    const Eigen::Vector3d d = p.axes.transpose() * dir;
    double t0 = -kInf, t1 = kInf;
    int enter = -1, exit = -1;
    for (int a = 0; a < 3; ++a)
        if (!clipAxis(o[a], d[a], -p.half[a], p.half[a], t0, t1, a, enter, exit)) return std::nullopt;
    if (t1 <= tMin || t0 >= tMax) return std::nullopt;
    // A ray starting inside a solid never happens for scanners; treat it as a miss rather than
    // reporting the far side, which would create phantom points.
    if (t0 <= tMin) return std::nullopt;
    double t = t0;
    int axis = enter;
    if (p.kind == PrimitiveKind::HoledSlab && !p.holes.empty()) {
        // The solid part of the ray is [t0, t1] minus the intervals inside through-holes. Walk
        // forward: while t sits inside a hole, jump to where the ray leaves that hole (a reveal).
        bool moved = true;
        while (moved && t < t1) {
            moved = false;
            for (const SlabHole& h : p.holes) {
                double a = -kInf, b = kInf;
                int ea = -1, xa = -1;
                if (!clipAxis(o.x(), d.x(), h.x0, h.x1, a, b, 0, ea, xa)) continue;
                if (!clipAxis(o.z(), d.z(), h.z0, h.z1, a, b, 2, ea, xa)) continue;
                if (a <= t && t < b) {
                    t = b;
                    axis = xa;
                    moved = true;
                }
            }
        }
        if (t >= t1 || axis < 0) return std::nullopt;
    }
    if (t >= tMax || axis < 0) return std::nullopt;
    RayHit hit;
    hit.t = t;
    Eigen::Vector3d nLocal = Eigen::Vector3d::Zero();
    nLocal[axis] = d[axis] > 0 ? -1.0 : 1.0;
    hit.normal = p.axes * nLocal;
    hit.mainFace = (p.kind == PrimitiveKind::HoledSlab && axis == 1 && d.y() > 0 && t == t0);
    return hit;
}

std::optional<RayHit> intersectCylinder(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                        double tMin, double tMax) {
    const double ox = origin.x() - p.centre.x(), oy = origin.y() - p.centre.y();
    const double a = dir.x() * dir.x() + dir.y() * dir.y();
    const double r2 = p.radius * p.radius;
    double best = kInf;
    Eigen::Vector3d n;
    if (a > 0) {
        const double b = ox * dir.x() + oy * dir.y();
        const double c = ox * ox + oy * oy - r2;
        const double disc = b * b - a * c;
        if (disc >= 0) {
            const double t = (-b - std::sqrt(disc)) / a; // outer surface only: scanners are never inside
            const double z = origin.z() + t * dir.z();
            if (t > tMin && t < tMax && z >= p.z0 && z <= p.z1) {
                best = t;
                n = Eigen::Vector3d(ox + t * dir.x(), oy + t * dir.y(), 0).normalized();
            }
        }
    }
    if (dir.z() != 0) {
        for (double zc : {p.z0, p.z1}) {
            const double t = (zc - origin.z()) / dir.z();
            if (t <= tMin || t >= tMax || t >= best) continue;
            const double x = ox + t * dir.x(), y = oy + t * dir.y();
            if (x * x + y * y <= r2) {
                best = t;
                n = Eigen::Vector3d(0, 0, zc == p.z0 ? -1 : 1);
            }
        }
    }
    if (best == kInf) return std::nullopt;
    return RayHit{best, facing(n, dir), false};
}

std::optional<RayHit> intersectSphere(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double tMin, double tMax) {
    const Eigen::Vector3d oc = origin - p.centre;
    const double b = oc.dot(dir);
    const double c = oc.squaredNorm() - p.radius * p.radius;
    const double disc = b * b - c;
    if (disc < 0) return std::nullopt;
    const double t = -b - std::sqrt(disc);
    if (t <= tMin || t >= tMax) return std::nullopt;
    return RayHit{t, (oc + t * dir).normalized(), false};
}

std::optional<RayHit> intersectPlaneLike(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                         double tMin, double tMax) {
    const Eigen::Vector3d n = p.axes.col(2);
    const double denom = n.dot(dir);
    if (denom == 0) return std::nullopt;
    const double t = n.dot(p.centre - origin) / denom;
    if (t <= tMin || t >= tMax) return std::nullopt;
    const Eigen::Vector3d q = origin + t * dir;
    if (p.kind == PrimitiveKind::Quad) {
        const Eigen::Vector3d l = q - p.centre;
        if (std::abs(l.dot(p.axes.col(0))) > p.half.x() || std::abs(l.dot(p.axes.col(1))) > p.half.y())
            return std::nullopt;
    } else if (p.kind == PrimitiveKind::HPolygon) {
        if (!pointInPolygon(p.polygon, q.x(), q.y())) return std::nullopt;
    }
    return RayHit{t, facing(n, dir), false};
}

Material checked(Material m) {
    m.albedo = std::clamp(m.albedo, 0.0, 1.0);
    return m;
}

} // namespace

Eigen::AlignedBox3d Primitive::bounds() const {
    switch (kind) {
    case PrimitiveKind::Box:
    case PrimitiveKind::HoledSlab:
    case PrimitiveKind::Quad: {
        const Eigen::Vector3d ext = axes.cwiseAbs() * half;
        return {centre - ext, centre + ext};
    }
    case PrimitiveKind::VCylinder:
        return {Eigen::Vector3d(centre.x() - radius, centre.y() - radius, z0),
                Eigen::Vector3d(centre.x() + radius, centre.y() + radius, z1)};
    case PrimitiveKind::Sphere:
        return {centre - Eigen::Vector3d::Constant(radius), centre + Eigen::Vector3d::Constant(radius)};
    case PrimitiveKind::HPolygon: {
        Eigen::AlignedBox3d b;
        for (const auto& v : polygon) b.extend(Eigen::Vector3d(v.x(), v.y(), centre.z()));
        return b;
    }
    case PrimitiveKind::Ground:
        return {Eigen::Vector3d(-kInf, -kInf, centre.z()), Eigen::Vector3d(kInf, kInf, centre.z())};
    }
    return {};
}

std::optional<RayHit> Primitive::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double tMin,
                                           double tMax) const {
    switch (kind) {
    case PrimitiveKind::Box:
    case PrimitiveKind::HoledSlab: return intersectBoxLike(*this, origin, dir, tMin, tMax);
    case PrimitiveKind::VCylinder: return intersectCylinder(*this, origin, dir, tMin, tMax);
    case PrimitiveKind::Sphere: return intersectSphere(*this, origin, dir, tMin, tMax);
    case PrimitiveKind::Quad:
    case PrimitiveKind::HPolygon:
    case PrimitiveKind::Ground: return intersectPlaneLike(*this, origin, dir, tMin, tMax);
    }
    return std::nullopt;
}

bool Primitive::containsStrictly(const Eigen::Vector3d& p, double marginM) const {
    switch (kind) {
    case PrimitiveKind::Box:
    case PrimitiveKind::HoledSlab: {
        const Eigen::Vector3d l = axes.transpose() * (p - centre);
        for (int a = 0; a < 3; ++a)
            if (std::abs(l[a]) >= half[a] - marginM) return false;
        for (const SlabHole& h : holes)
            if (l.x() > h.x0 - marginM && l.x() < h.x1 + marginM && l.z() > h.z0 - marginM && l.z() < h.z1 + marginM)
                return false;
        return true;
    }
    case PrimitiveKind::VCylinder: {
        const double r = std::hypot(p.x() - centre.x(), p.y() - centre.y());
        return r < radius - marginM && p.z() > z0 + marginM && p.z() < z1 - marginM;
    }
    case PrimitiveKind::Sphere: return (p - centre).norm() < radius - marginM;
    default: return false;
    }
}

Primitive makeBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& sizeM, double yawRad, Material m,
                  SurfaceRole role, std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::Box;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = centre;
    p.axes = Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.half = 0.5 * sizeM;
    return p;
}

Primitive makeCylinder(const Eigen::Vector2d& centreXy, double z0, double z1, double radiusM, Material m,
                       SurfaceRole role, std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::VCylinder;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = Eigen::Vector3d(centreXy.x(), centreXy.y(), 0.5 * (z0 + z1));
    p.z0 = z0;
    p.z1 = z1;
    p.radius = radiusM;
    return p;
}

Primitive makeSphere(const Eigen::Vector3d& centre, double radiusM, Material m, SurfaceRole role,
                     std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = centre;
    p.radius = radiusM;
    return p;
}

Primitive makeQuad(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double halfU,
                   double halfV, Material m, SurfaceRole role, std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::Quad;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = centre;
    p.axes.col(0) = u.normalized();
    p.axes.col(1) = v.normalized();
    p.axes.col(2) = p.axes.col(0).cross(p.axes.col(1)).normalized();
    p.half = Eigen::Vector3d(halfU, halfV, 0);
    return p;
}

Primitive makeHPolygon(std::vector<Eigen::Vector2d> polygon, double z, Material m, SurfaceRole role,
                       std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::HPolygon;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = Eigen::Vector3d(0, 0, z);
    p.polygon = std::move(polygon);
    return p;
}

Primitive makeGround(double z, Material m, SurfaceRole role, std::string element) {
    Primitive p;
    p.kind = PrimitiveKind::Ground;
    p.material = checked(m);
    p.role = role;
    p.element = std::move(element);
    p.centre = Eigen::Vector3d(0, 0, z);
    return p;
}

} // namespace scantag::sim
