// Ground truth JSON, tags CSV, picks CSV and the scantag-sim tool.
#include "test_sim_common.h"

#include "core/io/ScanIO.h"
#include "core/sim/Epc.h"
#include "core/sim/RayCaster.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>

using namespace scantag;
using namespace scantag::sim;
using namespace scantag::sim::testing;
namespace fs = std::filesystem;

TEST(SimOutputs, TagsCsvHasOneRowPerTaggedElement) {
    const SceneSpec s = sceneOrDie(SceneOptions{});
    const auto rows = lines(tagsCsv(s));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], "epc,element,kind,length_m,width_m,height_m,depth_m,area_m2,volume_m3,leg_length_m,"
                       "leg_separation_m,openings,colour,x,y,z,label,rssi_dbm,antenna,read_count");
    std::size_t tagged = 0;
    for (const auto& f : s.furniture) tagged += f.type != "box";
    ASSERT_EQ(rows.size() - 1, s.walls.size() + 2 + s.openings.size() + tagged);
    std::set<std::string> epcs;
    const std::regex hex24("[0-9a-f]{24}"), colour("#[0-9a-f]{6}");
    std::map<std::string, std::vector<std::string>> byLabel;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto c = splitCsv(rows[r]);
        ASSERT_EQ(c.size(), 20u) << rows[r];
        EXPECT_TRUE(std::regex_match(c[0], hex24)) << c[0];
        EXPECT_EQ(c[0].substr(0, 2), "30"); // SGTIN-96 header
        EXPECT_TRUE(epcs.insert(c[0]).second) << "duplicate EPC " << c[0];
        EXPECT_TRUE(std::regex_match(c[12], colour)) << c[12];
        const double rssi = std::stod(c[17]);
        EXPECT_LE(rssi, -30);
        EXPECT_GE(rssi, -90);
        EXPECT_GE(std::stoi(c[19]), 1);
        byLabel[c[16]] = c;
    }
    for (const auto& w : s.walls) {
        ASSERT_TRUE(byLabel.count(w.id));
        const auto& c = byLabel[w.id];
        EXPECT_EQ(c[0], w.tag);
        EXPECT_EQ(c[1], "wall");
        std::size_t inGt = 0;
        for (const auto& o : s.openings) inGt += o.wall == w.id;
        EXPECT_EQ(std::stoul(c[11]), inGt) << w.id;
        EXPECT_NEAR(std::stod(c[3]), (w.end - w.start).norm(), 1e-3);
    }
    for (const auto& o : s.openings) {
        const auto& c = byLabel.at(o.id);
        EXPECT_EQ(c[0], o.tag);
        EXPECT_EQ(c[2], std::string(toString(o.type)));
        EXPECT_NEAR(std::stod(c[4]), o.widthM, 1e-3);
        EXPECT_NEAR(std::stod(c[5]), o.heightM, 1e-3);
    }
    for (const auto& f : s.furniture) {
        if (f.type == "box") { EXPECT_TRUE(f.tag.empty()); continue; }
        const auto& c = byLabel.at(f.id);
        EXPECT_EQ(c[0], f.tag);
        EXPECT_EQ(c[1], f.type);
        if (f.type == "table") EXPECT_NEAR(std::stod(c[5]), f.topHeightM, 1e-3);
        if (f.type == "chair") EXPECT_FALSE(c[9].empty() || c[10].empty());
        if (f.type == "sofa") EXPECT_FALSE(c[7].empty() || c[8].empty());
    }
    EXPECT_EQ(byLabel.at("FLOOR")[0], s.floorTag);
    EXPECT_EQ(byLabel.at("CEILING")[1], "ceiling");
}

TEST(SimOutputs, EpcEncodesSgtin96Fields) {
    // 0x30 | filter 1 | partition 5 | prefix 614141 | item 1 | serial 1, packed by hand.
    EXPECT_EQ(sgtin96(1, 1), "3034257bf400004000000001");
    EXPECT_EQ(elementClassCode("sofa"), 10u);
    EXPECT_NE(sgtin96(1, 2), sgtin96(1, 1));
}

