#include "core/geometry/Scan.h"

#include <gtest/gtest.h>

using namespace scantag;

TEST(Cloud, OriginOffsetKeepsMillimetresAtGeoreferencedScale) {
    Cloud c;
    c.origin = {500000.0, 4649776.0, 100.0}; // UTM-sized
    c.positions = {{0.001f, 0.002f, 0.003f}, {12.345f, -3.21f, 1.5f}};
    const Eigen::Vector3d p = c.pointD(0);
    EXPECT_NEAR(p.x() - 500000.0, 0.001, 1e-7);
    EXPECT_NEAR(p.y() - 4649776.0, 0.002, 1e-7);
    auto box = c.bounds();
    EXPECT_NEAR(box.max().x(), 500012.345, 1e-5);
    EXPECT_NEAR(box.min().y(), 4649772.79, 1e-5);
}

TEST(Cloud, ValidateCatchesInconsistentArraysAndGrid) {
    Cloud c;
    c.positions.resize(3, Eigen::Vector3f::Zero());
    EXPECT_TRUE(c.validate("t").ok());
    c.intensity = {1.f, 2.f};
    EXPECT_FALSE(c.validate("t").ok());
    c.intensity.push_back(3.f);
    EXPECT_TRUE(c.validate("t").ok());
    c.grid.rows = 2;
    c.grid.cols = 2;
    c.grid.cellToPoint = {0, -1, 1, 2};
    EXPECT_TRUE(c.validate("t").ok());
    EXPECT_EQ(c.grid.validCount(), 3u);
    EXPECT_FALSE(c.grid.valid(0, 1));
    c.grid.cellToPoint = {0, 0, 1, 2};
    EXPECT_FALSE(c.validate("t").ok());
    c.grid.cellToPoint = {0, 5, 1, 2};
    EXPECT_FALSE(c.validate("t").ok());
    EXPECT_EQ((std::vector<std::string>{"x", "y", "z", "intensity"}), c.fieldNames());
}

TEST(Scan, PoseRowMajorRoundTripAndRejectsNonRigid) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1).normalized()));
    pose.translation() = Eigen::Vector3d(1, 2, 3);
    auto m = toRowMajor(pose);
    EXPECT_DOUBLE_EQ(m[3], 1.0);
    EXPECT_DOUBLE_EQ(m[7], 2.0);
    EXPECT_DOUBLE_EQ(m[15], 1.0);
    auto back = fromRowMajor(m, "t");
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(back->isApprox(pose, 1e-12));
    m[0] *= 1.1; // scale: not rigid
    EXPECT_FALSE(fromRowMajor(m, "t").ok());
}
