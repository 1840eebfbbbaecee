// scantag-cli register / run --picks through the binary, on a room written by scantag-sim: poses
// against the ground truth, the report files, outlier flags by name, collinear picks, grid-cell picks.
#include "RunProcess.h"

#include "core/geometry/Scan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <unistd.h>

using scantag::testing::runProcess;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const std::string kSim = std::string(SCANTAG_BIN_DIR) + "/scantag-sim";
const fs::path kDir = fs::path(SCANTAG_TEST_TMP) / "cli_register";

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Eigen::Isometry3d poseOf(const json& m) {
    std::array<double, 16> a{};
    for (std::size_t k = 0; k < 16; ++k) a[k] = m[k].get<double>();
    return scantag::fromRowMajor(a, "json").value();
}

class CliRegister : public ::testing::Test {
protected:
    // One simulated room for the suite: 3 scans at 0.2 deg, 3 mm range noise, picks 8 mm per axis
    // off the centre (clicks up to about 2 cm off).
    // CTest runs each test in its own process, possibly in parallel: the room is simulated once into
    // a private folder and renamed into place; whoever loses the race uses the winner's.
    static void SetUpTestSuite() {
        if (!fs::exists(kDir / "ground_truth.json")) {
            const fs::path mine = kDir.string() + ".tmp" + std::to_string(::getpid());
            fs::remove_all(mine);
            auto s = runProcess(kSim, {"--out", mine.string(), "--seed", "11", "--scans", "3", "--step-deg", "0.2", "--noise-mm",
                                       "3", "--pick-noise-mm", "8", "--formats", "ply", "--quiet"});
            ASSERT_EQ(s.exitCode, 0) << s.err;
            std::error_code ec;
            fs::rename(mine, kDir, ec);
            if (ec) fs::remove_all(mine);
        }
        truth = json::parse(readText(kDir / "ground_truth.json"));
    }
    static std::vector<std::string> scans() {
        return {(kDir / "scan_00.ply").string(), (kDir / "scan_01.ply").string(), (kDir / "scan_02.ply").string()};
    }
    static Eigen::Isometry3d truePose(std::size_t k) {
        return poseOf(truth["scans"][0]["world_from_scan"]).inverse() * poseOf(truth["scans"][k]["world_from_scan"]);
    }
    static scantag::testing::ProcessResult run(std::vector<std::string> args) {
        std::vector<std::string> a = {"register"};
        for (const auto& s : scans()) a.push_back(s);
        a.insert(a.end(), args.begin(), args.end());
        return runProcess(kCli, a);
    }
    static inline json truth;
};
} // namespace

