// The scantag-cli contract: exit 0 success, 1 failure with one stderr line naming the file, 2 usage;
// never a death by signal, whatever the input.
#include "RunProcess.h"

#include "core/geometry/Scan.h"
#include "core/model/Model.h"
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>

using scantag::testing::runProcess;
namespace fs = std::filesystem;

namespace {
const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "cli";
const fs::path kData = fs::path(SCANTAG_SHARED_DATA);

void writeFile(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}
} // namespace

TEST(CliContract, VersionAndUsageExitCodes) {
    auto v = runProcess(kCli, {"--version"});
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.out.find("scantag-cli "), std::string::npos);
    EXPECT_EQ(runProcess(kCli, {}).exitCode, 2);
    EXPECT_EQ(runProcess(kCli, {"frobnicate"}).exitCode, 2);
    EXPECT_EQ(runProcess(kCli, {"info"}).exitCode, 2);
    EXPECT_EQ(runProcess(kCli, {"run", "a.ply"}).exitCode, 2); // --out missing
    EXPECT_EQ(runProcess(kCli, {"info", "--bogus", "x"}).exitCode, 2);
}

TEST(CliContract, FailureIsOneLineNamingTheFile) {
    auto r = runProcess(kCli, {"info", "/nonexistent/room.ply"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("/nonexistent/room.ply"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

    const auto garbage = kTmp / "garbage.ply";
    writeFile(garbage, "ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n");
    r = runProcess(kCli, {"info", garbage.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("garbage.ply"), std::string::npos) << r.err;
}

TEST(CliInfo, RealPtxFromAnotherTool) {
    const auto file = kData / "ptx/pumpA-derived/pumpA_from_e57.ptx";
    auto r = runProcess(kCli, {"info", file.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["file"], file.string());
    EXPECT_EQ(j["format"], "ptx");
    ASSERT_EQ(j["scans"].size(), 1u);
    EXPECT_EQ(j["scans"][0]["points"], 155201);
    EXPECT_EQ(j["scans"][0]["grid"], nlohmann::json::array({1074, 345}));
    EXPECT_EQ(j["scans"][0]["world_from_scan"].size(), 16u);
}

TEST(CliInfo, SeveralFilesGiveOneObjectPerLineAndBadOnesDoNotHideGoodOnes) {
    const auto good = kData / "ptx/pdal/multiple-and-transform.ptx";
    auto r = runProcess(kCli, {"info", good.string(), "/nonexistent.ptx", good.string()});
    EXPECT_EQ(r.exitCode, 1);
    std::istringstream lines(r.out);
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
        auto j = nlohmann::json::parse(line);
        EXPECT_EQ(j["scans"].size(), 2u);
        ++n;
    }
    EXPECT_EQ(n, 2);
}

TEST(CliInfo, FuzzedFilesNeverKillTheProcess) {
    const std::vector<std::string> seeds = {
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 2 3\n4 5 6\n",
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nend_header\n" + std::string(26, '\x01'),
        "2\n1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 2 3 0.5\n0 0 0 0.5\n"};
    std::mt19937 rng(1234);
    int runs = 0;
    for (int i = 0; i < 120; ++i) {
        std::string bytes = seeds[std::size_t(i) % seeds.size()];
        const int flips = 1 + int(rng() % 6);
        for (int k = 0; k < flips; ++k) bytes[rng() % bytes.size()] = char(rng() % 256);
        if (rng() % 3 == 0) bytes.resize(rng() % bytes.size());
        const auto f = kTmp / ("fuzz_" + std::to_string(i) + (i % 3 == 2 ? ".ptx" : ".ply"));
        writeFile(f, bytes);
        auto r = runProcess(kCli, {"info", f.string()});
        ASSERT_FALSE(r.signalled) << f << " killed by signal " << r.signal;
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << f;
        if (r.exitCode == 1) EXPECT_NE(r.err.find(f.filename().string()), std::string::npos) << r.err;
        ++runs;
    }
    EXPECT_EQ(runs, 120);
}

TEST(CliRun, WritesModelJsonHoldingTheScans) {
    const auto out = kTmp / "run_out";
    fs::remove_all(out);
    const auto file = kData / "ptx/pdal/multiple-and-transform.ptx";
    // Import alone: detection fails on this scan (no room in it), which test_cli_structure covers.
    auto r = runProcess(kCli, {"run", file.string(), "--stages", "import", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out / "model.json");
    auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["schema"], "scantag.model/1");
    EXPECT_EQ(j["units"], "m");
    ASSERT_EQ(j["scans"].size(), 2u);
    EXPECT_GT(j["scans"][0]["points"].get<int>(), 0);
    EXPECT_EQ(j["scans"][0]["world_from_scan"].size(), 16u);
    EXPECT_FALSE(j.contains("registration")); // no picks given: the stage did not run
    EXPECT_FALSE(j.contains("walls"));
    // The scan file is referenced so that model.json's folder can find it.
    EXPECT_TRUE(fs::exists(out / j["scans"][0]["file"].get<std::string>()));
}

TEST(CliRun, BadPicksFailWithTheirFileName) {
    const auto picks = kTmp / "bad_picks.csv";
    writeFile(picks, "target,scan,x_m,y_m,z_m\nT1,scan_00,oops,0,0\n");
    const auto file = kData / "ptx/pdal/no-color.ptx";
    auto r = runProcess(kCli, {"run", file.string(), "--picks", picks.string(), "--out", (kTmp / "o2").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bad_picks.csv: line 2"), std::string::npos) << r.err;
}

// Acceptance: `info` on a PTX and a PLY written by the simulator prints the simulated point counts,
// and `run` with the simulated picks recovers the true relative poses.
TEST(CliWithSimulator, InfoCountsAndRunRegistersTheRoom) {
    using namespace scantag;
    sim::SceneOptions so;
    so.seed = 31;
    so.scannerCount = 2;
    auto scene = sim::makeScene(so);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    sim::ScanOptions opt;
    opt.stepDeg = 1.0;
    auto scans = sim::simulateScans(*scene, opt);
    ASSERT_TRUE(scans.ok()) << scans.error().message;

    const auto dir = kTmp / "sim31";
    fs::remove_all(dir);
    const std::string sim = std::string(SCANTAG_BIN_DIR) + "/scantag-sim";
    auto s = runProcess(sim, {"--out", dir.string(), "--seed", "31", "--scans", "2", "--step-deg", "1", "--quiet"});
    ASSERT_EQ(s.exitCode, 0) << s.err;

    for (const char* ext : {".ptx", ".ply"}) {
        auto r = runProcess(kCli, {"info", (dir / (std::string("scan_01") + ext)).string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["scans"][0]["points"].get<std::size_t>(), (*scans)[1].cloud.size()) << ext;
        EXPECT_EQ(j["scans"][0]["grid"], nlohmann::json::array({150, 360})) << ext;
    }

    const auto out = dir / "out";
    // 1-degree scans put only a handful of points on a sphere, too few to snap: the picks are used as
    // given (they are the simulator's centres); snapping is tested in test_cli_register.
    auto r = runProcess(kCli, {"run", (dir / "scan_00.ply").string(), (dir / "scan_01.ply").string(), "--picks",
                               (dir / "picks.csv").string(), "--tags", (dir / "tags.csv").string(), "--no-snap", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out / "model.json");
    auto j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("registration"));
    EXPECT_LT(j["registration"]["rms_m"].get<double>(), 0.01); // 2 mm pick noise per axis
    EXPECT_GT(j["registration"]["rms_m"].get<double>(), 0.0);
    // Truth: scan0_from_scan1 = inverse(world_from_scan0) * world_from_scan1.
    const Eigen::Isometry3d truth = scene->scanners[0].worldFromScan.inverse() * scene->scanners[1].worldFromScan;
    std::array<double, 16> m{};
    for (std::size_t k = 0; k < 16; ++k) m[k] = j["scans"][1]["world_from_scan"][k].get<double>();
    auto pose = fromRowMajor(m, "model.json");
    ASSERT_TRUE(pose.ok());
    EXPECT_LT((pose->translation() - truth.translation()).norm(), 0.01);
    EXPECT_LT(Eigen::AngleAxisd(pose->linear().transpose() * truth.linear()).angle(), 0.005);
}

TEST(CliInfo, EveryImportedFormatThroughThePlugins) {
    struct Case { const char* file; const char* format; std::size_t points; nlohmann::json grid; };
    const Case cases[] = {
        {"e57/pye57/pumpAVisualReferenceImage.e57", "e57", 155201, nlohmann::json::array({1074, 345})},
        {"las/pdal/autzen_trim.las", "las-1.2-pf3", 110000, nullptr},
        {"ptx/pdal/1.2-with-color.ptx", "ptx", 15 * 71, nlohmann::json::array({71, 15})},
    };
    for (const auto& c : cases) {
        auto r = runProcess(kCli, {"info", (kData / c.file).string()});
        ASSERT_EQ(r.exitCode, 0) << c.file << ": " << r.err;
        auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["format"], c.format) << c.file;
        if (c.points) EXPECT_EQ(j["scans"][0]["points"].get<std::size_t>(), c.points) << c.file;
        EXPECT_EQ(j["scans"][0]["grid"], c.grid) << c.file;
    }
    auto laz = runProcess(kCli, {"info", (kData / "las/pdal/autzen_trim.laz").string()});
    EXPECT_EQ(laz.exitCode, 1);
    EXPECT_NE(laz.err.find("compressed LAS (LAZ) is not supported"), std::string::npos) << laz.err;
    EXPECT_NE(laz.err.find("autzen_trim.laz"), std::string::npos) << laz.err;
}

TEST(CliRun, TagsAreCopiedNextToModelJsonAndListedInIt) {
    using namespace scantag;
    const auto dir = kTmp / "run_tags";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto scan = dir / "one.ply";
    {
        std::ofstream ply(scan);
        ply << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
               "0 0 0\n1 0 0\n0 1 0\n";
    }
    // Upper-case EPCs and blanks: the copy is the canonical text, not the input's bytes.
    const auto input = dir / "reader.csv";
    {
        std::ofstream t(input);
        t << rfid::kTagTableHeader << "\n"
          << "30340242201D8840009EFC01,wall,,4.5,,2.6,,,,,,1,#AABBCC,1,2,1.2,north wall,-51.5,2,17\n"
          << "30340242201D8840009EFC02, table ,,,,0.75,,1.2,,,,,,,,,,,,\n";
    }
    const auto out = dir / "out";
    // Three points hold no room: the tag copy is the import stage's business alone.
    auto r = runProcess(kCli, {"run", scan.string(), "--tags", input.string(), "--stages", "import", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto m = model::readModelFile(out);
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_TRUE(m->tags.has_value());
    EXPECT_EQ(m->tags->file, "tags.csv");
    EXPECT_EQ(m->tags->count, 2u);
    auto copied = rfid::readTagTable(model::resolveModelPath(out / "model.json", m->tags->file));
    ASSERT_TRUE(copied.ok()) << copied.error().message;
    auto original = rfid::readTagTable(input);
    ASSERT_TRUE(original.ok());
    EXPECT_EQ(*copied, *original);
    EXPECT_EQ((*copied)[0].epc, "30340242201d8840009efc01");

    // The input may be the output folder's own tags.csv (as the sample project does).
    r = runProcess(kCli, {"run", scan.string(), "--tags", (out / "tags.csv").string(), "--stages", "import", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto again = rfid::readTagTable(out / "tags.csv");
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(*again, *original);

    // Without --tags, no entry.
    r = runProcess(kCli, {"run", scan.string(), "--stages", "import", "--out", (dir / "out2").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto plain = model::readModelFile(dir / "out2");
    ASSERT_TRUE(plain.ok());
    EXPECT_FALSE(plain->tags.has_value());
}
