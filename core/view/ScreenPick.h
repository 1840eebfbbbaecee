#pragma once
// Screen-space picking: which point lies under a pixel, given the camera that drew it. Works from
// the camera's matrices alone, so it needs no renderer and is tested headless; the 3D view passes
// its camera's matrices in. Reentrant; reads the clouds only.
#include "core/geometry/Cloud.h"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>

namespace scantag::view {

// One cloud to search, with the transform from its float positions (Cloud::positions, origin NOT
// applied) into the frame the camera's matrix expects. Fold the cloud's origin and pose into it in
// double; the search itself then runs in float on small numbers.
struct PickTarget {
    const Cloud* cloud = nullptr;
    Eigen::Matrix4d frameFromCloud = Eigen::Matrix4d::Identity();
};

// The camera as OpenGL sees it: ndcFromFrame (projection * view) maps a frame point to clip space;
// after the divide by w, x and y in [-1, 1] span the viewport (y up) and z in [-1, 1] runs from the
// near to the far plane.
struct PickCamera {
    Eigen::Matrix4d ndcFromFrame = Eigen::Matrix4d::Identity();
    int viewportWidthPx = 1;
    int viewportHeightPx = 1;
};

// Pixel positions are continuous, with the origin at the viewport's top-left corner and y down (as
// widgets count): integer pixel (i, j) has its centre at (i + 0.5, j + 0.5).
struct ScreenPoint {
    Eigen::Vector2d pixel;  // as above
    double ndcDepth = 0.0;  // -1 near plane .. 1 far plane
};

// Projects a frame point; empty if it is behind the camera or outside the near/far planes.
std::optional<ScreenPoint> projectToScreen(const PickCamera& camera, const Eigen::Vector3d& framePoint);

struct ScreenHit {
    std::size_t target = 0;   // index into the targets span
    std::size_t point = 0;    // index into that cloud
    double ndcDepth = 0.0;
    double viewDepthM = 0.0;  // distance along the viewing direction (clip w); 1 for orthographic
    double distancePx = 0.0;  // from the query pixel to the point's projection
};

// How far behind the nearest candidate a point may lie and still count as the same surface:
// kSurfaceBandFraction of the nearest candidate's view depth plus kSurfaceBandM.
inline constexpr double kSurfaceBandFraction = 0.01;
inline constexpr double kSurfaceBandM = 0.01;

// The point the user means when clicking at `pixel`: among points projecting within radiusPx and
// between the near and far planes, the front-most surface wins (points within the band above of
// the nearest one), and on it the point nearest the cursor. Ties go to the lowest (target, point),
// so the answer is deterministic. Empty if no point projects within the radius. Null or empty
// targets are skipped. The band needs a perspective matrix; with an orthographic one it shrinks
// to the exact front-most point.
// Brute force over every point, split over the hardware threads: O(total points), meant for one
// click at a time, not for hover.
std::optional<ScreenHit> pickFrontMost(std::span<const PickTarget> targets, const PickCamera& camera,
                                       const Eigen::Vector2d& pixel, double radiusPx);

} // namespace scantag::view
