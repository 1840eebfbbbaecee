// Network adjustment against greedy chaining, pose uncertainty, leave-one-out flags, degenerate input.
#include "test_registration_common.h"

#include "core/registration/NetworkAdjustment.h"
#include "core/registration/PickRegistration.h"
#include "core/registration/Registration.h"
#include "core/registration/TargetQa.h"

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

namespace {

std::vector<Pick> asPicks(const sim::SceneSpec& scene, const std::vector<Observation>& obs) {
    std::vector<Pick> p;
    for (const auto& o : obs) p.push_back({o.target, scene.scanners[o.scan].name, o.local});
    return p;
}

std::vector<std::string> names(const sim::SceneSpec& scene) {
    std::vector<std::string> n;
    for (const auto& s : scene.scanners) n.push_back(s.name);
    return n;
}

} // namespace

// A ring of 6 set-ups around a hall, each seeing only the targets near it (4 shared with each
// neighbour, the ring closing back on scan 0). Greedy chaining fixes each pose once from the scans
// before it; the adjustment uses every overlap at once, including the loop closure, which is where
// a network pays (with every target seen from every scan the two coincide: a rigid fit of the same
// two point sets).
TEST(NetworkAdjustment, ClosesOnTheTruthBetterThanGreedyChaining) {
    constexpr double kPi = std::numbers::pi;
    std::vector<Eigen::Vector3d> targets;
    for (int j = 0; j < 12; ++j) {
        const double a = (15 + 30 * j) * kPi / 180;
        targets.emplace_back(5 * std::cos(a), 5 * std::sin(a), 0.3 + 0.6 * (j % 3));
    }
    std::vector<Eigen::Isometry3d> truth;
    for (int k = 0; k < 6; ++k) {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        const double a = 60 * k * kPi / 180;
        p.linear() = Eigen::AngleAxisd(0.7 * k + 0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        p.translation() = Eigen::Vector3d(3.5 * std::cos(a), 3.5 * std::sin(a), 1.0);
        truth.push_back(p);
    }
    auto sees = [&](std::size_t k, std::size_t t) {
        const double a = std::atan2(targets[t].y(), targets[t].x()), b = 60 * double(k) * kPi / 180;
        return std::abs(std::remainder(a - b, 2 * kPi)) < 80 * kPi / 180;
    };
    const std::size_t nScans = truth.size();
    const Eigen::Isometry3d ref = truth[0].inverse(); // the registration's world is scan 0
    double greedySq = 0, adjustedSq = 0, greedyRotSq = 0, adjustedRotSq = 0;
    int n = 0;
    for (std::uint64_t draw = 0; draw < 40; ++draw) {
        std::mt19937_64 rng(500 + draw);
        std::normal_distribution<double> noise(0, 0.002);
        std::vector<Observation> obs;
        for (std::size_t k = 0; k < nScans; ++k)
            for (std::size_t t = 0; t < targets.size(); ++t)
                if (sees(k, t))
                    obs.push_back({k, "T" + std::to_string(t), truth[k].inverse() * targets[t] +
                                                                   Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), false});
        std::vector<Pick> picks;
        for (const auto& o : obs) picks.push_back({o.target, "s" + std::to_string(o.scan), o.local});
        auto greedy = registerFromPicks({"s0", "s1", "s2", "s3", "s4", "s5"}, picks);
        ASSERT_TRUE(greedy.ok()) << greedy.error().message;
        std::vector<Eigen::Isometry3d> init;
        for (const auto& p : greedy->worldFromScan) {
            ASSERT_TRUE(p.has_value());
            init.push_back(*p);
        }
        auto adj = adjustNetwork(obs, init, {});
        ASSERT_TRUE(adj.ok()) << adj.error().message;
        for (std::size_t k = 1; k < nScans; ++k) {
            const Eigen::Isometry3d t = ref * truth[k];
            greedySq += (init[k].translation() - t.translation()).squaredNorm();
            adjustedSq += (adj->worldFromScan[k].translation() - t.translation()).squaredNorm();
            greedyRotSq += std::pow(angleRad(init[k], t), 2);
            adjustedRotSq += std::pow(angleRad(adj->worldFromScan[k], t), 2);
            ++n;
        }
    }
    const double g = std::sqrt(greedySq / n), a = std::sqrt(adjustedSq / n);
    const double gr = std::sqrt(greedyRotSq / n), ar = std::sqrt(adjustedRotSq / n);
    std::cout << "ring of 6, 2 mm pick noise, pose error RMS over " << n << " scans: greedy " << g * 1000 << " mm / "
              << deg(gr) * 1000 << " mdeg, adjusted " << a * 1000 << " mm / " << deg(ar) * 1000 << " mdeg\n";
    EXPECT_LT(a, 0.85 * g);
    EXPECT_LT(ar, 0.9 * gr);
}

