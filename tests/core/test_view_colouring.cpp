#include "core/view/Colouring.h"
#include "core/view/RobustBounds.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scantag;
using namespace scantag::view;

namespace {

Scan lineScan(std::size_t n, double zOffset) {
    Scan s;
    s.cloud.origin = {0, 0, zOffset};
    for (std::size_t i = 0; i < n; ++i) {
        s.cloud.positions.emplace_back(0.f, 0.f, float(i) / float(n - 1)); // z from 0 to 1 (plus offset)
        s.cloud.intensity.push_back(float(i) / float(n - 1));
    }
    return s;
}

int maxChannelDiff(const Rgb8& a, const Rgb8& b) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
    return d;
}

} // namespace

TEST(ViewColouring, RobustRangeIgnoresOutliers) {
    std::vector<float> v;
    for (int i = 0; i < 1000; ++i) v.push_back(float(i) / 999.f);
    v[10] = 1e6f;  // one wild reflector
    v[20] = -1e6f; // one bogus return
    v[30] = std::nanf("");
    const ValueRange r = robustRange(v, 0.02, 0.98);
    EXPECT_NEAR(r.low, 0.02f, 0.01f);
    EXPECT_NEAR(r.high, 0.98f, 0.01f);
}

TEST(ViewColouring, RobustRangeEmptyIsUnit) {
    const ValueRange r = robustRange({}, 0.02, 0.98);
    EXPECT_EQ(r.low, 0.f);
    EXPECT_EQ(r.high, 1.f);
}

TEST(ViewColouring, NormaliseClampsAndHandlesDegenerateRange) {
    EXPECT_FLOAT_EQ(normalise(5.f, {0.f, 10.f}), 0.5f);
    EXPECT_FLOAT_EQ(normalise(-5.f, {0.f, 10.f}), 0.f);
    EXPECT_FLOAT_EQ(normalise(50.f, {0.f, 10.f}), 1.f);
    EXPECT_FLOAT_EQ(normalise(3.f, {2.f, 2.f}), 0.5f);
}

TEST(ViewColouring, RampsHitTheirStops) {
    EXPECT_EQ(greyRamp(0.f), (Rgb8{0, 0, 0}));
    EXPECT_EQ(greyRamp(1.f), (Rgb8{255, 255, 255}));
    EXPECT_EQ(heightRamp(0.f), (Rgb8{0, 0, 255}));
    EXPECT_EQ(heightRamp(0.5f), (Rgb8{0, 255, 0}));
    EXPECT_EQ(heightRamp(1.f), (Rgb8{255, 0, 0}));
    EXPECT_EQ(heightRamp(2.f), (Rgb8{255, 0, 0}));
    EXPECT_EQ(heightRamp(0.125f), (Rgb8{0, 128, 255}));
}

TEST(ViewColouring, PaletteColoursAreDistinct) {
    for (int a = 0; a < 10; ++a)
        for (int b = a + 1; b < 10; ++b)
            EXPECT_GE(maxChannelDiff(scanPaletteColour(a), scanPaletteColour(b)), 60) << a << " vs " << b;
    // Beyond the table, consecutive scans still differ visibly.
    for (int a = 10; a < 40; ++a) EXPECT_GE(maxChannelDiff(scanPaletteColour(a), scanPaletteColour(a + 1)), 40) << a;
    EXPECT_EQ(scanPaletteColour(-3), scanPaletteColour(0));
}

TEST(ViewColouring, IntensityStretchesToBlackAndWhite) {
    const Scan s = lineScan(101, 0.0);
    const auto c = colourScan(s, 0, ColourMode::Intensity, {0.1f, 0.9f});
    ASSERT_EQ(c.size(), 101u);
    EXPECT_EQ(c[0], (Rgb8{0, 0, 0}));
    EXPECT_EQ(c[10], (Rgb8{0, 0, 0}));
    EXPECT_EQ(c[50], (Rgb8{128, 128, 128}));
    EXPECT_EQ(c[90], (Rgb8{255, 255, 255}));
    EXPECT_EQ(c[100], (Rgb8{255, 255, 255}));
}

