// Checkerboard target snapping on simulated 2x2 plates of known centre (core/sim/TargetPlate), its
// refusals, and the checkerboard kind wired through registerScans.
#include "test_registration_common.h"

#include "core/registration/Registration.h"
#include "core/registration/TargetFit.h"
#include "core/sim/TargetPlate.h"

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

namespace {
sim::PlateSpec plate(const Eigen::Vector3d& centre, double tiltDeg, double spinDeg, sim::PlatePattern pattern = sim::PlatePattern::Checkerboard) {
    sim::PlateSpec s;
    s.pattern = pattern;
    s.centre = centre;
    s.normal = Eigen::AngleAxisd(tiltDeg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) * (-centre.normalized());
    s.inPlaneRotationRad = spinDeg * std::numbers::pi / 180;
    return s;
}
} // namespace

TEST(CheckerSnap, FindsTheCrossingWithin3mmAt3mmRangeNoise) {
    std::mt19937_64 rng(4);
    double worst = 0, worstRms = 0;
    int fitted = 0;
    const std::vector<std::tuple<Eigen::Vector3d, double, double>> cases = {
        {{2.5, 1.0, 0.4}, 0, 0}, {{2.5, 1.0, 0.4}, 35, 20}, {{-1.5, 3.5, -0.2}, -30, 45}, {{4.0, -3.0, 1.0}, 20, 70}, {{1.2, 0.4, 0.8}, 45, 10}};
    for (const auto& [centre, tilt, spin] : cases) {
        const auto spec = plate(centre, tilt, spin);
        sim::PlateScanOptions so; // 0.1 deg, 3 mm range noise
        so.seed = std::uint64_t(fitted + 1);
        const Cloud c = sim::scanPlate(spec, so);
        ASSERT_GT(c.size(), 500u);
        for (int trial = 0; trial < 4; ++trial) {
            const Eigen::Vector3d click = centre + offset(rng, 0.02);
            auto fit = fitCheckerboardTarget(c, click, Eigen::Vector3d::Zero(), {}, "checker");
            ASSERT_TRUE(fit.ok()) << centre.transpose() << " tilt " << tilt << ": " << fit.error().message;
            worst = std::max(worst, (fit->centre - centre).norm());
            worstRms = std::max(worstRms, fit->rmsM);
            EXPECT_GT(std::abs(fit->normal.dot(spec.normal.normalized())), 0.998);
            EXPECT_GT(fit->normal.dot(-centre), 0); // towards the scanner
            EXPECT_NEAR(fit->shiftM, (fit->centre - click).norm(), 1e-12);
            ++fitted;
        }
    }
    std::cout << "checkerboard: worst centre error " << worst * 1000 << " mm over " << fitted << " fits, worst edge RMS "
              << worstRms * 1000 << " mm\n";
    EXPECT_LT(worst, 0.003);
}

TEST(CheckerSnap, RefusesWhatIsNotACheckerboardWithTheReason) {
    const Eigen::Vector3d centre(2.5, 1.0, 0.4);
    // A disc plate has bright and dark points but no 2x2 crossing.
    auto disc = fitCheckerboardTarget(sim::scanPlate(plate(centre, 20, 0, sim::PlatePattern::Disc), {}), centre,
                                      Eigen::Vector3d::Zero(), {}, "T4 in scan_01");
    ASSERT_FALSE(disc.ok());
    EXPECT_EQ(disc.error().code, ErrorCode::Degenerate);
    EXPECT_NE(disc.error().message.find("T4 in scan_01"), std::string::npos);
    EXPECT_NE(disc.error().message.find("checkerboard"), std::string::npos) << disc.error().message;
    // A plain plate (one albedo): Otsu still splits the incidence shading, but no crossing explains it.
    sim::PlateSpec plain = plate(centre, 30, 0);
    plain.brightAlbedo = plain.darkAlbedo;
    auto none = fitCheckerboardTarget(sim::scanPlate(plain, {}), centre, Eigen::Vector3d::Zero(), {}, "t");
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no 2x2 checkerboard"), std::string::npos) << none.error().message;
    // A click far from any plate.
    Cloud c = sim::scanPlate(plate(centre, 0, 0), {});
    auto air = fitCheckerboardTarget(c, centre + Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), {}, "t");
    ASSERT_FALSE(air.ok());
    EXPECT_NE(air.error().message.find("too few points"), std::string::npos) << air.error().message;
    // The disc fit refuses a checkerboard too (its edge is no circle of the disc radius).
    EXPECT_FALSE(fitDiscTarget(c, centre, Eigen::Vector3d::Zero(), {}, "t").ok());
    c.intensity.clear();
    EXPECT_EQ(fitCheckerboardTarget(c, centre, Eigen::Vector3d::Zero(), {}, "t").error().code, ErrorCode::InvalidArgument);
}