// The simulated rooms (every scanner sees T1-T4): the adjustment meets the accuracy goal at the
// snapping's centre accuracy (0.5 mm per axis; the CLI test's snapped residual RMS is about 0.4 mm),
// and its sigmas describe the real errors.
TEST(NetworkAdjustment, SigmasMatchTheErrorsOnSimulatedRooms) {
    double normSq = 0, worstT = 0, worstR = 0;
    int nNorm = 0;
    for (std::uint64_t room = 1; room <= 4; ++room) {
        const auto scene = sceneWith(100 + room, 4, 5);
        for (std::uint64_t draw = 0; draw < 10; ++draw) {
            const auto obs = noisyObservations(scene, 0.0005, room * 1000 + draw);
            auto greedy = registerFromPicks(names(scene), asPicks(scene, obs));
            ASSERT_TRUE(greedy.ok()) << greedy.error().message;
            std::vector<Eigen::Isometry3d> init;
            for (const auto& p : greedy->worldFromScan) init.push_back(p.value_or(Eigen::Isometry3d::Identity()));
            auto adj = adjustNetwork(obs, init, {});
            ASSERT_TRUE(adj.ok()) << adj.error().message;
            EXPECT_GT(adj->degreesOfFreedom, 0);
            EXPECT_TRUE(adj->sigma[0].known);
            EXPECT_EQ(adj->sigma[0].translationNormM(), 0.0);
            for (std::size_t k = 1; k < 4; ++k) {
                const auto truth = truePose(scene, k);
                ASSERT_TRUE(adj->sigma[k].known);
                const Eigen::Vector3d e = adj->worldFromScan[k].translation() - truth.translation();
                worstT = std::max(worstT, e.norm());
                worstR = std::max(worstR, deg(angleRad(adj->worldFromScan[k], truth)));
                for (int a = 0; a < 3; ++a) normSq += std::pow(e[a] / adj->sigma[k].translationM[a], 2);
                nNorm += 3;
            }
        }
    }
    const double chi = normSq / nNorm;
    std::cout << "simulated rooms, 0.5 mm pick noise: worst pose error " << worstT * 1000 << " mm / " << worstR * 1000
              << " mdeg; mean squared normalised error " << chi << "\n";
    EXPECT_LT(worstT, 0.005);
    EXPECT_LT(worstR, 0.05);
    // Near 1 when the sigmas are right; a-posteriori scaling from few observations is noisy.
    EXPECT_GT(chi, 0.4);
    EXPECT_LT(chi, 2.5);
}

