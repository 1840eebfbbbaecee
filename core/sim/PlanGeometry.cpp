#include "core/sim/PlanGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::sim::plan {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
} // namespace

double signedArea(const Polygon& poly) {
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
    return 0.5 * a;
}

bool contains(const Polygon& poly, const Eigen::Vector2d& p) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto& a = poly[i];
        const auto& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

double distanceToBoundary(const Polygon& poly, const Eigen::Vector2d& p) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, distanceToSegment(p, poly[i], poly[(i + 1) % poly.size()]));
    return d;
}

bool isConvexVertex(const Polygon& poly, std::size_t i) {
    const std::size_t n = poly.size();
    const Eigen::Vector2d& prev = poly[(i + n - 1) % n];
    const Eigen::Vector2d& cur = poly[i];
    const Eigen::Vector2d& next = poly[(i + 1) % n];
    return cross(cur - prev, next - cur) > 0;
}

Polygon offsetOutward(const Polygon& poly, double distM) {
    const std::size_t n = poly.size();
    Polygon out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& prev = poly[(i + n - 1) % n];
        const Eigen::Vector2d& cur = poly[i];
        const Eigen::Vector2d& next = poly[(i + 1) % n];
        const Eigen::Vector2d d0 = (cur - prev).normalized(), d1 = (next - cur).normalized();
        // Outward normals of a counter-clockwise polygon are the right-hand normals.
        const Eigen::Vector2d n0(d0.y(), -d0.x()), n1(d1.y(), -d1.x());
        const Eigen::Vector2d p0 = prev + distM * n0, p1 = cur + distM * n1;
        const double denom = cross(d0, d1);
        if (std::abs(denom) < 1e-12) {
            out[i] = cur + distM * n1;
            continue;
        }
        const double s = cross(p1 - p0, d1) / denom;
        out[i] = p0 + s * d0;
    }
    return out;
}

bool isHullEdge(const Polygon& poly, std::size_t i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    for (const auto& p : poly)
        if (cross(b - a, p - a) < -1e-9) return false;
    return true;
}

std::array<Eigen::Vector2d, 4> Footprint::corners(double inflateM) const {
    const Eigen::Vector2d ux(std::cos(yawRad), std::sin(yawRad)), uy(-std::sin(yawRad), std::cos(yawRad));
    const double hw = 0.5 * width + inflateM, hd = 0.5 * depth + inflateM;
    return {centre - hw * ux - hd * uy, centre + hw * ux - hd * uy, centre + hw * ux + hd * uy,
            centre - hw * ux + hd * uy};
}

bool overlaps(const Footprint& a, const Footprint& b, double clearanceM) {
    // Separating-axis test on the four edge normals of the two (inflated) rectangles.
    const auto ca = a.corners(0.5 * clearanceM), cb = b.corners(0.5 * clearanceM);
    for (const Footprint* f : {&a, &b}) {
        const Eigen::Vector2d axes[2] = {{std::cos(f->yawRad), std::sin(f->yawRad)},
                                         {-std::sin(f->yawRad), std::cos(f->yawRad)}};
        for (const auto& ax : axes) {
            double minA = 1e300, maxA = -1e300, minB = 1e300, maxB = -1e300;
            for (const auto& c : ca) { minA = std::min(minA, c.dot(ax)); maxA = std::max(maxA, c.dot(ax)); }
            for (const auto& c : cb) { minB = std::min(minB, c.dot(ax)); maxB = std::max(maxB, c.dot(ax)); }
            if (maxA < minB || maxB < minA) return false;
        }
    }
    return true;
}

bool fitsInside(const Polygon& poly, const Footprint& f, double clearanceM) {
    for (const auto& c : f.corners())
        if (!contains(poly, c) || distanceToBoundary(poly, c) < clearanceM) return false;
    Footprint g = f;
    g.width += 2 * clearanceM;
    g.depth += 2 * clearanceM;
    const Eigen::Vector2d ux(std::cos(f.yawRad), std::sin(f.yawRad)), uy(-std::sin(f.yawRad), std::cos(f.yawRad));
    for (const auto& v : poly) {
        const Eigen::Vector2d l = v - f.centre;
        if (std::abs(l.dot(ux)) < 0.5 * g.width && std::abs(l.dot(uy)) < 0.5 * g.depth) return false;
    }
    return true;
}

} // namespace scantag::sim::plan
