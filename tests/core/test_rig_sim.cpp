// The rig simulator and the readers together: importing a simulated log must give back the
// simulated room, exactly without noise and within the rig's noise with it.
#include "core/io/RigLogIO.h"
#include "core/sim/RigSimulator.h"
#include "core/sim/SceneGenerator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace scantag;

namespace {

const sim::SceneSpec& scene() {
    static const sim::SceneSpec s = [] {
        sim::SceneOptions o;
        o.seed = 7;
        auto r = sim::makeScene(o);
        if (!r) throw std::runtime_error(r.error().describe());
        return std::move(r).value();
    }();
    return s;
}

sim::RotatingRigOptions smallRotating() {
    sim::RotatingRigOptions o;
    o.scansPerStation = 90;
    o.beamsPerScan = 360;
    return o;
}

sim::TrolleyRigOptions smallTrolley() {
    sim::TrolleyRigOptions o;
    o.beamsPerProfile = 180;
    o.speedMps = 0.6;
    return o;
}

// Every imported point next to its truth, in world coordinates.
std::vector<double> errors(const io::ReadOutcome& out, const sim::RigLog& log) {
    std::vector<double> e;
    for (const Scan& s : out.scans)
        for (std::size_t i = 0; i < s.cloud.size(); ++i) {
            const std::size_t k = e.size();
            if (k >= log.truthWorld.size()) return {};
            e.push_back((s.worldFromScan * s.cloud.pointD(i) - log.truthWorld[k]).norm());
        }
    return e;
}

double rms(const std::vector<double>& e) {
    double s = 0;
    for (double v : e) s += v * v;
    return std::sqrt(s / double(e.size()));
}

double fractionBelow(const std::vector<double>& e, double limit) {
    return double(std::count_if(e.begin(), e.end(), [&](double v) { return v < limit; })) / double(e.size());
}

std::size_t pointCount(const io::ReadOutcome& out) {
    std::size_t n = 0;
    for (const Scan& s : out.scans) n += s.cloud.size();
    return n;
}

} // namespace

TEST(RigSimulator, NoiseFreeRotatingPlatformReconstructsExactly) {
    sim::RotatingRigOptions o = smallRotating();
    o.rangeNoiseM = o.potNoiseRad = o.imuNoiseRad = 0;
    auto log = sim::simulateRotatingPlatformLog(scene(), o);
    ASSERT_TRUE(log.ok()) << log.error().describe();
    auto out = io::parseRotatingPlatformBytes(log->text, "rig_rotating.csv", {});
    ASSERT_TRUE(out.ok()) << out.error().describe();
    ASSERT_EQ(out->scans.size(), scene().scanners.size());
    ASSERT_EQ(pointCount(*out), log->truthWorld.size());
    EXPECT_GT(log->truthWorld.size(), 50000u);
    const auto e = errors(*out, *log);
    ASSERT_EQ(e.size(), log->truthWorld.size());
    // Ranges are written with 4 decimals and positions kept as float.
    EXPECT_LT(*std::max_element(e.begin(), e.end()), 2e-4);
}

TEST(RigSimulator, NoisyRotatingPlatformLiesOnTheRoomWithinTheNoise) {
    const sim::RotatingRigOptions o = smallRotating();
    auto log = sim::simulateRotatingPlatformLog(scene(), o);
    ASSERT_TRUE(log.ok()) << log.error().describe();
    auto out = io::parseRotatingPlatformBytes(log->text, "rig_rotating.csv", {});
    ASSERT_TRUE(out.ok()) << out.error().describe();
    const auto e = errors(*out, *log);
    ASSERT_EQ(e.size(), log->truthWorld.size());
    // Range sigma 5 mm; fused angle sigma below 1 mrad at up to 12 m.
    EXPECT_GT(fractionBelow(e, 0.03), 0.99);
    EXPECT_LT(rms(e), 0.009);

    // Against the scene itself: points whose beam hit a wall's room face, the floor or the ceiling
    // lie within 3 cm of that plane.
    std::size_t onPlane = 0, close = 0, k = 0;
    for (const Scan& s : out->scans)
        for (std::size_t i = 0; i < s.cloud.size(); ++i, ++k) {
            const Eigen::Vector3d truth = log->truthWorld[k];
            const Eigen::Vector3d p = s.worldFromScan * s.cloud.pointD(i);
            double dist = -1;
            if (std::abs(truth.z() - scene().floorZ) < 1e-6) dist = std::abs(p.z() - scene().floorZ);
            else if (std::abs(truth.z() - scene().ceilingZ) < 1e-6) dist = std::abs(p.z() - scene().ceilingZ);
            else
                for (const sim::WallSpec& w : scene().walls)
                    if (std::abs(w.plane.head<3>().dot(truth) + w.plane.w()) < 1e-6) dist = std::abs(w.plane.head<3>().dot(p) + w.plane.w());
            if (dist < 0) continue;
            ++onPlane;
            close += dist < 0.03 ? 1 : 0;
        }
    EXPECT_GT(onPlane, e.size() / 2);
    EXPECT_GT(double(close) / double(onPlane), 0.99);
}

