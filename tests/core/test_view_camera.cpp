#include "core/view/TurntableCamera.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scantag::view;

namespace {
void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
    EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << " want " << b.transpose();
}
} // namespace

TEST(ViewCamera, StandardViewsHaveTheDocumentedAxes) {
    TurntableCamera cam;
    cam.azimuthDeg = TurntableCamera::kFrontAzimuthDeg;
    cam.elevationDeg = 0;
    expectNear(cam.backward(), {0, -1, 0});
    expectNear(cam.right(), {1, 0, 0});
    expectNear(cam.viewUp(), {0, 0, 1});

    cam.elevationDeg = 90; // top
    expectNear(cam.backward(), {0, 0, 1});
    expectNear(cam.right(), {1, 0, 0});
    expectNear(cam.viewUp(), {0, 1, 0});

    cam.azimuthDeg = TurntableCamera::kSideAzimuthDeg;
    cam.elevationDeg = 0;
    expectNear(cam.backward(), {1, 0, 0});
    expectNear(cam.right(), {0, 1, 0});
}

TEST(ViewCamera, OrbitKeepsZUpAndClampsElevation) {
    TurntableCamera cam;
    cam.orbit(37, 20);
    EXPECT_NEAR(cam.viewUp().dot(cam.backward()), 0, 1e-12);
    EXPECT_NEAR(cam.right().z(), 0, 1e-12); // no roll: screen-right stays horizontal
    cam.orbit(0, 500);
    EXPECT_EQ(cam.elevationDeg, 90);
    cam.orbit(0, -500);
    EXPECT_EQ(cam.elevationDeg, -90);
    cam.orbit(400, 0);
    EXPECT_GT(cam.azimuthDeg, -180);
    EXPECT_LE(cam.azimuthDeg, 180);
}

TEST(ViewCamera, ZoomTowardsKeepsTheAnchorDirection) {
    TurntableCamera cam;
    cam.focalPoint = {1, 2, 3};
    const Eigen::Vector3d anchor = cam.focalPlanePoint({100, 50}, 800, 600);
    const Eigen::Vector3d before = (anchor - cam.position()).normalized();
    cam.zoomTowards(0.5, anchor);
    EXPECT_NEAR(cam.distanceM, 5.0, 1e-12);
    expectNear((anchor - cam.position()).normalized(), before, 1e-12);
    // And it still appears at the same pixel.
    expectNear(cam.focalPlanePoint({100, 50}, 800, 600), anchor, 1e-9);
}

TEST(ViewCamera, PanMovesTheSceneWithTheCursor) {
    TurntableCamera cam;
    cam.elevationDeg = 0;
    const Eigen::Vector3d grabbed = cam.focalPlanePoint({300, 200}, 800, 600);
    cam.pan({50, -20}, 600);
    expectNear(cam.focalPlanePoint({350, 180}, 800, 600), grabbed, 1e-9);
}

TEST(ViewCamera, FitShowsTheWholeBox) {
    TurntableCamera cam;
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, 0), Eigen::Vector3d(3, 2, 1));
    cam.fit(box, 4.0 / 3.0);
    expectNear(cam.focalPoint, box.center());
    const double radius = 0.5 * box.diagonal().norm();
    // The bounding sphere fits inside the vertical half angle.
    EXPECT_LE(std::asin(radius / cam.distanceM), 0.5 * cam.viewAngleDeg * M_PI / 180.0);
    EXPECT_GT(std::asin(radius / cam.distanceM), 0.4 * cam.viewAngleDeg * M_PI / 180.0); // not absurdly far
    const Eigen::Vector3d before = cam.focalPoint;
    cam.fit(Eigen::AlignedBox3d(), 1.0);
    expectNear(cam.focalPoint, before);
}