TEST_F(CliRegister, RecoversThePosesAndWritesTheReport) {
    const auto out = kDir / "poses.json", report = kDir / "report";
    auto r = run({"--picks", (kDir / "picks.csv").string(), "--out", out.string(), "--report", report.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(readText(out));
    EXPECT_EQ(j["schema"], "scantag.poses/1");
    EXPECT_TRUE(j["adjusted"].get<bool>());
    EXPECT_LT(j["rms_m"].get<double>(), 0.003); // snapped centres
    for (std::size_t k = 1; k < 3; ++k) {
        const auto& s = j["scans"][k];
        ASSERT_TRUE(s["registered"].get<bool>());
        const auto pose = poseOf(s["world_from_scan"]);
        const auto t = truePose(k);
        EXPECT_LT((pose.translation() - t.translation()).norm(), 0.005) << k;
        EXPECT_LT(Eigen::AngleAxisd(pose.linear().transpose() * t.linear()).angle() * 180 / std::numbers::pi, 0.05) << k;
        EXPECT_GT(s["sigma"]["translation_m"][0].get<double>(), 0.0);
    }
    EXPECT_TRUE(j["flagged"].empty()) << j["flagged"].dump();
    for (const char* f : {"report.html", "topview.png", "picks.csv", "residuals.csv"}) EXPECT_TRUE(fs::exists(report / f)) << f;
    const std::string png = readText(report / "topview.png");
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    const std::string html = readText(report / "report.html");
    EXPECT_NE(html.find("<h2>Residuals</h2>"), std::string::npos);
    EXPECT_NE(html.find("scan_02"), std::string::npos);
    const std::string res = readText(report / "residuals.csv");
    EXPECT_EQ(res.substr(0, res.find('\n')), "scan,target,dx_m,dy_m,dz_m,d_m,loo_m,flagged,excluded");
    EXPECT_NE(readText(report / "picks.csv").find(",snapped\n"), std::string::npos);
}

// In this room all five targets are seen by every scan, so a plain mean of the other scans' world
// positions would carry the swapped labels into every other observation's leave-one-out value (the
// flags then landed on T2@scan_00, T4@scan_01, ...); the robust per-scan re-solves must not.
TEST_F(CliRegister, ASwappedPairIsFlaggedByNameAndCanBeExcluded) {
    // Swap T1 and T2 in scan_02.
    std::istringstream in(readText(kDir / "picks.csv"));
    std::string line, text;
    while (std::getline(in, line)) {
        if (line.rfind("T1,scan_02,", 0) == 0) line = "T2" + line.substr(2);
        else if (line.rfind("T2,scan_02,", 0) == 0) line = "T1" + line.substr(2);
        text += line + "\n";
    }
    const auto swapped = kDir / "swapped.csv";
    std::ofstream(swapped) << text;
    auto r = run({"--picks", swapped.string(), "--out", (kDir / "swapped.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("target T1 in scan_02"), std::string::npos) << r.err;
    json j = json::parse(readText(kDir / "swapped.json"));
    std::set<std::string> flagged;
    for (const auto& f : j["flagged"]) flagged.insert(f["target"].get<std::string>() + "@" + f["scan"].get<std::string>());
    EXPECT_EQ(flagged, (std::set<std::string>{"T1@scan_02", "T2@scan_02"}));

    r = run({"--picks", swapped.string(), "--out", (kDir / "swapped.json").string(), "--exclude-flagged"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = json::parse(readText(kDir / "swapped.json"));
    const auto pose = poseOf(j["scans"][2]["world_from_scan"]);
    EXPECT_LT((pose.translation() - truePose(2).translation()).norm(), 0.005);
    int rejected = 0;
    for (const auto& t : j["targets"]) rejected += t["rejected"].get<bool>();
    EXPECT_EQ(rejected, 2);
}

TEST_F(CliRegister, CollinearPicksFailWithTheReason) {
    // The issue's operator form: scan index, target, clicked x y z (here raw, no snapping).
    const auto picks = kDir / "line.csv";
    std::ofstream(picks) << "scan,target,x,y,z\n0,A,1,0,0\n0,B,2,0,0\n0,C,3,0,0.001\n1,A,1,1,0\n1,B,2,1,0\n1,C,3,1,0.001\n";
    auto r = runProcess(kCli, {"register", scans()[0], scans()[1], "--picks", picks.string(), "--no-snap", "--out",
                               (kDir / "line.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("collinear"), std::string::npos) << r.err;
    const json j = json::parse(readText(kDir / "line.json"));
    EXPECT_FALSE(j["scans"][1]["registered"].get<bool>());
    EXPECT_FALSE(j["scans"][1].contains("world_from_scan"));
}

TEST_F(CliRegister, GridCellPicksSnapLikeClicks) {
    // A cell per target from the true direction, by the simulator's grid convention (row 0 looks up).
    const double step = 0.2, elevMax = 90;
    std::ostringstream csv;
    csv << "scan,target,row,col\n";
    for (std::size_t k = 0; k < 3; ++k) {
        const auto world = poseOf(truth["scans"][k]["world_from_scan"]);
        for (const auto& t : truth["targets"]) {
            const std::string id = t["id"];
            if (id == "T5") continue; // not seen from every scanner
            const Eigen::Vector3d c(t["centre"][0].get<double>(), t["centre"][1].get<double>(), t["centre"][2].get<double>());
            const Eigen::Vector3d l = world.inverse() * c;
            double az = std::atan2(l.y(), l.x()) * 180 / std::numbers::pi;
            if (az < 0) az += 360;
            const double el = std::atan2(l.z(), std::hypot(l.x(), l.y())) * 180 / std::numbers::pi;
            csv << k << ',' << id << ',' << int((elevMax - el) / step) << ',' << int(az / step) << '\n';
        }
    }
    const auto picks = kDir / "cells.csv";
    std::ofstream(picks) << csv.str();
    auto r = run({"--picks", picks.string(), "--out", (kDir / "cells.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(readText(kDir / "cells.json"));
    for (std::size_t k = 1; k < 3; ++k) {
        const auto pose = poseOf(j["scans"][k]["world_from_scan"]);
        EXPECT_LT((pose.translation() - truePose(k).translation()).norm(), 0.005) << k;
    }
    // A cell outside the grid is an input error naming the scan.
    std::ofstream(picks) << "scan,target,row,col\n0,T1,99999,1\n";
    r = run({"--picks", picks.string(), "--out", (kDir / "cells.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("outside the"), std::string::npos) << r.err;
}

TEST_F(CliRegister, RunKeepsPosesUncertaintyAndIcpInModelJson) {
    std::vector<std::string> a = {"run"};
    for (const auto& s : scans()) a.push_back(s);
    const auto out = kDir / "run";
    for (std::string x : std::vector<std::string>{"--picks", (kDir / "picks.csv").string(), "--icp", "--param",
                                                  "icp.max_iterations=20", "--out", out.string()})
        a.push_back(x);
    auto r = runProcess(kCli, a);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(readText(out / "model.json"));
    const json& reg = j["registration"];
    EXPECT_EQ(reg["method"], "network");
    ASSERT_EQ(reg["scans"].size(), 3u);
    for (std::size_t k = 1; k < 3; ++k) {
        EXPECT_GT(reg["scans"][k]["sigma_translation_m"].get<double>(), 0.0);
        ASSERT_TRUE(reg["scans"][k].contains("icp")) << reg["scans"][k].dump();
        EXPECT_GT(reg["scans"][k]["icp"]["fitness"].get<double>(), 0.2);
        const auto pose = poseOf(j["scans"][k]["world_from_scan"]);
        EXPECT_LT((pose.translation() - truePose(k).translation()).norm(), 0.005) << k;
    }
    // A bad parameter is an error naming it.
    a.push_back("--param");
    a.push_back("icp.voxel_m=-1");
    r = runProcess(kCli, a);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("voxel_m"), std::string::npos) << r.err;
}

TEST_F(CliRegister, TargetKindIsCheckedAndSphereIsTheDefault) {
    // An unknown kind is refused before anything is read, naming the option.
    auto bad = run({"--picks", (kDir / "picks.csv").string(), "--out", (kDir / "kind.json").string(), "--target", "triangle"});
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("--target"), std::string::npos) << bad.err;
    // Saying "sphere" gives exactly the default run's poses.
    auto named = run({"--picks", (kDir / "picks.csv").string(), "--out", (kDir / "kind_sphere.json").string(), "--target", "sphere"});
    ASSERT_EQ(named.exitCode, 0) << named.err;
    auto plain = run({"--picks", (kDir / "picks.csv").string(), "--out", (kDir / "kind_default.json").string()});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const json a = json::parse(readText(kDir / "kind_sphere.json")), b = json::parse(readText(kDir / "kind_default.json"));
    // The same solve, but not always the same last bits: Eigen's vectorised sums start where the
    // heap put the arrays, and two processes with different arguments lay out the heap differently
    // (seen as 1e-17 differences in sigma after an unrelated change). So: equal to 1e-12.
    ASSERT_EQ(a["scans"].size(), b["scans"].size());
    for (std::size_t k = 0; k < a["scans"].size(); ++k) {
        const auto &sa = a["scans"][k], &sb = b["scans"][k];
        EXPECT_EQ(sa["name"], sb["name"]);
        EXPECT_EQ(sa["registered"], sb["registered"]);
        for (std::size_t i = 0; i < 16; ++i)
            EXPECT_NEAR(sa["world_from_scan"][i].get<double>(), sb["world_from_scan"][i].get<double>(), 1e-12) << k << " " << i;
        for (const char* part : {"rotation_deg", "translation_m"})
            for (std::size_t i = 0; i < 3; ++i)
                EXPECT_NEAR(sa["sigma"][part][i].get<double>(), sb["sigma"][part][i].get<double>(), 1e-12) << k << " " << part;
    }
    EXPECT_NEAR(a["rms_m"].get<double>(), b["rms_m"].get<double>(), 1e-12);
}

// --propose takes the sphere radius from --target-radius as the fits do (issue 16: the proposals
// were made with the built-in radius whatever the flag said). The room's spheres are found at
// their own radius; at twice it, nothing is proposed where they are.
TEST_F(CliRegister, ProposeTakesTheTargetRadius) {
    auto propose = [](std::vector<std::string> extra) {
        std::vector<std::string> a = {"register", scans()[0], "--propose"};
        a.insert(a.end(), extra.begin(), extra.end());
        auto r = runProcess(kCli, a);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::vector<Eigen::Vector3d> centres;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind("proposal,", 0) != 0) continue;
            std::istringstream f(line.substr(9));
            std::string scan, x, y, z;
            std::getline(f, scan, ',');
            std::getline(f, x, ',');
            std::getline(f, y, ',');
            std::getline(f, z, ',');
            centres.emplace_back(std::stod(x), std::stod(y), std::stod(z));
        }
        return centres;
    };
    const auto atRadius = propose({});
    ASSERT_GE(atRadius.size(), 3u);
    const auto atTwice = propose({"--target-radius", "0.145"});
    for (const auto& p : atTwice)
        for (const auto& q : atRadius) EXPECT_GT((p - q).norm(), 0.03) << p.transpose() << " near " << q.transpose();
}