TEST(SimOutputs, GroundTruthJsonReferencesTagsAndPoses) {
    const SceneSpec s = sceneOrDie(SceneOptions{});
    const auto j = nlohmann::json::parse(groundTruthJson(s, ScanOptions{}));
    EXPECT_EQ(j["seed"], 1);
    EXPECT_EQ(j["walls"].size(), s.walls.size());
    EXPECT_EQ(j["scans"].size(), s.scanners.size());
    EXPECT_EQ(j["targets"].size(), s.targets.size());
    const std::string csv = tagsCsv(s);
    for (const auto& w : j["walls"]) EXPECT_NE(csv.find(w["tag"].get<std::string>()), std::string::npos);
    for (const auto& o : j["openings"]) EXPECT_NE(csv.find(o["tag"].get<std::string>()), std::string::npos);
    for (const auto& f : j["furniture"])
        if (!f["tag"].is_null()) EXPECT_NE(csv.find(f["tag"].get<std::string>()), std::string::npos);
    for (std::size_t k = 0; k < s.scanners.size(); ++k) {
        std::array<double, 16> m{};
        for (int i = 0; i < 16; ++i) m[std::size_t(i)] = j["scans"][k]["world_from_scan"][std::size_t(i)];
        const auto pose = fromRowMajor(m, "gt").value();
        EXPECT_TRUE(pose.isApprox(s.scanners[k].worldFromScan, 1e-15));
    }
    EXPECT_DOUBLE_EQ(j["ceiling_z"].get<double>(), s.ceilingZ);
    EXPECT_EQ(j["walls"][0]["plane"].size(), 4u);
}

TEST(SimOutputs, PicksAreExactVisibleTargetsInScanFrames) {
    const Scanned& sc = scanned(1, RoomLayout::Rectangular, 0.5, 0.0);
    const SceneSpec& s = sc.scene;
    const auto rows = lines(picksCsv(s, 0.0, 1));
    ASSERT_EQ(rows[0], "target,scan,x_m,y_m,z_m");
    std::map<std::string, int> perScan;
    std::set<std::pair<std::string, std::string>> listed;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto c = splitCsv(rows[r]);
        ASSERT_EQ(c.size(), 5u);
        std::size_t ti = 0, k = 0;
        while (s.targets[ti].id != c[0]) ++ti;
        while (s.scanners[k].name != c[1]) ++k;
        const Eigen::Vector3d expected = s.scanners[k].worldFromScan.inverse() * s.targets[ti].centre;
        EXPECT_NEAR(std::stod(c[2]), expected.x(), 1e-9);
        EXPECT_NEAR(std::stod(c[3]), expected.y(), 1e-9);
        EXPECT_NEAR(std::stod(c[4]), expected.z(), 1e-9);
        ++perScan[c[1]];
        listed.insert({c[0], c[1]});
    }
    for (const auto& scanner : s.scanners) EXPECT_GE(perScan[scanner.name], 3) << scanner.name;
    // Listed exactly when the nearest hit towards the centre is the target's own sphere.
    const RayCaster caster(s.primitives);
    for (std::size_t ti = 0; ti < s.targets.size(); ++ti)
        for (std::size_t k = 0; k < s.scanners.size(); ++k) {
            const Eigen::Vector3d o = s.scanners[k].worldFromScan.translation();
            const Eigen::Vector3d d = (s.targets[ti].centre - o).normalized();
            const auto hit = caster.cast(o, d, 100.0);
            ASSERT_TRUE(hit.has_value());
            const bool seen = s.primitives[std::size_t(hit->primitive)].element == s.targets[ti].id;
            EXPECT_EQ(seen, listed.count({s.targets[ti].id, s.scanners[k].name}) == 1) << s.targets[ti].id << " " << k;
            // ...and the scan itself has returns on the sphere.
            if (seen && (s.targets[ti].centre - o).norm() < 8.0) {
                std::size_t onSphere = 0;
                for (std::size_t i = 0; i < sc.scans[k].scan.cloud.size(); ++i)
                    onSphere += s.primitives[std::size_t(sc.scans[k].primitiveOfPoint[i])].element == s.targets[ti].id &&
                                sc.scans[k].roleOfPoint[i] == SurfaceRole::Target;
                EXPECT_GT(onSphere, 0u) << s.targets[ti].id << " in " << s.scanners[k].name;
            }
        }
    // Pick noise moves the picks by about sigma.
    const auto noisy = lines(picksCsv(s, 0.002, 1));
    ASSERT_EQ(noisy.size(), rows.size());
    double sum2 = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto a = splitCsv(rows[r]), b = splitCsv(noisy[r]);
        for (int c = 2; c < 5; ++c) sum2 += std::pow(std::stod(a[std::size_t(c)]) - std::stod(b[std::size_t(c)]), 2);
    }
    const double rms = std::sqrt(sum2 / (3.0 * double(rows.size() - 1)));
    EXPECT_GT(rms, 0.0008);
    EXPECT_LT(rms, 0.004);
}