TEST(NetworkAdjustment, RefusesAReferenceWithoutObservations) {
    std::vector<Observation> obs = {{1, "T1", {0, 0, 0}, false}, {1, "T2", {1, 0, 0}, false}};
    auto r = adjustNetwork(obs, {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()}, {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("scan 0"), std::string::npos);
    obs[0].scan = 7;
    EXPECT_EQ(adjustNetwork(obs, {Eigen::Isometry3d::Identity()}, {}).error().code, ErrorCode::InvalidArgument);
}

TEST(TargetQa, ASwappedPairIsFlaggedByName) {
    const auto scene = sceneWith(104, 4, 5);
    auto obs = noisyObservations(scene, 0.0005, 77);
    // Swap T1 and T2 in scan_02.
    std::size_t i1 = obs.size(), i2 = obs.size();
    for (std::size_t i = 0; i < obs.size(); ++i) {
        if (obs[i].scan != 2) continue;
        if (obs[i].target == "T1") i1 = i;
        if (obs[i].target == "T2") i2 = i;
    }
    ASSERT_LT(i1, obs.size());
    ASSERT_LT(i2, obs.size());
    std::swap(obs[i1].target, obs[i2].target);
    const auto picks = asPicks(scene, obs);
    std::vector<Scan> scans(scene.scanners.size());
    for (std::size_t k = 0; k < scans.size(); ++k) scans[k].name = scene.scanners[k].name;
    RegistrationOptions o;
    o.snap = false; // no clouds here: the picks are centres
    auto r = registerScans(scans, picks, o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::set<std::string> flagged;
    for (const auto& row : r->residuals)
        if (row.flagged) flagged.insert(row.target + "@" + scans[row.scan].name);
    EXPECT_EQ(flagged, (std::set<std::string>{"T1@scan_02", "T2@scan_02"}));
    bool named = false;
    for (const auto& w : r->warnings) named = named || w.find("target T1 in scan_02") != std::string::npos;
    EXPECT_TRUE(named);

    // Excluding the flagged observations brings the poses back within the accuracy goal.
    o.excludeFlagged = true;
    auto fixed = registerScans(scans, picks, o);
    ASSERT_TRUE(fixed.ok());
    for (std::size_t k = 1; k < scans.size(); ++k) {
        EXPECT_LT((fixed->scans[k].worldFromScan.translation() - truePose(scene, k).translation()).norm(), 0.005) << k;
        EXPECT_LT(deg(angleRad(fixed->scans[k].worldFromScan, truePose(scene, k))), 0.05) << k;
    }
    std::size_t rejected = 0;
    for (const auto& t : fixed->targets) rejected += t.rejected;
    EXPECT_EQ(rejected, 2u);
    // Clean picks: nothing flagged.
    auto clean = registerScans(scans, asPicks(scene, noisyObservations(scene, 0.0005, 78)), RegistrationOptions{.snap = false});
    ASSERT_TRUE(clean.ok());
    for (const auto& row : clean->residuals) EXPECT_FALSE(row.flagged) << row.target << " in " << row.scan;
}

TEST(Registration, CollinearPicksGiveAnErrorNotAPose) {
    std::vector<Scan> scans(2);
    scans[0].name = "a";
    scans[1].name = "b";
    std::vector<Pick> picks;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d p(i * 1.0, 0.5 * i, 0.2 * i);
        picks.push_back({"T" + std::to_string(i), "a", p});
        picks.push_back({"T" + std::to_string(i), "1", p + Eigen::Vector3d(0.3, 0, 0)}); // scan by index
    }
    RegistrationOptions o;
    o.snap = false;
    auto r = registerScans(scans, picks, o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_FALSE(r->scans[1].registered);
    EXPECT_NE(r->scans[1].reason.find("collinear"), std::string::npos) << r->scans[1].reason;
    // An unknown scan name is an input error naming it.
    picks.push_back({"T9", "nosuch", {0, 0, 0}});
    auto bad = registerScans(scans, picks, o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("'nosuch'"), std::string::npos);
}

// A scan that sees only four targets: each leave-one-out re-solve has exactly three pairs, no
// redundancy, so a proposal that is wrong (an earlier robust variant picked a 155 degree pose from a
// thin triangle here) would show as metre-sized LOO values. Clean picks must give millimetres and no
// flags; one wrong label in that scan must be the one flagged.
TEST(TargetQa, AFourTargetScanKeepsSmallValuesAndFlagsOnlyItsWrongLabel) {
    const auto scene = sceneWith(104, 4, 5);
    auto all = noisyObservations(scene, 0.0005, 79);
    std::vector<Observation> obs;
    for (const auto& o : all)
        if (!(o.scan == 3 && o.target == "T5")) obs.push_back(o);
    std::size_t inScan3 = 0;
    for (const auto& o : obs) inScan3 += o.scan == 3;
    ASSERT_EQ(inScan3, 4u);
    std::vector<Eigen::Isometry3d> poses;
    for (std::size_t k = 0; k < scene.scanners.size(); ++k) poses.push_back(truePose(scene, k));
    const auto clean = leaveOneOut(obs, poses, QaOptions{});
    for (std::size_t i = 0; i < obs.size(); ++i) {
        ASSERT_TRUE(clean[i].looM.has_value()) << obs[i].target << " in " << obs[i].scan;
        EXPECT_LT(*clean[i].looM, 0.004) << obs[i].target << " in " << obs[i].scan;
        EXPECT_FALSE(clean[i].flagged) << obs[i].target << " in " << obs[i].scan;
    }
    // Relabel T3 of scan 3 as T5 (a target scan 3 does not otherwise see).
    std::size_t wrong = obs.size();
    for (std::size_t i = 0; i < obs.size(); ++i)
        if (obs[i].scan == 3 && obs[i].target == "T3") wrong = i;
    ASSERT_LT(wrong, obs.size());
    obs[wrong].target = "T5";
    const auto qa = leaveOneOut(obs, poses, QaOptions{});
    for (std::size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(qa[i].flagged, i == wrong) << obs[i].target << " in " << obs[i].scan;
    ASSERT_TRUE(qa[wrong].looM.has_value());
    EXPECT_GT(*qa[wrong].looM, 0.1);
}

// The L sample room's layout, where the GUI found this bug: scan 0 sees T1-T4, scans 1 and 2 see
// T1-T5, and scan 2 has T1 and T2 swapped. T5 is shared by scans 1 and 2 only, so its leave-one-out
// value in scan 1 comes from the fallback, placed through scan 2's pose, which the swap had thrown
// about 3 m and 180 degrees off. Two bugs made the good T5 of scan 1 the one flagged: the fallback
// kept the poses solved with the swapped pair in, and its refit refused the duplicated local points
// of a target seen by two other scans. Only the swapped pair may be flagged, and excluding the
// flags must give back the true poses.
TEST(TargetQa, ASwapDoesNotGetAGoodTargetSharedOnlyWithTheThrownScanFlagged) {
    const std::vector<std::pair<std::string, Eigen::Vector3d>> targets = {
        {"T1", {0.0825, 1.481, 0.849}}, {"T2", {5.088, 6.810, 1.227}}, {"T3", {1.291, 0.0825, 2.124}},
        {"T4", {6.761, 0.0825, 0.982}}, {"T5", {7.010, 3.410, 0.884}}};
    std::vector<Eigen::Isometry3d> truth(3, Eigen::Isometry3d::Identity());
    truth[1] = Eigen::Translation3d(3.1, 2.2, 0.02) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
    truth[2] = Eigen::Translation3d(5.0, 4.1, -0.01) * Eigen::AngleAxisd(1.9, Eigen::Vector3d::UnitZ());
    std::vector<Scan> scans(3);
    std::vector<Pick> picks;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0, 0.0005);
    for (std::size_t k = 0; k < 3; ++k) {
        scans[k].name = "scan_0" + std::to_string(k);
        scans[k].worldFromScan = truth[k];
        for (std::size_t t = 0; t < targets.size(); ++t) {
            if (k == 0 && t == 4) continue;
            const std::size_t seen = k == 2 && t < 2 ? 1 - t : t; // the swap
            const Eigen::Vector3d local = truth[k].inverse() * targets[seen].second;
            picks.push_back({targets[t].first, scans[k].name, local + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))});
        }
    }
    RegistrationOptions o;
    o.snap = false;
    auto r = registerScans(scans, picks, o);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    std::set<std::string> flagged;
    for (const auto& row : r->residuals) {
        if (row.flagged) flagged.insert(row.target + "@" + scans[row.scan].name);
        if (row.target == "T5" && row.scan == 1) {
            ASSERT_TRUE(row.looM.has_value()) << "T5 in scan_01 got no leave-one-out value";
            EXPECT_LT(*row.looM, 0.004);
        }
    }
    EXPECT_EQ(flagged, (std::set<std::string>{"T1@scan_02", "T2@scan_02"}));
    o.excludeFlagged = true;
    auto again = registerScans(scans, picks, o);
    ASSERT_TRUE(again.ok()) << again.error().describe();
    for (std::size_t k = 1; k < 3; ++k) {
        ASSERT_TRUE(again->scans[k].registered) << again->scans[k].reason;
        const Eigen::Isometry3d& p = again->scans[k].worldFromScan;
        EXPECT_LT((p.translation() - truth[k].translation()).norm(), 0.002) << scans[k].name;
        EXPECT_LT(Eigen::AngleAxisd(p.linear().transpose() * truth[k].linear()).angle() * 180 / std::numbers::pi, 0.05)
            << scans[k].name;
    }
}
