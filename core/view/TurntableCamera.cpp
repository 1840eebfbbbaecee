#include "core/view/TurntableCamera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scantag::view {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// A box of zero size (one point) still needs a finite distance to look at it from.
constexpr double kMinFitRadiusM = 0.05;
} // namespace

Eigen::Vector3d TurntableCamera::backward() const {
    const double az = azimuthDeg * kRadPerDeg, el = elevationDeg * kRadPerDeg;
    return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Eigen::Vector3d TurntableCamera::viewUp() const {
    // d(backward)/d(elevation): perpendicular to the view by construction, and equal to world z
    // projected onto the view plane whenever that projection is not zero.
    const double az = azimuthDeg * kRadPerDeg, el = elevationDeg * kRadPerDeg;
    return {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
}

void TurntableCamera::orbit(double deltaAzimuthDeg, double deltaElevationDeg) {
    azimuthDeg = std::remainder(azimuthDeg + deltaAzimuthDeg, 360.0);
    if (azimuthDeg <= -180.0) azimuthDeg += 360.0;
    elevationDeg = std::clamp(elevationDeg + deltaElevationDeg, -90.0, 90.0);
}

void TurntableCamera::pan(const Eigen::Vector2d& deltaPx, int viewportHeightPx) {
    if (viewportHeightPx <= 0) return;
    const double metresPerPx = 2.0 * distanceM * std::tan(0.5 * viewAngleDeg * kRadPerDeg) / viewportHeightPx;
    // The scene follows the cursor, so the focal point moves the opposite way.
    focalPoint += metresPerPx * (-deltaPx.x() * right() + deltaPx.y() * viewUp());
}

void TurntableCamera::zoomTowards(double factor, const Eigen::Vector3d& anchor) {
    if (!(factor > 0.0)) return;
    // Scaling the camera's offset from the anchor by `factor` keeps the anchor's direction from
    // the camera, hence its pixel, fixed.
    focalPoint = anchor + factor * (focalPoint - anchor);
    distanceM *= factor;
}

Eigen::Vector3d TurntableCamera::focalPlanePoint(const Eigen::Vector2d& pixel, int widthPx, int heightPx) const {
    if (widthPx <= 0 || heightPx <= 0) return focalPoint;
    const double halfHeightM = distanceM * std::tan(0.5 * viewAngleDeg * kRadPerDeg);
    const double metresPerPx = 2.0 * halfHeightM / heightPx;
    const double dx = pixel.x() - 0.5 * widthPx;
    const double dy = pixel.y() - 0.5 * heightPx;
    return focalPoint + metresPerPx * (dx * right() - dy * viewUp());
}

void TurntableCamera::fit(const Eigen::AlignedBox3d& box, double aspect) {
    if (box.isEmpty()) return;
    focalPoint = box.center();
    const double radius = std::max(0.5 * box.diagonal().norm(), kMinFitRadiusM);
    const double halfV = 0.5 * viewAngleDeg * kRadPerDeg;
    const double halfH = std::atan(std::tan(halfV) * std::max(aspect, 1e-3));
    // A sphere of `radius` touches the narrower half-angle of the view frustum.
    distanceM = 1.05 * radius / std::sin(std::min(halfV, halfH));
}

} // namespace scantag::view
