// Kalman1D against a sequence worked by hand, and pose interpolation on the circle.
#include "core/io/rig/Kalman1D.h"
#include "core/geometry/Pose2DTrack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using scantag::interpolatePose;
using scantag::io::rig::Kalman1D;
using scantag::Pose2D;
using scantag::wrapAngle;

constexpr double kPi = std::numbers::pi;

TEST(Kalman1D, MatchesHandComputedSequence) {
    // Q = 1, R = 1, P0 = 0:
    //  step 1: P_p = 1,   K = 1/2,     theta = 0 + 0.5 (2 - 0) = 1,       P = 0.5
    //  step 2: P_p = 1.5, K = 1.5/2.5, theta = 1 + 0.6 (0 - 1) = 0.4,     P = 0.6
    //  step 3: P_p = 1.6, K = 1.6/2.6, theta = 3 + (8/13)(4 - 3) = 47/13, P = 8/13
    Kalman1D kf(1.0, 1.0);
    EXPECT_DOUBLE_EQ(kf.step(0.0, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(kf.gain(), 0.5);
    EXPECT_DOUBLE_EQ(kf.variance(), 0.5);
    EXPECT_DOUBLE_EQ(kf.step(1.0, 0.0), 0.4);
    EXPECT_DOUBLE_EQ(kf.gain(), 0.6);
    EXPECT_DOUBLE_EQ(kf.variance(), 0.6);
    EXPECT_DOUBLE_EQ(kf.step(3.0, 4.0), 47.0 / 13.0);
    EXPECT_DOUBLE_EQ(kf.variance(), 8.0 / 13.0);
}

TEST(Kalman1D, UnequalVariancesAndPriorVariance) {
    // Q = 0.5, R = 2, P0 = 1.5: P_p = 2, K = 2/4 = 0.5, theta = 10 + 0.5 (12 - 10) = 11, P = 1.
    // Next: P_p = 1.5, K = 1.5/3.5 = 3/7, theta = 20 + (3/7)(13 - 20) = 17, P = 6/7.
    Kalman1D kf(0.5, 2.0, 1.5);
    kf.predict(10.0);
    EXPECT_DOUBLE_EQ(kf.estimate(), 10.0);
    EXPECT_DOUBLE_EQ(kf.variance(), 2.0);
    kf.correct(12.0);
    EXPECT_DOUBLE_EQ(kf.estimate(), 11.0);
    EXPECT_DOUBLE_EQ(kf.variance(), 1.0);
    EXPECT_NEAR(kf.step(20.0, 13.0), 17.0, 1e-12);
    EXPECT_NEAR(kf.variance(), 6.0 / 7.0, 1e-12);
}

TEST(Kalman1D, ZeroVariancesTrustThePrediction) {
    Kalman1D kf(0.0, 0.0);
    EXPECT_DOUBLE_EQ(kf.step(0.3, 0.9), 0.3);
    EXPECT_DOUBLE_EQ(kf.gain(), 0.0);
    // A perfect IMU (R = 0) takes over completely.
    Kalman1D imu(1e-4, 0.0);
    EXPECT_DOUBLE_EQ(imu.step(0.3, 0.9), 0.9);
}

TEST(Kalman1D, RejectsNegativeVariance) {
    EXPECT_THROW(Kalman1D(-1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(Kalman1D(1.0, NAN), std::invalid_argument);
}

TEST(PoseTrack, WrapAngleIntoHalfOpenInterval) {
    EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
    EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
    EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
    EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
    EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * kPi, 1e-12);
}

TEST(PoseTrack, InterpolatesAcrossPlusMinusPi) {
    // From 170 deg to -170 deg the short way is 20 deg through 180, not 340 deg through 0.
    const double a = 170 * kPi / 180, b = -170 * kPi / 180;
    const std::vector<Pose2D> track{{0.0, 0.0, 0.0, a}, {1.0, 2.0, -4.0, b}};
    auto mid = interpolatePose(track, 0.5);
    ASSERT_TRUE(mid);
    EXPECT_NEAR(std::abs(mid->thetaRad), kPi, 1e-12);
    EXPECT_NEAR(mid->xM, 1.0, 1e-12);
    EXPECT_NEAR(mid->yM, -2.0, 1e-12);
    auto quarter = interpolatePose(track, 0.25);
    ASSERT_TRUE(quarter);
    EXPECT_NEAR(quarter->thetaRad, 175 * kPi / 180, 1e-12);
    auto threeQuarters = interpolatePose(track, 0.75);
    ASSERT_TRUE(threeQuarters);
    EXPECT_NEAR(threeQuarters->thetaRad, -175 * kPi / 180, 1e-12);
    // And the other direction, with unwrapped inputs beyond pi.
    const std::vector<Pose2D> back{{0.0, 0, 0, -kPi + 0.1}, {2.0, 0, 0, kPi - 0.1 + 4 * kPi}};
    EXPECT_NEAR(std::abs(interpolatePose(back, 1.0)->thetaRad), kPi, 1e-9);
    EXPECT_NEAR(interpolatePose(back, 0.5)->thetaRad, -kPi + 0.05, 1e-9);
}

TEST(PoseTrack, OutsideTheTrackIsNothing) {
    const std::vector<Pose2D> track{{1.0, 0, 0, 0}, {2.0, 1, 0, 0}, {4.0, 1, 2, 1}};
    EXPECT_FALSE(interpolatePose(track, 0.999));
    EXPECT_FALSE(interpolatePose(track, 4.001));
    EXPECT_FALSE(interpolatePose({}, 1.0));
    EXPECT_NEAR(interpolatePose(track, 1.0)->xM, 0.0, 1e-15);
    EXPECT_NEAR(interpolatePose(track, 4.0)->yM, 2.0, 1e-15);
    EXPECT_NEAR(interpolatePose(track, 2.0)->xM, 1.0, 1e-15);
    EXPECT_NEAR(interpolatePose(track, 3.0)->yM, 1.0, 1e-15);
    EXPECT_NEAR(interpolatePose(track, 3.0)->thetaRad, 0.5, 1e-15);
}
