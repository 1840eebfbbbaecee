// The rig log readers on small hand-written logs whose points are worked out by hand, on malformed
// input, and under a deterministic mutation loop.
#include "core/io/RigLogIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace scantag;
using namespace scantag::io;

namespace {

constexpr double kPi = std::numbers::pi;

struct Captured {
    std::vector<std::string> warnings;
    TaskContext ctx;
    Captured() {
        ctx.log = [this](LogLevel level, std::string_view msg) {
            if (level == LogLevel::Warning) warnings.emplace_back(msg);
        };
    }
};

Eigen::Vector3d worldPoint(const Scan& s, std::size_t i) { return s.worldFromScan * s.cloud.pointD(i); }

const std::string kRotatingHeader =
    "# scantag-rig rotating-platform 1\n"
    "# rig_id=bench\n"
    "# units=m,rad,s\n"
    "# x_r_m=0.1\n"
    "# z_r_m=1.0\n"
    "# pot_variance_rad2=1\n"
    "# imu_variance_rad2=1\n"
    "# range_min_m=0.1\n"
    "# range_max_m=6\n"
    "# station=A,0,0,0,0\n"
    "# station=B,5,0,0,1.5707963267948966\n";

const std::string kTrolleyHeader =
    "# scantag-rig trolley 1\n"
    "# units=m,rad,s\n"
    "# scanner_z_m=0.5\n"
    "# mount_xyz_m=0.2,0,0.3\n"
    "# mount_rpy_rad=1.5707963267948966,0,1.5707963267948966\n"
    "# range_max_m=6\n";

} // namespace

TEST(RotatingPlatformLog, MapsBeamsByTheSeedEquations) {
    const std::string text = kRotatingHeader +
                             // theta2 = pi/2 from both sensors; beams at 0, pi/2, pi, 3pi/2
                             "scan,A,0.0,1.5707963267948966,1.5707963267948966,0,1.5707963267948966,2,0,3,7\n"
                             "scan,B,0.0,0,0,0,0,1\n"
                             "# a comment between rows\n"
                             "\n"
                             "scan,A,0.25,0,0,1.5707963267948966,1,1.5\n";
    Captured cap;
    auto r = parseRotatingPlatformBytes(text, "bench.csv", {}, cap.ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "rig-rotating-platform");
    ASSERT_EQ(r->scans.size(), 2u);
    const Scan& a = r->scans[0];
    const Scan& b = r->scans[1];
    EXPECT_EQ(a.name, "bench_A");
    EXPECT_EQ(b.name, "bench_B");
    EXPECT_TRUE(a.scannerOrigin.isApprox(Eigen::Vector3d(0.1, 0, 1.0)));
    // Ranges 0 and 7 (>= max 6) are no return.
    ASSERT_EQ(a.cloud.size(), 3u);
    // Rot(Y, pi/2) * [2, 0, 0] = [0, 0, -2]; + (0.1, 0, 1)
    EXPECT_NEAR((a.cloud.pointD(0) - Eigen::Vector3d(0.1, 0, -1.0)).norm(), 0, 1e-6);
    // theta1 = pi, r = 3: [-3, 0, 0] -> [0, 0, 3] -> (0.1, 0, 4)
    EXPECT_NEAR((a.cloud.pointD(1) - Eigen::Vector3d(0.1, 0, 4.0)).norm(), 0, 1e-6);
    // theta2 = 0, theta1 = pi/2, r = 1.5: (0.1, 1.5, 1)
    EXPECT_NEAR((a.cloud.pointD(2) - Eigen::Vector3d(0.1, 1.5, 1.0)).norm(), 0, 1e-6);
    // Station B: local (1.1, 0, 1), turned 90 deg about z and moved 5 m along x.
    ASSERT_EQ(b.cloud.size(), 1u);
    EXPECT_NEAR((worldPoint(b, 0) - Eigen::Vector3d(5, 1.1, 1.0)).norm(), 0, 1e-6);
    EXPECT_TRUE(cap.warnings.empty());
}