TEST(CheckerSnap, RegisterScansSnapsCheckerboardPicks) {
    // Five plates on the walls of a 8 x 6 m room, two scanner set-ups; each scan is the union of the
    // plates it sees, in its own frame. Picks are 2 cm off.
    const std::vector<Eigen::Vector3d> world = {{4, 0.05, 1.2}, {7.95, 2, 1.6}, {4.5, 5.95, 0.8}, {0.05, 3, 1.9}, {6, 0.05, 0.5}};
    const std::vector<Eigen::Vector3d> facing = {{0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<Eigen::Isometry3d> truth(2, Eigen::Isometry3d::Identity());
    truth[0].translation() = Eigen::Vector3d(3, 3, 1.3);
    truth[1].linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    truth[1].translation() = Eigen::Vector3d(5.5, 2.5, 1.4);
    std::vector<Scan> scans(2);
    std::vector<Pick> picks;
    std::mt19937_64 rng(8);
    for (std::size_t k = 0; k < 2; ++k) {
        scans[k].name = "scan_0" + std::to_string(k);
        for (std::size_t t = 0; t < world.size(); ++t) {
            sim::PlateSpec s;
            s.centre = truth[k].inverse() * world[t];
            s.normal = truth[k].linear().transpose() * facing[t];
            s.inPlaneRotationRad = 0.3 * double(t);
            sim::PlateScanOptions so;
            so.seed = 10 * k + t;
            const Cloud c = sim::scanPlate(s, so);
            scans[k].cloud.positions.insert(scans[k].cloud.positions.end(), c.positions.begin(), c.positions.end());
            scans[k].cloud.intensity.insert(scans[k].cloud.intensity.end(), c.intensity.begin(), c.intensity.end());
            picks.push_back({"T" + std::to_string(t + 1), scans[k].name, s.centre + offset(rng, 0.02)});
        }
    }
    RegistrationOptions o;
    o.targetKind = TargetKind::Checkerboard;
    auto res = registerScans(scans, picks, o);
    ASSERT_TRUE(res.ok()) << res.error().message;
    for (const auto& p : res->picks) {
        EXPECT_TRUE(p.refusal.empty()) << p.refusal;
        ASSERT_TRUE(p.fit.has_value());
        EXPECT_GT(p.fit->normal.norm(), 0.5); // a plate fit, not a sphere's
    }
    ASSERT_TRUE(res->scans[1].registered);
    const Eigen::Isometry3d rel = truth[0].inverse() * truth[1];
    EXPECT_LT((res->scans[1].worldFromScan.translation() - rel.translation()).norm(), 0.005);
    EXPECT_LT(deg(angleRad(res->scans[1].worldFromScan, rel)), 0.05);
    EXPECT_LT(res->rmsM, 0.003);
    // The same picks snapped as discs are refused: the kind really selects the fit.
    o.targetKind = TargetKind::Disc;
    auto discs = registerScans(scans, picks, o);
    if (discs.ok())
        for (const auto& p : discs->picks) EXPECT_FALSE(p.refusal.empty());
    else
        EXPECT_NE(discs.error().message.find("scan_00"), std::string::npos) << discs.error().message;
}
