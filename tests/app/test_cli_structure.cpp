// scantag-cli run --detect on a room written by scantag-sim: model.json gains a "structure"
// section and one label PNG per wall; bad parameters fail with one line naming the parameter.
#include "RunProcess.h"

#include "core/model/Model.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using scantag::testing::ProcessResult;
using scantag::testing::runProcess;
namespace fs = std::filesystem;

namespace {
const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const std::string kSim = std::string(SCANTAG_BIN_DIR) + "/scantag-sim";
const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "cli-structure";

const fs::path& simulatedRoom() {
    static const fs::path dir = [] {
        // One folder per test: CTest runs each test as its own process, possibly in parallel.
        const fs::path d = kTmp / (std::string("sim-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(d);
        auto s = runProcess(kSim, {"--out", d.string(), "--seed", "1", "--scans", "3", "--step-deg", "0.25", "--quiet"});
        if (s.exitCode != 0) throw std::runtime_error("scantag-sim failed: " + s.err);
        return d;
    }();
    return dir;
}
// `run --detect` on a simulated room's three scans, picks and tags, as the sample project does.
ProcessResult runDetect(const fs::path& room, const fs::path& out) {
    return runProcess(kCli, {"run", (room / "scan_00.ply").string(), (room / "scan_01.ply").string(), (room / "scan_02.ply").string(),
                             "--picks", (room / "picks.csv").string(), "--tags", (room / "tags.csv").string(), "--detect",
                             "--out", out.string()});
}

} // namespace

TEST(CliDetect, WritesStructureAndLabelImages) {
    const fs::path& d = simulatedRoom();
    const fs::path out = kTmp / "out";
    fs::remove_all(out);
    auto r = runDetect(d, out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("structure: floor"), std::string::npos) << r.out;
    auto m = scantag::model::readModelFile(out);
    ASSERT_TRUE(m) << m.error().describe();
    ASSERT_TRUE(m->structure);
    EXPECT_TRUE(m->problems.empty());
    const auto& s = *m->structure;
    EXPECT_GE(s.walls.size(), 4u);
    EXPECT_FALSE(s.openings.empty());
    // Registered from picks, the world is scan 0's frame: the storey height is what matters.
    EXPECT_GT(s.ceiling.z - s.floor.z, 2.4);
    for (const auto& w : s.walls) {
        ASSERT_TRUE(s.labelImages.count(w.id)) << w.id;
        EXPECT_TRUE(fs::is_regular_file(out / s.labelImages.at(w.id))) << w.id;
        EXPECT_FALSE(w.tag.empty()) << w.id; // every wall took its tag's EPC
    }
    std::size_t matched = 0;
    for (const auto& t : s.tags) matched += t.status == "matched";
    EXPECT_GE(matched, s.walls.size() + s.openings.size());
}

TEST(CliDetect, BadParameterIsOneLineNamingIt) {
    const fs::path& d = simulatedRoom();
    auto r = runProcess(kCli, {"run", (d / "scan_00.ply").string(), "--detect", "--param", "structure.voxel_size_m=9",
                               "--out", (kTmp / "bad").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("voxel_size_m"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    auto n = runProcess(kCli, {"run", (d / "scan_00.ply").string(), "--stages", "import", "--param", "structure.voxel_size_m=0.03",
                               "--out", (kTmp / "bad").string()});
    EXPECT_EQ(n.exitCode, 1);
    EXPECT_NE(n.err.find("needs the detect stage"), std::string::npos) << n.err;
}

// `detect` is the structure stage alone: scans placed by `register --out poses.json` must give the
// same structure as `run --picks ... --detect` (same code, same poses).
TEST(CliDetect, DetectWithPosesMatchesRunDetect) {
    const fs::path& d = simulatedRoom();
    const std::vector<std::string> scans{(d / "scan_00.ply").string(), (d / "scan_01.ply").string(), (d / "scan_02.ply").string()};
    const fs::path dir = kTmp / "detect";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> reg{"register"};
    reg.insert(reg.end(), scans.begin(), scans.end());
    for (const char* a : {"--picks", "", "--out", ""}) reg.emplace_back(a);
    reg[reg.size() - 3] = (d / "picks.csv").string();
    reg.back() = (dir / "poses.json").string();
    auto r = runProcess(kCli, reg);
    ASSERT_EQ(r.exitCode, 0) << r.err;

    std::vector<std::string> det{"detect"};
    det.insert(det.end(), scans.begin(), scans.end());
    for (const auto& a : {std::string("--poses"), (dir / "poses.json").string(), std::string("--tags"), (d / "tags.csv").string(),
                          std::string("--out"), (dir / "model.json").string()})
        det.push_back(a);
    auto x = runProcess(kCli, det);
    ASSERT_EQ(x.exitCode, 0) << x.err;
    EXPECT_NE(x.out.find("structure: floor"), std::string::npos) << x.out;
    auto m = scantag::model::readModelFile(dir / "model.json");
    ASSERT_TRUE(m) << m.error().describe();
    ASSERT_TRUE(m->structure);
    EXPECT_TRUE(m->problems.empty());
    EXPECT_TRUE(fs::is_regular_file(dir / "structure" / "topview.png"));
    ASSERT_EQ(m->scans.size(), 3u);
    for (const auto& s : m->scans) EXPECT_TRUE(s.worldFromScan) << s.name;

    const fs::path runOut = kTmp / "detect-run";
    fs::remove_all(runOut);
    std::vector<std::string> run{"run"};
    run.insert(run.end(), scans.begin(), scans.end());
    for (const auto& a : {std::string("--picks"), (d / "picks.csv").string(), std::string("--tags"), (d / "tags.csv").string(),
                          std::string("--detect"), std::string("--out"), runOut.string()})
        run.push_back(a);
    auto y = runProcess(kCli, run);
    ASSERT_EQ(y.exitCode, 0) << y.err;
    auto n = scantag::model::readModelFile(runOut / "model.json");
    ASSERT_TRUE(n && n->structure);
    const auto& a = *m->structure;
    const auto& b = *n->structure;
    EXPECT_NEAR(a.floor.z, b.floor.z, 1e-6);
    EXPECT_NEAR(a.ceiling.z, b.ceiling.z, 1e-6);
    ASSERT_EQ(a.walls.size(), b.walls.size());
    EXPECT_EQ(a.openings.size(), b.openings.size());
    for (std::size_t i = 0; i < a.walls.size(); ++i) {
        EXPECT_LT((a.walls[i].start - b.walls[i].start).norm(), 1e-4) << a.walls[i].id;
        EXPECT_EQ(a.walls[i].tag, b.walls[i].tag) << a.walls[i].id;
    }
}

TEST(CliDetect, PosesThatDoNotNameAScanAreOneLineErrors) {
    const fs::path& d = simulatedRoom();
    const fs::path dir = kTmp / "detect-bad";
    fs::create_directories(dir);
    {
        std::ofstream f(dir / "poses.json");
        f << R"({"schema":"scantag.poses/1","scans":[{"name":"scan_00","registered":true,"world_from_scan":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]})";
    }
    auto r = runProcess(kCli, {"detect", (d / "scan_00.ply").string(), (d / "scan_01.ply").string(), "--poses",
                               (dir / "poses.json").string(), "--out", (dir / "model.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no pose for scan 'scan_01'"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    {
        std::ofstream f(dir / "poses.json");
        f << R"({"schema":"scantag.poses/1","scans":[{"name":"scan_00","registered":true,"world_from_scan":[2,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]})";
    }
    auto s = runProcess(kCli, {"detect", (d / "scan_00.ply").string(), "--poses", (dir / "poses.json").string(), "--out",
                               (dir / "model.json").string()});
    EXPECT_EQ(s.exitCode, 1);
    EXPECT_NE(s.err.find("poses.json"), std::string::npos) << s.err;
    auto t = runProcess(kCli, {"detect", (d / "scan_00.ply").string(), "--param", "icp.max_iterations=3", "--out",
                               (dir / "model.json").string()});
    EXPECT_EQ(t.exitCode, 1);
    EXPECT_NE(t.err.find("expected structure.NAME=VALUE"), std::string::npos) << t.err;
}

// The bundled sample (cmake/SampleProject.cmake: L room, seed 2012, 3 scans at 0.2 deg) through
// `run --picks --detect`, against its ground truth. Registered from picks, the result is in scan 0's
// frame, where the L stands rotated: at the 2 cm top-view cell its diagonal walls once left the
// region around the scanners open and the run failed.
TEST(CliDetect, SampleLRoomMatchesGroundTruth) {
    const fs::path d = kTmp / "sample-L";
    fs::remove_all(d);
    auto s = runProcess(kSim, {"--out", d.string(), "--seed", "2012", "--layout", "L", "--scans", "3", "--step-deg", "0.2",
                               "--formats", "ply", "--quiet"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    const fs::path out = kTmp / "sample-L-out";
    fs::remove_all(out);
    auto r = runDetect(d, out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto truth = nlohmann::json::parse(std::ifstream(d / "ground_truth.json"));
    const auto model = nlohmann::json::parse(std::ifstream(out / "model.json"));
    const auto& st = model.at("structure");
    // Scan 0's true pose takes the result into the truth's frame (registration error is sub-mm).
    const auto& m = truth.at("scans").at(0).at("world_from_scan");
    auto world = [&](const nlohmann::json& p) {
        const double x = p.at(0), y = p.at(1);
        return Eigen::Vector2d(double(m[0]) * x + double(m[1]) * y + double(m[3]), double(m[4]) * x + double(m[5]) * y + double(m[7]));
    };
    const double z0 = m[11];
    EXPECT_NEAR(double(st.at("floor").at("z")) + z0, double(truth.at("floor_z")), 0.01);
    EXPECT_NEAR(double(st.at("ceiling").at("z")) + z0, double(truth.at("ceiling_z")), 0.01);
    ASSERT_EQ(st.at("walls").size(), truth.at("walls").size());
    for (const auto& tw : truth.at("walls")) {
        const Eigen::Vector2d a(tw.at("start").at(0), tw.at("start").at(1)), b(tw.at("end").at(0), tw.at("end").at(1));
        const Eigen::Vector2d n(tw.at("plane").at(0), tw.at("plane").at(1));
        const double c = tw.at("plane").at(3);
        const nlohmann::json* best = nullptr;
        double bestD = 1e9;
        for (const auto& w : st.at("walls"))
            if (double dd = (world(w.at("start")) - a).norm() + (world(w.at("end")) - b).norm(); dd < bestD) { bestD = dd; best = &w; }
        ASSERT_NE(best, nullptr);
        const std::string id = tw.at("id");
        const Eigen::Vector2d s0 = world(best->at("start")), s1 = world(best->at("end"));
        EXPECT_LT((s0 - a).norm(), 0.03) << id; // endpoints, including the L's reflex corner
        EXPECT_LT((s1 - b).norm(), 0.03) << id;
        for (const Eigen::Vector2d& e : {s0, s1}) EXPECT_LT(std::abs(n.dot(e) + c), 0.01) << id; // plane offset
        EXPECT_LT(std::acos(std::min(1.0, std::abs(n.dot(Eigen::Vector2d(-(s1 - s0).y(), (s1 - s0).x()).normalized())))) * 180 / M_PI, 0.5)
            << id;
        EXPECT_EQ(best->value("tag", ""), tw.at("tag")) << id;
    }
    ASSERT_EQ(st.at("openings").size(), truth.at("openings").size());
    for (const auto& to : truth.at("openings")) {
        const Eigen::Vector2d c(to.at("centre").at(0), to.at("centre").at(1));
        const nlohmann::json* best = nullptr;
        double bestD = 0.6;
        for (const auto& o : st.at("openings"))
            if (double dd = (world(o.at("center")) - c).norm(); dd < bestD) { bestD = dd; best = &o; }
        const std::string id = to.at("id");
        ASSERT_NE(best, nullptr) << id;
        EXPECT_EQ(best->at("type"), to.at("type")) << id;
        EXPECT_EQ(best->value("tag", ""), to.at("tag")) << id;
        EXPECT_NEAR(double(best->at("width_m")), double(to.at("width")), 0.01) << id;
        EXPECT_NEAR(double(best->at("height_m")), double(to.at("height")), 0.01) << id;
        EXPECT_NEAR(double(best->at("sill_m")), double(to.at("sill_height")), 0.01) << id;
    }
}