TEST(RigSimulator, KalmanFusionBeatsThePotentiometerAlone) {
    sim::RotatingRigOptions o = smallRotating();
    o.rangeNoiseM = 0; // leave only the angle error
    auto log = sim::simulateRotatingPlatformLog(scene(), o);
    ASSERT_TRUE(log.ok()) << log.error().describe();
    auto fused = io::parseRotatingPlatformBytes(log->text, "r.csv", {});
    io::RotatingPlatformParams potOnly;
    potOnly.preferHeaderValues = false;
    potOnly.potVarianceRad2 = o.potNoiseRad * o.potNoiseRad;
    potOnly.imuVarianceRad2 = 1e12;
    potOnly.rangeMinM = o.rangeMinM;
    potOnly.rangeMaxM = o.rangeMaxM;
    auto pot = io::parseRotatingPlatformBytes(log->text, "r.csv", potOnly);
    ASSERT_TRUE(fused.ok() && pot.ok());
    const double fusedRms = rms(errors(*fused, *log)), potRms = rms(errors(*pot, *log));
    // Fused sigma ~0.9 mrad against the potentiometer's 2 mrad.
    EXPECT_LT(fusedRms, 0.6 * potRms) << fusedRms << " vs " << potRms;
}

TEST(RigSimulator, NoiseFreeTrolleyReconstructsExactly) {
    sim::TrolleyRigOptions o = smallTrolley();
    o.rangeNoiseM = o.poseNoiseM = o.poseNoiseRad = 0;
    auto log = sim::simulateTrolleyLog(scene(), o);
    ASSERT_TRUE(log.ok()) << log.error().describe();
    std::vector<std::string> warnings;
    TaskContext ctx;
    ctx.log = [&](LogLevel, std::string_view m) { warnings.emplace_back(m); };
    auto out = io::parseTrolleyBytes(log->text, "rig_trolley.csv", ctx);
    ASSERT_TRUE(out.ok()) << out.error().describe();
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    ASSERT_EQ(out->scans.size(), 1u);
    ASSERT_EQ(pointCount(*out), log->truthWorld.size());
    EXPECT_GT(log->truthWorld.size(), 5000u);
    const auto e = errors(*out, *log);
    EXPECT_LT(*std::max_element(e.begin(), e.end()), 2e-4);
}

TEST(RigSimulator, NoisyTrolleyLiesWithinTheNoise) {
    auto log = sim::simulateTrolleyLog(scene(), smallTrolley());
    ASSERT_TRUE(log.ok()) << log.error().describe();
    auto out = io::parseTrolleyBytes(log->text, "rig_trolley.csv");
    ASSERT_TRUE(out.ok()) << out.error().describe();
    const auto e = errors(*out, *log);
    ASSERT_EQ(e.size(), log->truthWorld.size());
    // 5 mm range, 3 mm per pose axis, 1 mrad heading over lever arms of a few metres.
    EXPECT_GT(fractionBelow(e, 0.03), 0.99);
    EXPECT_LT(rms(e), 0.012);
    EXPECT_GT(rms(e), 0.003); // the noise is really there
}

TEST(RigSimulator, SameOptionsSameLogAndBadOptionsRejected) {
    auto a = sim::simulateTrolleyLog(scene(), smallTrolley());
    auto b = sim::simulateTrolleyLog(scene(), smallTrolley());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->text, b->text);
    sim::TrolleyRigOptions other = smallTrolley();
    other.seed = 99;
    EXPECT_NE(sim::simulateTrolleyLog(scene(), other)->text, a->text);
    sim::RotatingRigOptions bad = smallRotating();
    bad.beamsPerScan = 2;
    auto r = sim::simulateRotatingPlatformLog(scene(), bad);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::InvalidArgument);
}

namespace {
int runSim(const std::string& args) {
    const std::string cmd = std::string(SCANTAG_BIN_DIR) + "/scantag-sim " + args + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
} // namespace

TEST(RigSimTool, WritesRigLogsOnlyWhenAsked) {
    const fs::path plain = fs::path(SCANTAG_TEST_TMP) / "rig_tool_plain";
    const fs::path rigs = fs::path(SCANTAG_TEST_TMP) / "rig_tool_both";
    fs::remove_all(plain);
    fs::remove_all(rigs);
    ASSERT_EQ(runSim("--out " + plain.string() + " --seed 3 --scans 2 --step-deg 3 --quiet"), 0);
    ASSERT_EQ(runSim("--out " + rigs.string() + " --seed 3 --scans 2 --step-deg 3 --quiet --rig both"), 0);
    EXPECT_FALSE(fs::exists(plain / "rig_rotating.csv"));
    EXPECT_FALSE(fs::exists(plain / "rig_trolley.csv"));
    for (const char* f : {"scan_00.ply", "scan_01.ptx", "ground_truth.json", "tags.csv", "picks.csv"})
        EXPECT_EQ(slurp(plain / f), slurp(rigs / f)) << f;
    auto rot = io::readRotatingPlatformLog(rigs / "rig_rotating.csv", {});
    ASSERT_TRUE(rot.ok()) << rot.error().describe();
    EXPECT_EQ(rot->scans.size(), 2u);
    auto trolley = io::readTrolleyLog(rigs / "rig_trolley.csv");
    ASSERT_TRUE(trolley.ok()) << trolley.error().describe();
    EXPECT_GT(trolley->scans[0].cloud.size(), 1000u);
    EXPECT_EQ(runSim("--out " + rigs.string() + " --rig bicycle"), 2);
}
