// scantag-cli run --project and project info, through the binary.
#include "RunProcess.h"

#include "core/io/ScanIO.h"
#include "core/project/ProjectStore.h"
#include "core/project/SourceChecksum.h"
#include "core/rfid/TagTableCsv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using scantag::testing::runProcess;
namespace fs = std::filesystem;
using namespace scantag;

namespace {
const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const std::string kSim = std::string(SCANTAG_BIN_DIR) + "/scantag-sim";
const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "cli-project";
} // namespace

TEST(CliProject, RunCreatesThenUpdatesAProjectAndInfoSummarisesIt) {
    const auto dir = kTmp / "sim";
    fs::remove_all(kTmp);
    auto s = runProcess(kSim, {"--out", dir.string(), "--seed", "12", "--scans", "3", "--step-deg", "1.5", "--quiet"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    const auto project = kTmp / "room.stproj";

    // First run: two scans, no picks.
    auto r = runProcess(kCli, {"run", (dir / "scan_00.ply").string(), (dir / "scan_01.ply").string(), "--out",
                               (kTmp / "out1").string(), "--project", project.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("saved " + project.string()), std::string::npos) << r.out;
    auto info = runProcess(kCli, {"project", "info", project.string()});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    auto j = nlohmann::json::parse(info.out);
    EXPECT_EQ(j["schema_version"], project::kSchemaVersion);
    EXPECT_EQ(j["scans"], 2);
    EXPECT_EQ(j["registrations"], 0);
    EXPECT_EQ(j["tags"], 0);

    // Second run into the same project: scan_01 again (replaced), scan_02 new, picks and tags. The
    // 1.5-degree scans hold too few points per sphere to snap, so the picks are used as centres.
    r = runProcess(kCli, {"run", (dir / "scan_00.ply").string(), (dir / "scan_01.ply").string(),
                          (dir / "scan_02.ply").string(), "--picks", (dir / "picks.csv").string(), "--no-snap", "--tags",
                          (dir / "tags.csv").string(), "--out", (kTmp / "out2").string(), "--project", project.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    info = runProcess(kCli, {"project", "info", project.string()});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    j = nlohmann::json::parse(info.out);
    const auto tags = rfid::readTagTable(dir / "tags.csv");
    ASSERT_TRUE(tags);
    EXPECT_EQ(j["scans"], 3);
    EXPECT_EQ(j["registrations"], 1);
    EXPECT_EQ(j["tags"], tags->size());
    EXPECT_GT(j["picks"].get<int>(), 8);
    std::uint64_t points = 0;
    for (int k = 0; k < 3; ++k) {
        const auto file = dir / ("scan_0" + std::to_string(k) + ".ply");
        auto read = io::readScanFile(file);
        ASSERT_TRUE(read);
        const auto& list = j["scan_list"][k];
        EXPECT_EQ(list["name"], "scan_0" + std::to_string(k));
        EXPECT_EQ(list["points"], read->scans[0].cloud.size());
        EXPECT_EQ(list["source_checksum"], *project::checksumFile(file));
        points += read->scans[0].cloud.size();
    }
    EXPECT_EQ(j["points"], points);

    // The stored points and poses are the imported ones, and the registration moved scan 1.
    auto store = project::ProjectStore::open(project, project::Access::ReadOnly);
    ASSERT_TRUE(store) << store.error().describe();
    auto stored = (*store)->loadScan("scan_01");
    ASSERT_TRUE(stored);
    auto original = io::readScanFile(dir / "scan_01.ply");
    EXPECT_EQ(stored->cloud.positions, original->scans[0].cloud.positions);
    auto regs = (*store)->registrations();
    ASSERT_TRUE(regs);
    ASSERT_EQ(regs->size(), 1u);
    EXPECT_LT(regs->front().rmsM, 0.01);
    ASSERT_TRUE(regs->front().poses[1].worldFromScan);
    EXPECT_GT(regs->front().poses[1].worldFromScan->translation().norm(), 0.1);
}

// Its own folder: the other tests start by clearing kTmp, and ctest runs them side by side (the
// junk file once vanished under this test).
TEST(CliProject, InfoRefusesBadFilesWithOneLineNamingThem) {
    const fs::path tmp = kTmp.parent_path() / "cli-project-refuse";
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const auto junk = tmp / "junk.stproj";
    std::ofstream(junk) << "not a project";
    auto r = runProcess(kCli, {"project", "info", junk.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(junk.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not a SQLite database"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    r = runProcess(kCli, {"project", "info", (tmp / "absent.stproj").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(runProcess(kCli, {"project"}).exitCode, 2);
    EXPECT_EQ(runProcess(kCli, {"project", "info"}).exitCode, 2);
    // run into a file that is not a project: refused, and the file is left alone.
    const auto scan = tmp / "scan.xyz";
    std::ofstream(scan) << "0 0 0\n1 0 0\n0 1 0\n";
    r = runProcess(kCli, {"run", scan.string(), "--out", (tmp / "o").string(), "--project", junk.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(junk.string()), std::string::npos) << r.err; // refused for the project, not the scan
    std::ifstream in(junk);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text, "not a project");
}

// A project keeps the parameters its results came from (issue 16: ProjectContent::parameterSets
// was written by nobody): every set the run was made with, with the values given on the command
// line, readable back into the same sets.
TEST(CliProject, RunSavesTheParameterSetsItUsed) {
    const fs::path tmp = kTmp.parent_path() / "cli-project-params";
    fs::remove_all(tmp);
    const auto dir = tmp / "sim";
    auto s = runProcess(kSim, {"--out", dir.string(), "--seed", "12", "--scans", "2", "--step-deg", "1.5", "--quiet"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    const auto project = tmp / "room.stproj";
    auto r = runProcess(kCli, {"run", (dir / "scan_00.ply").string(), (dir / "scan_01.ply").string(), "--picks",
                               (dir / "picks.csv").string(), "--no-snap", "--target-radius", "0.06", "--param",
                               "target_fit.max_rms_m=0.007", "--param", "network_adjustment.huber_m=0.02", "--out",
                               (tmp / "out").string(), "--project", project.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto info = runProcess(kCli, {"project", "info", project.string()});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["parameter_sets"], 4) << info.out;

    auto store = project::ProjectStore::open(project, project::Access::ReadOnly);
    ASSERT_TRUE(store) << store.error().describe();
    auto sets = (*store)->parameterSets();
    ASSERT_TRUE(sets);
    for (const char* name : {"target_fit", "network_adjustment", "target_qa", "icp"}) EXPECT_TRUE(sets->count(name)) << name;
    const auto values = [&](const char* name) { return nlohmann::json::parse(sets->at(name))["values"]; };
    EXPECT_EQ(values("target_fit")["target_radius_m"], 0.06);
    EXPECT_EQ(values("target_fit")["max_rms_m"], 0.007);
    EXPECT_EQ(values("network_adjustment")["huber_m"], 0.02);
    EXPECT_EQ(values("target_qa")["loo_factor"], 3.0); // defaults are stored too: the file says what was used
}