TEST(RotatingPlatformLog, FusesPotentiometerAndImuWithTheKalmanFilter) {
    // Header variances Q = R = 1: first row K = 0.5, so theta2 = 0.1 + 0.5 (0.3 - 0.1) = 0.2.
    // Second row: P_p = 1.5, K = 0.6, theta2 = 0.5 + 0.6 (0.0 - 0.5) = 0.2 as well.
    const std::string text = kRotatingHeader + "scan,A,0,0.1,0.3,0,0,1\nscan,A,1,0.5,0.0,0,0,2\n";
    auto r = parseRotatingPlatformBytes(text, "k.csv", {});
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 1u);
    EXPECT_EQ(r->scans[0].name, "k"); // one station with rows: named after the file
    const Cloud& c = r->scans[0].cloud;
    ASSERT_EQ(c.size(), 2u);
    EXPECT_NEAR((c.pointD(0) - Eigen::Vector3d(0.1 + std::cos(0.2), 0, 1.0 - std::sin(0.2))).norm(), 0, 1e-6);
    EXPECT_NEAR((c.pointD(1) - Eigen::Vector3d(0.1 + 2 * std::cos(0.2), 0, 1.0 - 2 * std::sin(0.2))).norm(), 0, 1e-6);

    // Ignoring the header and trusting the potentiometer alone (huge IMU variance) gives theta2 = pot.
    RotatingPlatformParams potOnly;
    potOnly.preferHeaderValues = false;
    potOnly.imuVarianceRad2 = 1e12;
    potOnly.rangeMaxM = 6;
    auto p = parseRotatingPlatformBytes(text, "k.csv", potOnly);
    ASSERT_TRUE(p.ok()) << p.error().describe();
    EXPECT_NEAR((p->scans[0].cloud.pointD(0) - Eigen::Vector3d(0.1 + std::cos(0.1), 0, 1.0 - std::sin(0.1))).norm(), 0, 1e-6);
}

TEST(RotatingPlatformLog, ParametersRoundTripThroughAParameterSet) {
    ParameterSet set = rotatingPlatformParameters();
    EXPECT_EQ(set.name(), "rig-rotating-platform");
    ASSERT_TRUE(set.assign("imu_variance_rad2=0.25").ok());
    ASSERT_TRUE(set.assign("prefer_header_values=false").ok());
    auto p = rotatingPlatformParamsFrom(set);
    ASSERT_TRUE(p.ok());
    EXPECT_DOUBLE_EQ(p->imuVarianceRad2, 0.25);
    EXPECT_FALSE(p->preferHeaderValues);
    EXPECT_DOUBLE_EQ(p->potVarianceRad2, RotatingPlatformParams{}.potVarianceRad2);
    ASSERT_TRUE(set.assign("range_min_m=7").ok());
    EXPECT_FALSE(rotatingPlatformParamsFrom(set).ok());
}

TEST(TrolleyLog, InterpolatesPosesAndAppliesTheMount) {
    // Mount rpy (pi/2, 0, pi/2) turns the beam plane into the trolley's y-z plane: beam theta1 = 0,
    // r = 2 is (0, 2, 0) in the trolley frame, plus the mount offset (0.2, 0, 0.3).
    const std::string text = kTrolleyHeader +
                             "pose,0,1,1,0\n"
                             "profile,1,0,0,2\n"      // between the poses: (2, 1) heading pi/4
                             "pose,2,3,1,1.5707963267948966\n"
                             "pose,4,3,1,3.0\n"
                             "pose,6,2,1,-3.0\n"
                             "profile,5,0,0,2\n"      // heading pi, the short way from 3.0 to -3.0
                             "profile,7,0,0,2\n"      // after the last pose: skipped
                             "profile,-1,0,0,2\n";    // before the first: skipped
    Captured cap;
    auto r = parseTrolleyBytes(text, "run.csv", cap.ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "rig-trolley");
    ASSERT_EQ(r->scans.size(), 1u);
    const Scan& s = r->scans[0];
    EXPECT_TRUE(s.worldFromScan.isApprox(Eigen::Isometry3d::Identity()));
    ASSERT_EQ(s.cloud.size(), 2u);
    const double h = std::sqrt(0.5);
    const Eigen::Vector3d expected0(2 + 0.2 * h - 2 * h, 1 + 0.2 * h + 2 * h, 0.8);
    EXPECT_NEAR((s.cloud.pointD(0) - expected0).norm(), 0, 1e-6);
    // Rot(z, pi) * (0.2, 2, 0.3) = (-0.2, -2, 0.3), + (2.5, 1, 0.5)
    EXPECT_NEAR((s.cloud.pointD(1) - Eigen::Vector3d(2.3, -1, 0.8)).norm(), 0, 1e-6);
    // The scanner origin is the profiler's position at the first profile.
    EXPECT_NEAR((s.scannerOrigin - Eigen::Vector3d(2 + 0.2 * h, 1 + 0.2 * h, 0.8)).norm(), 0, 1e-9);
    ASSERT_EQ(cap.warnings.size(), 1u);
    EXPECT_NE(cap.warnings[0].find("skipped 2 profiles outside"), std::string::npos) << cap.warnings[0];
    EXPECT_NE(cap.warnings[0].find("line 13"), std::string::npos) << cap.warnings[0];
}