namespace {
int runTool(const std::string& args) {
    const std::string cmd = std::string(SCANTAG_BIN_DIR) + "/scantag-sim " + args + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
} // namespace

TEST(SimTool, WritesTheSurveyFolder) {
    const fs::path dir = fs::path(SCANTAG_TEST_TMP) / "sim_tool";
    fs::remove_all(dir);
    ASSERT_EQ(runTool("--out " + dir.string() + " --seed 4 --layout L --scans 2 --step-deg 2 --quiet"), 0);
    for (const char* f : {"scan_00.ptx", "scan_00.ply", "scan_01.ptx", "scan_01.ply", "ground_truth.json", "tags.csv",
                          "picks.csv"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_FALSE(fs::exists(dir / "scan_02.ply"));
    auto ply = io::readScanFile(dir / "scan_01.ply");
    ASSERT_TRUE(ply.ok()) << ply.error().describe();
    ASSERT_EQ(ply->scans.size(), 1u);
    EXPECT_EQ(ply->scans[0].cloud.grid.rows, 75);
    EXPECT_EQ(ply->scans[0].cloud.grid.cols, 180);
    std::ifstream gt(dir / "ground_truth.json");
    const auto j = nlohmann::json::parse(gt);
    EXPECT_EQ(j["layout"], "L");
    EXPECT_EQ(j["seed"], 4);
    // The same arguments give the same files.
    const fs::path again = fs::path(SCANTAG_TEST_TMP) / "sim_tool_again";
    fs::remove_all(again);
    ASSERT_EQ(runTool("--out " + again.string() + " --seed 4 --layout L --scans 2 --step-deg 2 --quiet --formats ply"), 0);
    auto slurp = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(slurp(dir / "scan_00.ply"), slurp(again / "scan_00.ply"));
    EXPECT_EQ(slurp(dir / "tags.csv"), slurp(again / "tags.csv"));
    EXPECT_FALSE(fs::exists(again / "scan_00.ptx"));
}

TEST(SimTool, BadArgumentsExitWithUsageCode) {
    const std::string out = (fs::path(SCANTAG_TEST_TMP) / "sim_tool_bad").string();
    EXPECT_EQ(runTool("--out " + out + " --scans 9"), 2);
    EXPECT_EQ(runTool("--seed 3"), 2);
    EXPECT_EQ(runTool("--out " + out + " --layout round"), 2);
    EXPECT_EQ(runTool("--out " + out + " --formats xyz"), 2);
    EXPECT_EQ(runTool("--out /proc/scantag-sim-cannot-write --step-deg 5 --quiet"), 1);
}

// Tag positions are in scan 0's frame (the project's UCS), so markers land on a registered model.
TEST(SimOutputs, TagPositionsAreInScanZerosFrame) {
    const SceneSpec s = sceneOrDie(SceneOptions{});
    ASSERT_FALSE(s.scanners.empty());
    const Eigen::Isometry3d ucsFromRoom = s.scanners.front().worldFromScan.inverse();
    ASSERT_GT(ucsFromRoom.translation().norm(), 0.1); // else the test could not tell the frames apart
    const auto rows = lines(tagsCsv(s));
    ASSERT_EQ(rows.size(), s.tags.size() + 1);
    for (std::size_t i = 0; i < s.tags.size(); ++i) {
        const auto c = splitCsv(rows[i + 1]);
        const Eigen::Vector3d expected = ucsFromRoom * s.tags[i].position;
        EXPECT_NEAR(std::stod(c[13]), expected.x(), 6e-4) << rows[i + 1];
        EXPECT_NEAR(std::stod(c[14]), expected.y(), 6e-4) << rows[i + 1];
        EXPECT_NEAR(std::stod(c[15]), expected.z(), 6e-4) << rows[i + 1];
    }
}
