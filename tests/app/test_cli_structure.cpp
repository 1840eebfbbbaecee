// scantag-cli run --detect on a room written by scantag-sim: model.json gains a "structure"
// section and one label PNG per wall; bad parameters fail with one line naming the parameter.
#include "RunProcess.h"

#include "core/model/Model.h"

#include <gtest/gtest.h>

#include <filesystem>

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
} // namespace

TEST(CliDetect, WritesStructureAndLabelImages) {
    const fs::path& d = simulatedRoom();
    const fs::path out = kTmp / "out";
    fs::remove_all(out);
    auto r = runProcess(kCli, {"run", (d / "scan_00.ply").string(), (d / "scan_01.ply").string(), (d / "scan_02.ply").string(),
                               "--picks", (d / "picks.csv").string(), "--tags", (d / "tags.csv").string(), "--detect",
                               "--out", out.string()});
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
    auto n = runProcess(kCli, {"run", (d / "scan_00.ply").string(), "--param", "structure.voxel_size_m=0.03", "--out", (kTmp / "bad").string()});
    EXPECT_EQ(n.exitCode, 1);
    EXPECT_NE(n.err.find("--detect"), std::string::npos) << n.err;
}