TEST(RigLog, RecognisesTheFirstLine) {
    std::string kind;
    EXPECT_TRUE(looksLikeRigLog("# scantag-rig trolley 1\n# x=1", &kind));
    EXPECT_EQ(kind, "trolley");
    EXPECT_TRUE(looksLikeRigLog("# scantag-rig rotating-platform 2\r\n", &kind));
    EXPECT_EQ(kind, "rotating-platform");
    EXPECT_FALSE(looksLikeRigLog("# scantag-rig bicycle 1\n"));
    EXPECT_FALSE(looksLikeRigLog("ply\nformat ascii 1.0\n"));
    EXPECT_FALSE(looksLikeRigLog(""));
    EXPECT_FALSE(looksLikeRigLog("# scantag-rig trolley one\n"));
    auto r = parseRigLogBytes(kTrolleyHeader + "pose,0,0,0,0\npose,1,1,0,0\nprofile,0.5,0,0,1\n", "x.csv");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "rig-trolley");
    auto notRig = parseRigLogBytes("1 2 3\n", "x.csv");
    ASSERT_FALSE(notRig.ok());
    EXPECT_EQ(notRig.error().code, ErrorCode::UnsupportedFormat);
}

TEST(RigLog, ReadsFromFilesAndReportsMissingOnes) {
    const fs::path file = fs::path(SCANTAG_TEST_TMP) / "rig_reader_file.csv";
    {
        std::ofstream out(file, std::ios::binary);
        out << kRotatingHeader << "scan,A,0,0,0,0,0,1\n";
    }
    auto r = readRotatingPlatformLog(file, {});
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->scans[0].sourceFile, file);
    auto missing = readTrolleyLog(fs::path(SCANTAG_TEST_TMP) / "no_such_rig.csv");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
}

TEST(RigLogErrors, SkipsAFewMalformedRowsWithOneWarning) {
    const std::string text = kRotatingHeader +      // 11 header lines
                             "scan,A,0,0,0,0,0.1,1,1\n"
                             "scan,A,1,0,0,0,0.1,1,nan\n"  // line 13: NaN range
                             "scan,A,2,0,0,0,0.1,1,1\n"
                             "scan,Z,3,0,0,0,0.1,1,1\n"    // undeclared station
                             "scan,A,4,0,0,0,0.1,1,1\n"
                             "scan,A,5,0,0,0,0.1,1,1\n";
    Captured cap;
    auto r = parseRotatingPlatformBytes(text, "bad.csv", {}, cap.ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->scans[0].cloud.size(), 8u);
    // One warning for the skipped rows, one for station B, declared but without rows.
    ASSERT_EQ(cap.warnings.size(), 2u);
    EXPECT_NE(cap.warnings[0].find("skipped 2 malformed rows of 6, the first at line 13"), std::string::npos) << cap.warnings[0];
    EXPECT_NE(cap.warnings[1].find("line 11: station B has no scan rows"), std::string::npos) << cap.warnings[1];
}

