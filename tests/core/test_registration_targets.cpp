// Target snapping (spheres on the simulated room, a synthetic disc plate) and sphere proposals.
#include "test_registration_common.h"

#include "core/registration/SphereProposals.h"
#include "core/registration/TargetFit.h"

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

TEST(SphereSnap, ClicksUpTo2cmOffSnapToTheTrueCentre) {
    const Room& r = room(11, 3);
    std::mt19937_64 rng(5);
    std::size_t fitted = 0;
    double worstErr = 0, worstRms = 0;
    for (std::size_t k = 0; k < r.scans.size(); ++k)
        for (std::size_t t = 0; t < r.scene.targets.size(); ++t) {
            if (!sim::targetVisible(r.scene, t, k)) continue;
            const Eigen::Vector3d truth = trueLocalCentre(r.scene, t, k);
            const Eigen::Vector3d click = truth + offset(rng, 0.02);
            auto fit = fitSphereTarget(r.scans[k].cloud, click, r.scans[k].scannerOrigin, {}, "t");
            ASSERT_TRUE(fit.ok()) << r.scene.targets[t].id << " in scan " << k << ": " << fit.error().message;
            worstErr = std::max(worstErr, (fit->centre - truth).norm());
            worstRms = std::max(worstRms, fit->rmsM);
            EXPECT_GE(fit->pointsUsed, 25u);
            EXPECT_NEAR(fit->shiftM, (fit->centre - click).norm(), 1e-12);
            ++fitted;
        }
    EXPECT_GE(fitted, 12u); // T1..T4 are visible from all three scanners
    // 3 mm range noise: the fitted centre within 3 mm, the fit RMS at the noise level.
    EXPECT_LT(worstErr, 0.003);
    EXPECT_LT(worstRms, 0.0038);
    EXPECT_GT(worstRms, 0.002); // the noise is really there
}

TEST(SphereSnap, AClickOnTheFrontSurfaceSnapsToo) {
    const Room& r = room(11, 3);
    const auto& cloud = r.scans[1].cloud;
    const Eigen::Vector3d truth = trueLocalCentre(r.scene, 0, 1);
    // The cloud point nearest to the front pole (what a click on the screen hits).
    const Eigen::Vector3d pole = truth - 0.0725 * (truth - r.scans[1].scannerOrigin).normalized();
    std::size_t best = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if ((cloud.pointD(i) - pole).squaredNorm() < (cloud.pointD(best) - pole).squaredNorm()) best = i;
    auto fit = fitSphereTarget(cloud, cloud.pointD(best), r.scans[1].scannerOrigin, {}, "t");
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_LT((fit->centre - truth).norm(), 0.003);
    EXPECT_NEAR(fit->shiftM, 0.0725, 0.01);
}