TEST(ViewColouring, RgbFallsBackToIntensityAndNoIntensityIsGrey) {
    Scan withRgb = lineScan(3, 0.0);
    withRgb.cloud.rgb = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
    EXPECT_EQ(colourScan(withRgb, 0, ColourMode::Rgb, {0.f, 1.f}), withRgb.cloud.rgb);

    const Scan noRgb = lineScan(3, 0.0);
    EXPECT_EQ(colourScan(noRgb, 0, ColourMode::Rgb, {0.f, 1.f}), colourScan(noRgb, 0, ColourMode::Intensity, {0.f, 1.f}));

    Scan bare = lineScan(3, 0.0);
    bare.cloud.intensity.clear();
    for (const Rgb8& c : colourScan(bare, 0, ColourMode::Rgb, {0.f, 1.f})) EXPECT_EQ(c, (Rgb8{200, 200, 200}));
}

TEST(ViewColouring, HeightUsesWorldZWithPoseAndOrigin) {
    // Local z 0..1 plus a large origin of 1000 m, then a pose lifting it by another 5 m.
    Scan s = lineScan(101, 1000.0);
    s.worldFromScan = Eigen::Translation3d(0, 0, 5) * Eigen::Isometry3d::Identity();
    const auto c = colourScan(s, 0, ColourMode::Height, {1005.f, 1006.f});
    EXPECT_EQ(c[0], heightRamp(0.f));
    EXPECT_EQ(c[50], heightRamp(0.5f));
    EXPECT_EQ(c[100], heightRamp(1.f));

    // The scene range follows the pose.
    const Scan* scans[] = {&s};
    const ValueRange r = sceneHeightRange(scans);
    EXPECT_NEAR(r.low, 1005.02, 0.011);
    EXPECT_NEAR(r.high, 1005.98, 0.011);
}

TEST(ViewColouring, HeightFollowsRotatedPose) {
    // Cloud along local x; a pose rotating x onto z turns it vertical in the world.
    Scan s;
    for (int i = 0; i <= 10; ++i) s.cloud.positions.emplace_back(float(i) / 10.f, 0.f, 0.f);
    s.worldFromScan = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()) * Eigen::Isometry3d::Identity();
    const auto c = colourScan(s, 0, ColourMode::Height, {0.f, 1.f});
    EXPECT_EQ(c[0], heightRamp(0.f));
    EXPECT_EQ(c[10], heightRamp(1.f));
}

TEST(ViewColouring, SceneModesGiveOneArrayPerScan) {
    const Scan a = lineScan(50, 0.0), b = lineScan(70, 0.0);
    const Scan* scans[] = {&a, &b};
    const auto byScan = colourScene(scans, ColourMode::Scan);
    ASSERT_EQ(byScan.size(), 2u);
    EXPECT_EQ(byScan[0].size(), 50u);
    EXPECT_EQ(byScan[1].size(), 70u);
    EXPECT_EQ(byScan[0][0], scanPaletteColour(0));
    EXPECT_EQ(byScan[1][69], scanPaletteColour(1));
    // Both scans share one intensity stretch, so equal intensities get equal greys.
    const auto grey = colourScene(scans, ColourMode::Intensity);
    EXPECT_EQ(grey[0][49], grey[1][69]);
    EXPECT_EQ(grey[0][0], grey[1][0]);
}

TEST(RobustBounds, IgnoresTheFewPointsSeenFarAwayThroughAWindow) {
    scantag::Cloud c;
    c.origin = {1000, 2000, 0};
    for (int i = 0; i < 10000; ++i) c.positions.emplace_back(float(i % 100) * 0.05f, float(i / 100) * 0.04f, 1.0f);
    for (int i = 0; i < 200; ++i) c.positions.emplace_back(40.0f, -30.0f, 9.0f); // 2 %: outside
    const auto box = scantag::view::robustBounds(c);
    // The whole bulk is inside (the margin restores the trimmed edges), the outliers are not.
    EXPECT_DOUBLE_EQ(box.min().x(), 1000.0);
    EXPECT_GE(box.max().x(), 1004.95 - 1e-4);
    EXPECT_GE(box.max().y(), 2003.96 - 1e-4);
    EXPECT_LT(box.max().x(), 1006.0);
    EXPECT_GT(box.min().y(), 1990.0);
    EXPECT_NEAR(box.max().z(), 1.0, 1e-6);
    EXPECT_TRUE(scantag::view::robustBounds(scantag::Cloud{}).isEmpty());
}
