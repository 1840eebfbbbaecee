// ICP refinement on simulated scans with known poses, and the pipeline's ICP warning.
#include "test_registration_common.h"

#include "core/registration/Icp.h"
#include "core/registration/Registration.h"

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

namespace {
Eigen::Isometry3d perturbed(const Eigen::Isometry3d& p, double tM, double rotDeg) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.linear() = Eigen::AngleAxisd(rotDeg * std::numbers::pi / 180, Eigen::Vector3d(0.3, -0.5, 1).normalized()).toRotationMatrix();
    d.translation() = Eigen::Vector3d(1, 2, -0.5).normalized() * tM;
    return d * p;
}
} // namespace

TEST(Icp, ConvergesOnTheTruePoseFromAPerturbedStart) {
    const Room& r = room(11, 3);
    const auto truth = truePose(r.scene, 1);
    const auto start = perturbed(truth, 0.03, 0.5);
    IcpOptions o;
    o.voxelM = 0.02;
    o.maxCorrespondenceM = 0.1;
    auto res = refineScan(r.scans[1], start, {{&r.scans[0], Eigen::Isometry3d::Identity()}}, o);
    ASSERT_TRUE(res.ok()) << res.error().message;
    const double tErr = (res->worldFromSource.translation() - truth.translation()).norm();
    const double rErr = deg(angleRad(res->worldFromSource, truth));
    std::cout << "ICP from 30 mm / 0.5 deg off: error " << tErr * 1000 << " mm / " << rErr * 1000 << " mdeg, fitness "
              << res->fitness << ", inlier RMSE " << res->inlierRmseM * 1000 << " mm, " << res->iterations << " iterations\n";
    // Measured 0.30 mm / 5.1 mdeg here (bench_icp, 1 cm sample on a larger pair: 0.23 mm / 4.9 mdeg).
    EXPECT_LT(tErr, 0.0008);
    EXPECT_LT(rErr, 0.015);
    EXPECT_GT(res->fitness, 0.3);
    EXPECT_LT(res->fitness, 1.0);
    // Point-to-point distances between 2 cm voxel clouds are about the spacing; point-to-plane ones
    // are at the range-noise level.
    EXPECT_LT(res->inlierRmseM, o.voxelM);
    EXPECT_LT(res->planeRmseM, 0.006);
    EXPECT_NEAR(res->shiftM, (start.translation() - res->worldFromSource.translation()).norm(), 1e-9);
    EXPECT_GT(deg(res->rotationRad), 0.3);
}

TEST(Icp, RefusesAFlatOverlap) {
    // A single plane cannot fix the in-plane motion.
    IcpCloud a, b;
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 60; ++j) {
            a.points.emplace_back(i * 0.02f, j * 0.02f, 0.f);
            b.points.emplace_back(i * 0.02f + 0.005f, j * 0.02f, 0.f);
        }
    b.viewpoint = Eigen::Vector3d(0, 0, 2);
    auto r = icpPointToPlane(a, Eigen::Isometry3d::Identity(), b, {});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Degenerate);
    EXPECT_NE(r.error().message.find("six degrees"), std::string::npos) << r.error().message;
}

TEST(Registration, EndToEndFromRoughClicksWithIcp) {
    // The set-up: 3 scans, 5 targets, 3 mm range noise, clicks up to 2 cm off the centre.
    const Room& r = room(11, 3);
    std::mt19937_64 rng(21);
    std::vector<Pick> picks;
    for (std::size_t t = 0; t < r.scene.targets.size(); ++t)
        for (std::size_t k = 0; k < r.scans.size(); ++k)
            if (sim::targetVisible(r.scene, t, k))
                picks.push_back({r.scene.targets[t].id, r.scans[k].name,
                                 trueLocalCentre(r.scene, t, k) + offset(rng, std::uniform_real_distribution<>(0.005, 0.02)(rng))});
    RegistrationOptions o;
    o.icp = true;
    auto res = registerScans(r.scans, picks, o);
    ASSERT_TRUE(res.ok()) << res.error().message;
    EXPECT_TRUE(res->adjusted);
    EXPECT_LT(res->rmsM, 0.003); // after snapping
    for (const auto& p : res->picks) EXPECT_TRUE(p.refusal.empty()) << p.refusal;
    for (std::size_t k = 1; k < r.scans.size(); ++k) {
        const auto& s = res->scans[k];
        ASSERT_TRUE(s.registered);
        const auto truth = truePose(r.scene, k);
        const double tT = (s.targetPose.translation() - truth.translation()).norm();
        const double tR = deg(angleRad(s.targetPose, truth));
        const double iT = (s.worldFromScan.translation() - truth.translation()).norm();
        const double iR = deg(angleRad(s.worldFromScan, truth));
        std::cout << s.name << ": targets " << tT * 1000 << " mm / " << tR * 1000 << " mdeg (sigma "
                  << s.sigma.translationNormM() * 1000 << " mm / " << deg(s.sigma.rotationNormRad()) * 1000
                  << " mdeg); ICP " << iT * 1000 << " mm / " << iR * 1000 << " mdeg\n";
        // Measured: targets <= 0.48 mm / 15.6 mdeg, ICP <= 0.39 mm / 9.8 mdeg.
        EXPECT_LT(tT, 0.0015);
        EXPECT_LT(tR, 0.04);
        EXPECT_LT(iT, 0.0012);
        EXPECT_LT(iR, 0.03);
        ASSERT_TRUE(s.icp.has_value()) << s.icpNote;
        EXPECT_GT(s.icp->fitness, 0.2);
        ASSERT_TRUE(s.sigma.known);
    }
}