TEST(SphereSnap, RefusesClearlyWrongFitsWithTheReason) {
    const Room& r = room(11, 3);
    const auto& scan = r.scans[0];
    // In the air: the scanner position itself has no points near it.
    auto air = fitSphereTarget(scan.cloud, scan.scannerOrigin + Eigen::Vector3d(0, 0, 0.3), scan.scannerOrigin, {}, "T9 in scan_00");
    ASSERT_FALSE(air.ok());
    EXPECT_EQ(air.error().code, ErrorCode::Degenerate);
    EXPECT_NE(air.error().message.find("too few points"), std::string::npos) << air.error().message;
    EXPECT_NE(air.error().message.find("T9 in scan_00"), std::string::npos);

    // On a bare wall, 1.5 m above the floor, far from any target.
    const auto& w = r.scene.walls.front();
    Eigen::Vector3d onWall((w.start + w.end).x() / 2, (w.start + w.end).y() / 2, 1.5);
    bool nearTarget = false;
    for (const auto& t : r.scene.targets) nearTarget = nearTarget || (t.centre - onWall).norm() < 0.5;
    if (!nearTarget) {
        const Eigen::Vector3d local = r.scene.scanners[0].worldFromScan.inverse() * onWall;
        auto wall = fitSphereTarget(scan.cloud, local, scan.scannerOrigin, {}, "t");
        EXPECT_FALSE(wall.ok()) << "a plane was taken for a sphere at " << wall->centre.transpose();
    }

    // A flat wall patch 3 m away (3 mm range noise, 2 mm spacing): a sphere tangent to it can fit
    // inside the noise band (seen in the L sample room), but it is a plane, so it is refused.
    Cloud flat;
    {
        std::mt19937_64 frng(5);
        std::normal_distribution<double> fnoise(0, 0.003);
        for (int a = -60; a <= 60; ++a)
            for (int b = -60; b <= 60; ++b)
                flat.positions.push_back(Eigen::Vector3f(float(3.0 + fnoise(frng)), float(a * 0.002), float(b * 0.002)));
    }
    auto plane = fitSphereTarget(flat, Eigen::Vector3d(3, 0.01, 0), Eigen::Vector3d::Zero(), {}, "T7 in scan_00");
    ASSERT_FALSE(plane.ok()) << "a plane was taken for a sphere at " << plane->centre.transpose();
    EXPECT_EQ(plane.error().code, ErrorCode::Degenerate);
    EXPECT_NE(plane.error().message.find("planar"), std::string::npos) << plane.error().message;

    // A concave bowl (the scanner looks into a hemisphere of the target radius): the only sphere
    // that fits has its centre on the scanner's side.
    Cloud bowl;
    const Eigen::Vector3d c(3, 0, 0);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0, 0.001);
    for (int a = 0; a < 40; ++a)
        for (int b = 0; b < 40; ++b) {
            const double th = (a + 0.5) / 40 * std::numbers::pi / 2.5, ph = b / 40.0 * 2 * std::numbers::pi;
            const Eigen::Vector3d dir(std::cos(th), std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph));
            bowl.positions.push_back((c + (0.0725 + noise(rng)) * dir).cast<float>());
        }
    auto concave = fitSphereTarget(bowl, c + Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d::Zero(), {}, "t");
    ASSERT_FALSE(concave.ok()) << concave->centre.transpose();
    EXPECT_EQ(concave.error().code, ErrorCode::Degenerate);

    // RMS too high: the same sphere with 15 mm noise.
    Cloud rough;
    std::normal_distribution<double> big(0, 0.015);
    for (int a = 0; a < 40; ++a)
        for (int b = 0; b < 40; ++b) {
            const double th = (a + 0.5) / 40 * std::numbers::pi / 2.2, ph = b / 40.0 * 2 * std::numbers::pi;
            const Eigen::Vector3d dir(-std::cos(th), std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph));
            rough.positions.push_back((c + (0.0725 + big(rng)) * dir).cast<float>());
        }
    SphereFitOptions tight;
    tight.maxRmsM = 0.004;
    tight.tukeyM = 0.05;
    auto noisy = fitSphereTarget(rough, c, Eigen::Vector3d::Zero(), tight, "t");
    ASSERT_FALSE(noisy.ok());
    EXPECT_NE(noisy.error().message.find("RMS"), std::string::npos) << noisy.error().message;
}

