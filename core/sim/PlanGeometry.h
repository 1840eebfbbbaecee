#pragma once
// 2-D helpers for laying out a room in plan (x, y in metres). Pure functions, thread-safe.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace scantag::sim::plan {

using Polygon = std::vector<Eigen::Vector2d>;

double signedArea(const Polygon& poly);                      // > 0 for counter-clockwise
bool contains(const Polygon& poly, const Eigen::Vector2d& p); // even-odd rule
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
double distanceToBoundary(const Polygon& poly, const Eigen::Vector2d& p);
// True when the interior angle at vertex i of a counter-clockwise polygon is below 180 degrees.
bool isConvexVertex(const Polygon& poly, std::size_t i);
// Polygon grown outward by distM, with mitred corners (for floors reaching under the walls).
Polygon offsetOutward(const Polygon& poly, double distM);
// True when every vertex lies on the inner side of the line through edge i (a convex-hull edge).
bool isHullEdge(const Polygon& poly, std::size_t i);

// An oriented rectangle in plan.
struct Footprint {
    Eigen::Vector2d centre;
    double yawRad = 0;
    double width = 0, depth = 0; // along the local x and y axes
    std::array<Eigen::Vector2d, 4> corners(double inflateM = 0) const;
};
bool overlaps(const Footprint& a, const Footprint& b, double clearanceM);
// Inside the polygon with at least clearanceM to every wall, and no polygon corner poking in.
bool fitsInside(const Polygon& poly, const Footprint& f, double clearanceM);

} // namespace scantag::sim::plan
