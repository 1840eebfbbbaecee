#include "core/view/ScreenPick.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scantag;
using namespace scantag::view;

namespace {

// OpenGL-style lookAt and perspective, written out independently of the code under test.
Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& centre, const Eigen::Vector3d& up) {
    const Eigen::Vector3d f = (centre - eye).normalized();
    const Eigen::Vector3d s = f.cross(up).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

Eigen::Matrix4d perspective(double fovyDeg, double aspect, double nearM, double farM) {
    const double f = 1.0 / std::tan(fovyDeg * M_PI / 360.0);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (farM + nearM) / (nearM - farM);
    p(2, 3) = 2 * farM * nearM / (nearM - farM);
    p(3, 2) = -1;
    return p;
}

// Camera 10 m above the origin looking down, x right and y up on screen, 800 x 600 pixels.
PickCamera topCamera() {
    PickCamera cam;
    cam.viewportWidthPx = 800;
    cam.viewportHeightPx = 600;
    cam.ndcFromFrame = perspective(30, 800.0 / 600.0, 0.1, 100) * lookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
    return cam;
}

} // namespace

TEST(ViewPick, ProjectsTheCentreAndAxesTheRightWay) {
    const PickCamera cam = topCamera();
    const auto centre = projectToScreen(cam, {0, 0, 0});
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->pixel.x(), 400, 1e-9);
    EXPECT_NEAR(centre->pixel.y(), 300, 1e-9);
    const auto px = projectToScreen(cam, {1, 0, 0});
    const auto py = projectToScreen(cam, {0, 1, 0});
    ASSERT_TRUE(px && py);
    EXPECT_GT(px->pixel.x(), 400);   // +x is right
    EXPECT_LT(py->pixel.y(), 300);   // +y is up, i.e. smaller widget y
    EXPECT_FALSE(projectToScreen(cam, {0, 0, 20})); // behind the camera
}

TEST(ViewPick, PicksThePointUnderThePixelAndRespectsTheRadius) {
    Cloud c;
    for (int i = -10; i <= 10; ++i) c.positions.emplace_back(float(i) * 0.5f, 0.f, 0.f);
    const PickTarget targets[] = {{&c, Eigen::Matrix4d::Identity()}};
    const PickCamera cam = topCamera();
    const auto p = projectToScreen(cam, {1.0, 0, 0});
    ASSERT_TRUE(p);

    auto hit = pickFrontMost(targets, cam, p->pixel, 3);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->point, 12u); // x = 1.0
    EXPECT_NEAR(hit->distancePx, 0, 1e-3);

    const Eigen::Vector2d off = p->pixel + Eigen::Vector2d(0, 5);
    EXPECT_FALSE(pickFrontMost(targets, cam, off, 4));
    hit = pickFrontMost(targets, cam, off, 6);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->point, 12u);
    EXPECT_NEAR(hit->distancePx, 5, 1e-2);

    // Far off the line there is nothing.
    EXPECT_FALSE(pickFrontMost(targets, cam, {400, 50}, 6));
}

TEST(ViewPick, FrontMostWinsAcrossTargets) {
    Cloud floor, table;
    floor.positions.emplace_back(0.f, 0.f, 0.f);
    table.positions.emplace_back(0.f, 0.f, 0.f);
    // The table's cloud sits 0.8 m up through its transform, above the floor point on the same ray.
    Eigen::Matrix4d lift = Eigen::Matrix4d::Identity();
    lift(2, 3) = 0.8;
    const PickTarget targets[] = {{&floor, Eigen::Matrix4d::Identity()}, {&table, lift}};
    const auto hit = pickFrontMost(targets, topCamera(), {400, 300}, 2);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->target, 1u);
    EXPECT_EQ(hit->point, 0u);
}

TEST(ViewPick, LargeOriginsFoldedIntoTheTransformKeepPrecision) {
    // A georeferenced cloud: float positions near zero, origin 5e6 m away. The caller folds
    // origin and "view-local" shift into frameFromCloud in double.
    Cloud c;
    c.origin = {5e6, 3e6, 100};
    for (int i = 0; i < 100; ++i) c.positions.emplace_back(float(i) * 0.002f, 0.f, 0.f); // 2 mm spacing
    Eigen::Matrix4d frameFromCloud = Eigen::Matrix4d::Identity();
    frameFromCloud.block<3, 1>(0, 3) = c.origin - Eigen::Vector3d(5e6, 3e6, 100); // view-local = origin - viewOrigin
    PickCamera cam;
    cam.viewportWidthPx = 800;
    cam.viewportHeightPx = 600;
    cam.ndcFromFrame = perspective(30, 800.0 / 600.0, 0.01, 10) * lookAt({0.1, 0, 0.3}, {0.1, 0, 0}, {0, 1, 0});
    const PickTarget targets[] = {{&c, frameFromCloud}};
    const auto p = projectToScreen(cam, {0.05 * 1.0 + 0.0, 0, 0}); // point 25 at x = 0.05
    ASSERT_TRUE(p);
    const auto hit = pickFrontMost(targets, cam, p->pixel, 1.0);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->point, 25u);
}

TEST(ViewPick, ManyChunksStillFindTheSinglePointNearest) {
    // Over a million points forces several threads and chunks; exactly one lies in front of the rest
    // under the cursor, and it sits in the middle of the array so no chunk boundary is special.
    Cloud c;
    const int side = 1100;
    c.positions.reserve(std::size_t(side) * side);
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) c.positions.emplace_back(float(i - side / 2) * 0.01f, float(j - side / 2) * 0.01f, 0.f);
    const std::size_t special = std::size_t(side / 2) * side + side / 2 + 7;
    c.positions[special].z() = 1.0f; // raised towards the camera
    const PickTarget targets[] = {{&c, Eigen::Matrix4d::Identity()}};
    const PickCamera cam = topCamera();
    const auto p = projectToScreen(cam, c.positions[special].cast<double>());
    ASSERT_TRUE(p);
    const auto hit = pickFrontMost(targets, cam, p->pixel, 6);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->point, special);
}

TEST(ViewPick, EmptyInputsGiveNothing) {
    const PickTarget none[] = {{nullptr, Eigen::Matrix4d::Identity()}};
    EXPECT_FALSE(pickFrontMost(none, topCamera(), {400, 300}, 6));
    EXPECT_FALSE(pickFrontMost({}, topCamera(), {400, 300}, 6));
}

TEST(ViewPick, OnOneSurfaceTheNearestToTheCursorWins) {
    // A flat floor seen from above: every point in the radius is (nearly) equally deep, so the
    // pick must be the point under the cursor, not merely the first one in memory.
    Cloud c;
    for (int i = -50; i <= 50; ++i)
        for (int j = -50; j <= 50; ++j) c.positions.emplace_back(float(i) * 0.01f, float(j) * 0.01f, 0.f);
    const PickTarget targets[] = {{&c, Eigen::Matrix4d::Identity()}};
    const PickCamera cam = topCamera();
    const Eigen::Vector3d want(0.13, -0.27, 0);
    const auto p = projectToScreen(cam, want);
    ASSERT_TRUE(p);
    const auto hit = pickFrontMost(targets, cam, p->pixel + Eigen::Vector2d(0.2, -0.2), 8);
    ASSERT_TRUE(hit);
    EXPECT_LT((c.positions[hit->point].cast<double>() - want).norm(), 1e-6);
    EXPECT_NEAR(hit->viewDepthM, 10.0, 1e-4);
}
