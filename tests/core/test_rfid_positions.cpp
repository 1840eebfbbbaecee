// Robot inventory positions: the pose-log and antenna CSVs, pose interpolation, and the estimate
// on a simulated run with known tag positions (RfidRobotSim.h).
#include "RfidRobotSim.h"
#include "core/rfid/InventoryPositions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace scantag::rfid;
using scantag::interpolatePose;
using scantag::Pose2D;
using scantag::testing::kReaderLagS;
namespace fs = std::filesystem;

namespace {

const fs::path kSamples = fs::path(SCANTAG_SOURCE_DIR) / "docs" / "formats" / "samples";

struct Errors {
    double maxXy = 0, meanXy = 0, maxZ = 0;
    std::size_t placed = 0;
};

Errors errorsOf(const scantag::testing::SimRun& run, const PositionResult& est) {
    Errors e;
    for (const auto& tag : run.tags) {
        const auto it = est.byEpc.find(tag.epc);
        if (it == est.byEpc.end()) continue;
        const Eigen::Vector3d d = it->second.position - tag.position;
        e.maxXy = std::max(e.maxXy, d.head<2>().norm());
        e.meanXy += d.head<2>().norm();
        e.maxZ = std::max(e.maxZ, std::abs(d.z()));
        ++e.placed;
    }
    if (e.placed) e.meanXy /= double(e.placed);
    return e;
}

} // namespace

TEST(RfidPositions, SampleFilesParse) {
    auto poses = readPoseLog(kSamples / "robot_poses_sample.csv");
    ASSERT_TRUE(poses.ok()) << poses.error().describe();
    ASSERT_EQ(poses->size(), 5u);
    EXPECT_DOUBLE_EQ((*poses)[3].thetaRad, std::numbers::pi / 2);
    auto antennas = readAntennaConfig(kSamples / "robot_antennas_sample.csv");
    ASSERT_TRUE(antennas.ok()) << antennas.error().describe();
    ASSERT_EQ(antennas->size(), 6u);
    EXPECT_EQ((*antennas)[4].side, AntennaSide::Right);
    EXPECT_EQ((*antennas)[4].heightM, 1.0);
    EXPECT_EQ((*antennas)[4].rangeM, 0.6);
}

// Found by fuzz_inventory: a finite heading of 1e308 deg overflowed to an infinite angle, which
// every later interpolation and estimate then carried.
TEST(RfidPositions, AHugeFiniteHeadingGivesAFiniteAngleOnTheSameBearing) {
    auto poses = parsePoseLog("time_s,x_m,y_m,heading_deg\n1,0,0,1e308\n2,1,0,450\n", "p.csv");
    ASSERT_TRUE(poses.ok()) << poses.error().describe();
    EXPECT_TRUE(std::isfinite((*poses)[0].thetaRad));
    EXPECT_NEAR(std::remainder((*poses)[0].thetaRad - std::fmod(1e308, 360.0) * std::numbers::pi / 180, 2 * std::numbers::pi), 0, 1e-12);
    EXPECT_NEAR(std::remainder((*poses)[1].thetaRad - std::numbers::pi / 2, 2 * std::numbers::pi), 0, 1e-12);
}

TEST(RfidPositions, BadPoseAndAntennaFilesNameLineAndColumn) {
    auto unordered = parsePoseLog("time_s,x_m,y_m,heading_deg\n1,0,0,0\n1,1,0,0\n", "p.csv");
    ASSERT_FALSE(unordered.ok());
    EXPECT_NE(unordered.error().message.find("p.csv: line 3, column 1 (time_s): times must increase"), std::string::npos)
        << unordered.error().message;
    auto notNumber = parsePoseLog("time_s,x_m,y_m,heading_deg\n1,0,0,0\n2,east,0,0\n", "p.csv");
    ASSERT_FALSE(notNumber.ok());
    EXPECT_NE(notNumber.error().message.find("line 3, column 2 (x_m)"), std::string::npos) << notNumber.error().message;
    EXPECT_FALSE(parsePoseLog("time_s,x_m,y_m\n1,0,0\n2,0,0\n", "p.csv").ok());
    EXPECT_FALSE(parsePoseLog("time_s,x_m,y_m,heading_deg\n1,0,0,0\n", "p.csv").ok()); // one pose

    auto side = parseAntennaConfig("antenna,side,height_m\n1,up,1\n", "a.csv");
    ASSERT_FALSE(side.ok());
    EXPECT_NE(side.error().message.find("line 2, column 2 (side): 'up' is not a side"), std::string::npos)
        << side.error().message;
    EXPECT_FALSE(parseAntennaConfig("antenna,side,height_m\n1,left,1\n1,right,1\n", "a.csv").ok());
    EXPECT_FALSE(parseAntennaConfig("antenna,side,height_m,offset_m\n1,left,1,-0.2\n", "a.csv").ok());
    EXPECT_FALSE(parseAntennaConfig("antenna,side\n1,left\n", "a.csv").ok());
    auto minimal = parseAntennaConfig("antenna,side,height_m\n3,right,0.8\n", "a.csv");
    ASSERT_TRUE(minimal.ok());
    EXPECT_EQ((*minimal)[0].offsetM, 0.0);
    EXPECT_EQ((*minimal)[0].rangeM, 0.0);
}