TEST(RigLogErrors, MostlyMalformedRowsFailNamingTheFirstBadLine) {
    const std::string text = kTrolleyHeader +         // 6 header lines
                             "pose,0,0,0,0\n"
                             "pose,1,x,0,0\n"          // line 8
                             "pose,2,0,0\n"
                             "profile,0.5,0,0,1,inf\n"
                             "velocity,3,1\n";
    auto r = parseTrolleyBytes(text, "bad.csv");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("trolley log reader: bad.csv: line 8:"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("4 of 5 rows"), std::string::npos) << r.error().message;
}

TEST(RigLogErrors, TimeGoingBackwardsNamesTheLine) {
    auto poses = parseTrolleyBytes(kTrolleyHeader + "pose,0,0,0,0\npose,1,0,0,0\npose,1,0,0,0\nprofile,0.5,0,0,1\n", "t.csv");
    ASSERT_FALSE(poses.ok());
    EXPECT_EQ(poses.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(poses.error().message.find("line 9: pose time 1 s does not follow the pose on line 8"), std::string::npos)
        << poses.error().message;
    auto scans = parseRotatingPlatformBytes(kRotatingHeader + "scan,A,2,0,0,0,0,1\nscan,B,1,0,0,0,0,1\nscan,A,1.5,0,0,0,0,1\n",
                                            "t.csv", {});
    ASSERT_FALSE(scans.ok());
    EXPECT_NE(scans.error().message.find("line 14: station A: time 1.5 s does not follow line 12"), std::string::npos)
        << scans.error().message;
}

TEST(RigLogErrors, HeaderProblemsAreErrors) {
    struct Case {
        std::string text, needle;
        ErrorCode code;
    };
    const std::string body = "scan,A,0,0,0,0,0,1\n";
    const std::vector<Case> cases{
        {"", "file is empty", ErrorCode::MalformedFile},
        {"x,y\n", "line 1: expected '# scantag-rig rotating-platform 1'", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 2\n", "version 2", ErrorCode::UnsupportedFormat},
        {"# scantag-rig trolley 1\n", "is a 'trolley' rig log", ErrorCode::UnsupportedFormat},
        {"# scantag-rig rotating-platform 1\n# z_r_m=1\n# station=A,0,0,0,0\n" + body, "header lacks '# x_r_m=...'",
         ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=abc\n", "line 2: x_r_m: 'abc' is not a finite number", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# x_r_m=1\n", "line 3: header key 'x_r_m' repeats line 2", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n" + body, "declares no '# station", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n# station=A,0,0,0\n", "line 4: station: expected id",
         ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n# station=A,0,0,0,0\n# station=A,1,0,0,0\n",
         "line 5: station A is declared again", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n# units=mm,deg,s\n# station=A,0,0,0,0\n", "line 4: units",
         ErrorCode::UnsupportedFormat},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n# range_min_m=5\n# range_max_m=2\n# station=A,0,0,0,0\n" + body,
         "range interval", ErrorCode::MalformedFile},
        {"# scantag-rig rotating-platform 1\n# x_r_m=0\n# z_r_m=1\n# station=A,0,0,0,0\n", "no scan rows", ErrorCode::MalformedFile},
    };
    for (const Case& c : cases) {
        auto r = parseRotatingPlatformBytes(c.text, "h.csv", {});
        ASSERT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(r.error().code, c.code) << r.error().message;
        EXPECT_NE(r.error().message.find(c.needle), std::string::npos) << r.error().message;
        EXPECT_EQ(r.error().message.rfind("rotating-platform log reader: h.csv: ", 0), 0u) << r.error().message;
    }
    auto mount = parseTrolleyBytes("# scantag-rig trolley 1\n# scanner_z_m=0.5\n# mount_xyz_m=0,0\n# mount_rpy_rad=0,0,0\n", "m.csv");
    ASSERT_FALSE(mount.ok());
    EXPECT_NE(mount.error().message.find("line 3: mount_xyz_m: expected 3"), std::string::npos) << mount.error().message;
    auto noPoses = parseTrolleyBytes(kTrolleyHeader + "profile,1,0,0,1\n", "p.csv");
    ASSERT_FALSE(noPoses.ok());
    EXPECT_NE(noPoses.error().message.find("line 7: profile rows but no valid pose row"), std::string::npos) << noPoses.error().message;
}

TEST(RigLogErrors, CancelStopsTheRead) {
    std::string text = kRotatingHeader;
    for (int i = 0; i < 1000; ++i) text += "scan,A," + std::to_string(i) + ",0,0,0,0.1,1,2,3\n";
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    auto r = parseRotatingPlatformBytes(text, "c.csv", {}, ctx);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
}

// Byte flips, truncations, inserted separators and duplicated lines of two small logs: every outcome
// must be a value or an error, and every returned cloud valid.
TEST(RigLogFuzz, MutatedLogsNeverCrash) {
    const std::vector<std::string> seeds{
        kRotatingHeader + "scan,A,0,0.1,0.1,0,0.5,1,2,3\nscan,B,0,0,0,0,0.5,1,0,2\nscan,A,1,0.2,0.2,0,0.5,1,2,3\n",
        kTrolleyHeader + "pose,0,0,0,3.1\nprofile,0.5,0,0.3,1,2,0\npose,1,1,0,-3.1\nprofile,0.7,-1,0.3,2,2,5\n"};
    const std::string alphabet = ",#=\n\r-.e0123456789nai ";
    std::uint64_t state = 0x9e3779b97f4a7c15ULL;
    auto next = [&state] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    };
    int ok = 0;
    for (int iter = 0; iter < 4000; ++iter) {
        std::string text = seeds[std::size_t(iter) % seeds.size()];
        const int edits = 1 + int(next() % 6);
        for (int e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t pos = next() % text.size();
            switch (next() % 5) {
            case 0: text[pos] = alphabet[next() % alphabet.size()]; break;
            case 1: text.resize(pos); break;
            case 2: text.insert(pos, 1, alphabet[next() % alphabet.size()]); break;
            case 3: text.erase(pos, 1 + next() % 8); break;
            default: {
                const std::size_t eol = text.find('\n', pos);
                const std::size_t bol = text.rfind('\n', pos);
                const std::size_t b = bol == std::string::npos ? 0 : bol + 1;
                const std::size_t len = (eol == std::string::npos ? text.size() : eol + 1) - b;
                text.insert(b, text.substr(b, len));
            }
            }
        }
        auto r = parseRigLogBytes(text, "fuzz.csv");
        if (!r.ok()) {
            EXPECT_FALSE(r.error().message.empty());
            continue;
        }
        ++ok;
        for (const Scan& s : r->scans) {
            EXPECT_TRUE(s.cloud.validate("fuzz").ok());
            for (const auto& p : s.cloud.positions) ASSERT_TRUE(p.allFinite());
        }
    }
    // The loop must exercise the success path too, or it only proves the first line check.
    EXPECT_GT(ok, 400);
}

TEST(RigLog, DocumentedSamplesRead) {
    const fs::path samples = fs::path(SCANTAG_SOURCE_DIR) / "docs/formats/samples";
    Captured cap;
    auto rot = readRotatingPlatformLog(samples / "rig_rotating_sample.csv", {}, cap.ctx);
    ASSERT_TRUE(rot.ok()) << rot.error().describe();
    ASSERT_EQ(rot->scans.size(), 2u);
    EXPECT_EQ(rot->scans[0].cloud.size(), 22u); // 24 beams, two of them 0 (no return)
    EXPECT_EQ(rot->scans[1].cloud.size(), 22u); // one 0 and one 6.5 m beam beyond range_max_m = 6
    EXPECT_TRUE(rot->scans[1].worldFromScan.translation().isApprox(Eigen::Vector3d(-5, 0, 0)));
    auto trolley = readTrolleyLog(samples / "rig_trolley_sample.csv", cap.ctx);
    ASSERT_TRUE(trolley.ok()) << trolley.error().describe();
    EXPECT_EQ(trolley->scans[0].cloud.size(), 31u);
    EXPECT_TRUE(cap.warnings.empty());
}