namespace {
// A square plate (30 cm) with a bright disc, seen by a scanner at the origin on a 0.1 deg grid, range
// noise 2 mm; the plate is tilted 35 degrees away from facing the scanner.
Cloud discPlate(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double discR) {
    Cloud c;
    const Eigen::Vector3d n = normal.normalized(), e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::mt19937_64 rng(9);
    std::normal_distribution<double> noise(0, 0.002);
    const double step = 0.1 * std::numbers::pi / 180;
    const Eigen::Vector3d dir0 = centre.normalized();
    const double az0 = std::atan2(dir0.y(), dir0.x()), el0 = std::asin(dir0.z());
    for (int i = -60; i <= 60; ++i)
        for (int j = -60; j <= 60; ++j) {
            const double az = az0 + i * step, el = el0 + j * step;
            const Eigen::Vector3d ray(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
            const double t = n.dot(centre) / n.dot(ray);
            const Eigen::Vector3d p = t * ray;
            const Eigen::Vector3d q = p - centre;
            if (std::abs(q.dot(e1)) > 0.15 || std::abs(q.dot(e2)) > 0.15) continue;
            c.positions.push_back(((t + noise(rng)) * ray).cast<float>());
            c.intensity.push_back(q.norm() < discR ? 0.85f : 0.12f);
        }
    return c;
}
} // namespace

TEST(DiscSnap, FindsTheDiscCentreOnATiltedPlate) {
    const Eigen::Vector3d centre(2.5, 1.0, 0.4);
    const Eigen::Vector3d facing = -centre.normalized();
    const Eigen::Vector3d normal = Eigen::AngleAxisd(35 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) * facing;
    const Cloud plate = discPlate(centre, normal, 0.06);
    ASSERT_GT(plate.size(), 2000u);
    std::mt19937_64 rng(2);
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::Vector3d click = centre + offset(rng, 0.03);
        auto fit = fitDiscTarget(plate, click, Eigen::Vector3d::Zero(), {}, "disc");
        ASSERT_TRUE(fit.ok()) << fit.error().message;
        EXPECT_LT((fit->centre - centre).norm(), 0.003) << fit->centre.transpose();
        EXPECT_GT(std::abs(fit->normal.dot(normal.normalized())), 0.999);
        EXPECT_GT(fit->normal.dot(-centre), 0); // towards the scanner
    }
    // A disc of another size is refused, naming the radius found.
    DiscFitOptions wrong;
    wrong.discRadiusM = 0.10;
    auto r = fitDiscTarget(plate, centre, Eigen::Vector3d::Zero(), wrong, "disc");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("edge circle has radius"), std::string::npos) << r.error().message;
    // Without intensity there is no disc to find.
    Cloud bare = plate;
    bare.intensity.clear();
    EXPECT_EQ(fitDiscTarget(bare, centre, Eigen::Vector3d::Zero(), {}, "disc").error().code, ErrorCode::InvalidArgument);
}

TEST(SphereProposals, FindTheSimulatedSpheresAndLittleElse) {
    const Room& r = room(11, 3);
    std::size_t visible = 0, found = 0, proposals = 0, falseOnes = 0;
    for (std::size_t k = 0; k < r.scans.size(); ++k) {
        auto props = proposeSphereTargets(r.scans[k], {});
        ASSERT_TRUE(props.ok()) << props.error().message;
        std::vector<bool> matched(props->size(), false);
        for (std::size_t t = 0; t < r.scene.targets.size(); ++t) {
            if (!sim::targetVisible(r.scene, t, k)) continue;
            ++visible;
            const Eigen::Vector3d truth = trueLocalCentre(r.scene, t, k);
            for (std::size_t p = 0; p < props->size(); ++p)
                if (((*props)[p].centre - truth).norm() < 0.01) {
                    matched[p] = true;
                    ++found;
                    break;
                }
        }
        proposals += props->size();
        for (std::size_t p = 0; p < props->size(); ++p) {
            if (matched[p]) continue;
            ++falseOnes;
            if (falseOnes <= 12) {
                const auto& q = (*props)[p];
                std::cout << "  false candidate in scan " << k << " at world " << (r.scene.scanners[k].worldFromScan * q.centre).transpose()
                          << ": score " << q.score << ", support " << q.support << ", coverage " << q.coverage << ", rms "
                          << q.rmsM * 1000 << " mm\n";
            }
        }
        for (std::size_t p = 1; p < props->size(); ++p) EXPECT_GE((*props)[p - 1].score, (*props)[p].score);
    }
    const double recall = double(found) / double(visible);
    const double precision = proposals ? double(found) / double(proposals) : 0;
    RecordProperty("recall", std::to_string(recall));
    RecordProperty("precision", std::to_string(precision));
    std::cout << "proposals: visible " << visible << ", found " << found << ", proposals " << proposals << ", false " << falseOnes
              << " (recall " << recall << ", precision " << precision << ")\n";
    EXPECT_GE(recall, 0.9);
    EXPECT_LE(falseOnes, r.scans.size()); // at most one false candidate per scan on average
}