TEST(RfidPositions, PoseInterpolationTakesTheShorterArc) {
    const std::vector<Pose2D> poses{{0, 0, 0, std::numbers::pi * 0.9}, {2, 2, 4, -std::numbers::pi * 0.9}};
    const auto mid = interpolatePose(poses, 1);
    ASSERT_TRUE(mid);
    EXPECT_DOUBLE_EQ(mid->xM, 1);
    EXPECT_DOUBLE_EQ(mid->yM, 2);
    EXPECT_NEAR(std::abs(mid->thetaRad), std::numbers::pi, 1e-12);
    EXPECT_FALSE(interpolatePose(poses, -0.001));
    EXPECT_FALSE(interpolatePose(poses, 2.001));
    EXPECT_TRUE(interpolatePose(poses, 2));
}

TEST(RfidPositions, SimulatedRunPlacesEveryTagWithinTolerance) {
    const auto run = scantag::testing::simulateRobotRun(7);
    ASSERT_EQ(run.tags.size(), 24u);
    ASSERT_GT(run.reads.size(), 1000u);
    RobotTrack track{run.poses, run.antennas, kReaderLagS};
    auto est = estimatePositions(run.reads, track);
    ASSERT_TRUE(est.ok()) << est.error().describe();
    const Errors e = errorsOf(run, *est);
    EXPECT_EQ(e.placed, run.tags.size());
    // Stated tolerance: 0.25 m horizontally and 0.30 m vertically for every tag (antennas are
    // 0.6 m apart in height, and a tag between two is pulled towards the nearer one).
    EXPECT_LT(e.maxXy, 0.25);
    EXPECT_LT(e.meanXy, 0.12);
    EXPECT_LT(e.maxZ, 0.30);
    std::printf("[ figures ] simulated run: %zu tags, %zu reads: horizontal error max %.3f m, mean %.3f m; vertical max %.3f m\n",
                e.placed, run.reads.size(), e.maxXy, e.meanXy, e.maxZ);

    // Without the clock offset every estimate slides back along the path by ~1 m (2.5 s at
    // 0.4 m/s): the offset is applied, and it matters.
    track.timeOffsetS = 0;
    auto unsynced = estimatePositions(run.reads, track);
    ASSERT_TRUE(unsynced.ok());
    EXPECT_GT(errorsOf(run, *unsynced).meanXy, 0.6);
}

TEST(RfidPositions, ReadsOutsideThePoseLogOrOnUnknownAntennasAreNotUsed) {
    const std::vector<Pose2D> poses{{100, 0, 0, 0}, {110, 10, 0, 0}};
    const std::vector<AntennaMount> antennas{{1, AntennaSide::Right, 0.2, 1.2, 0.1, 0.8}};
    std::vector<TagRead> reads(4);
    for (auto& r : reads) r.epc = "aaaa";
    reads[0].antenna = 1; reads[0].firstUs = 105'000'000; reads[0].rssiDbm = -50; // t=105: x=5
    reads[1].antenna = 2; reads[1].firstUs = 105'000'000;                         // unconfigured antenna
    reads[2].antenna = 1; reads[2].firstUs = 200'000'000;                         // after the log
    reads[3].antenna = 1;                                                         // no time
    TagRead lone;
    lone.epc = "bbbb";
    lone.antenna = 1;
    lone.firstUs = 5'000'000; // before the log, even with the offset
    reads.push_back(lone);
    auto est = estimatePositions(reads, RobotTrack{poses, antennas, 0.0});
    ASSERT_TRUE(est.ok());
    ASSERT_EQ(est->byEpc.count("aaaa"), 1u);
    const PositionEstimate& a = est->byEpc.at("aaaa");
    EXPECT_EQ(a.readsUsed, 1);
    EXPECT_EQ(a.readsUnused, 3);
    // Right side, heading +x: the antenna looks towards -y; 0.2 + 0.8 m out, 0.1 m forward.
    EXPECT_NEAR(a.position.x(), 5.1, 1e-9);
    EXPECT_NEAR(a.position.y(), -1.0, 1e-9);
    EXPECT_NEAR(a.position.z(), 1.2, 1e-9);
    EXPECT_EQ(est->byEpc.count("bbbb"), 0u);
    ASSERT_EQ(est->problems.size(), 1u);
    EXPECT_NE(est->problems[0].find("EPC bbbb"), std::string::npos);

    EXPECT_FALSE(estimatePositions(reads, RobotTrack{{poses[0]}, antennas, 0}).ok());
    EXPECT_FALSE(estimatePositions(reads, RobotTrack{poses, {antennas[0], antennas[0]}, 0}).ok());
}
