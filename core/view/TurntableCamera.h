#pragma once
// The 3D view's camera model: a turntable about the world z axis, so z always stays up on screen
// (what surveyors expect indoors) and there is no roll to get lost in. Pure geometry in metres and
// degrees; the widget turns it into its renderer's camera. Not thread-safe; a plain value type.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace scantag::view {

class TurntableCamera {
public:
    // Standard views. Front looks along +y (x right, z up), side along -x (y right, z up), top
    // down -z (x right, y up).
    static constexpr double kFrontAzimuthDeg = -90.0;
    static constexpr double kSideAzimuthDeg = 0.0;

    Eigen::Vector3d focalPoint = Eigen::Vector3d::Zero(); // what the camera looks at and orbits
    double distanceM = 10.0;                              // camera to focal point, > 0
    double azimuthDeg = kFrontAzimuthDeg;                 // direction of the camera seen from the focal point, about +z from +x
    double elevationDeg = 30.0;                           // above the xy plane, in [-90, 90]
    double viewAngleDeg = 30.0;                           // vertical field of view

    // Unit vector from the focal point towards the camera.
    Eigen::Vector3d backward() const;
    Eigen::Vector3d position() const { return focalPoint + distanceM * backward(); }
    // Unit screen-up vector: world z tilted to be perpendicular to the view; well defined even
    // looking straight down (then it points along the azimuth's far side).
    Eigen::Vector3d viewUp() const;
    // Unit screen-right vector.
    Eigen::Vector3d right() const { return viewUp().cross(backward()); }

    // Adds to azimuth and elevation; elevation is clamped to [-90, 90], azimuth wrapped to (-180, 180].
    void orbit(double deltaAzimuthDeg, double deltaElevationDeg);
    // Moves the focal point in the view plane so the scene follows a cursor that moved by deltaPx
    // (x right, y down) in a viewport viewportHeightPx tall.
    void pan(const Eigen::Vector2d& deltaPx, int viewportHeightPx);
    // Scales the distance by factor (< 1 zooms in) keeping `anchor` at the same place on screen,
    // e.g. the point under the cursor. factor must be > 0.
    void zoomTowards(double factor, const Eigen::Vector3d& anchor);
    // The point on the plane through the focal point facing the camera that appears at `pixel`
    // (x right, y down, origin top-left) in a width x height viewport.
    Eigen::Vector3d focalPlanePoint(const Eigen::Vector2d& pixel, int widthPx, int heightPx) const;
    // Centres the box and backs off so the whole box is visible at this aspect (width / height).
    // An empty box leaves the camera unchanged.
    void fit(const Eigen::AlignedBox3d& box, double aspect);
};

} // namespace scantag::view
