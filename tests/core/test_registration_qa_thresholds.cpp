// The leave-one-out thresholds (target_qa.loo_factor, loo_min_m, loo_max_m) varied around two bad
// picks: 1 cm off, which only the factor test catches at the defaults (between the 5 mm floor and
// the 20 mm ceiling), and 3 cm off, above the ceiling. Each threshold is moved to either side of
// the bad pick's value, so an option that is ignored, read under the wrong name or compared the
// wrong way round fails here. A 1 cm pick also pulls its scan's other re-solves: a correct target
// there read 16 mm, above the bad pick's 10.6 mm, and was flagged with it until TargetQa.cpp
// re-tried each flag with only the others left out.
#include "test_registration_common.h"

#include "core/registration/TargetQa.h"

#include <algorithm>

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

namespace {

struct Bad {
    std::vector<Observation> obs;
    std::vector<Eigen::Isometry3d> poses;
    std::size_t bad = 0;
};

// 4 scans of 6 targets, 0.5 mm pick noise; observation `which` of scan 2 moved by `offM`.
Bad withBadPick(double offM) {
    const auto scene = sceneWith(104, 4, 6);
    Bad b;
    b.obs = noisyObservations(scene, 0.0005, 31);
    for (std::size_t k = 0; k < scene.scanners.size(); ++k) b.poses.push_back(truePose(scene, k));
    b.bad = b.obs.size();
    for (std::size_t i = 0; i < b.obs.size() && b.bad == b.obs.size(); ++i)
        if (b.obs[i].scan == 2) b.bad = i;
    if (b.bad < b.obs.size()) b.obs[b.bad].local += Eigen::Vector3d(0.6, -0.48, 0.64) * offM; // a unit vector
    return b;
}

QaOptions options(std::initializer_list<std::pair<const char*, double>> values) {
    ParameterSet p = qaParameters();
    for (const auto& [name, v] : values) {
        const Status st = p.set(name, v);
        EXPECT_TRUE(st.ok()) << name << ": " << st.error().message;
    }
    return qaOptionsFrom(p);
}

// Which observations are flagged, as indices.
std::vector<std::size_t> flagged(const Bad& b, const QaOptions& o) {
    const auto qa = leaveOneOut(b.obs, b.poses, o);
    std::vector<std::size_t> f;
    for (std::size_t i = 0; i < qa.size(); ++i)
        if (qa[i].flagged) f.push_back(i);
    return f;
}

bool isFlagged(const Bad& b, const QaOptions& o, std::size_t i) {
    const auto f = flagged(b, o);
    return std::find(f.begin(), f.end(), i) != f.end();
}

double medianLoo(const Bad& b) {
    const auto qa = leaveOneOut(b.obs, b.poses, options({}));
    std::vector<double> v;
    for (const auto& r : qa)
        if (r.looM) v.push_back(*r.looM);
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

std::string describe(const Bad& b, const QaOptions& o) {
    const auto qa = leaveOneOut(b.obs, b.poses, o);
    std::string s;
    for (std::size_t i = 0; i < qa.size(); ++i)
        s += std::to_string(i) + " scan " + std::to_string(b.obs[i].scan) + " " + b.obs[i].target + ": " +
             (qa[i].looM ? std::to_string(*qa[i].looM * 1000) + " mm" : "none") + (qa[i].flagged ? " flagged" : "") + "\n";
    return s;
}

TEST(TargetQaThresholds, CleanPicksFlagNothing) {
    const Bad b = withBadPick(0);
    EXPECT_TRUE(flagged(b, options({})).empty()) << describe(b, options({}));
}

TEST(TargetQaThresholds, TheBadPicksLooValuesAreTheirOffsets) {
    for (double off : {0.01, 0.03}) {
        const Bad b = withBadPick(off);
        ASSERT_LT(b.bad, b.obs.size());
        const auto qa = leaveOneOut(b.obs, b.poses, options({}));
        ASSERT_TRUE(qa[b.bad].looM.has_value());
        EXPECT_NEAR(*qa[b.bad].looM, off, 0.003) << off;
        // The thresholds below are set against a median of about a millimetre.
        const double m = medianLoo(b);
        EXPECT_GT(m, 0.0003) << off;
        EXPECT_LT(m, 0.002) << off;
    }
}

TEST(TargetQaThresholds, DefaultsFlagBothBadPicksAndNothingElse) {
    for (double off : {0.01, 0.03}) {
        const Bad b = withBadPick(off);
        EXPECT_EQ(flagged(b, options({})), std::vector<std::size_t>{b.bad}) << off << "\n" << describe(b, options({}));
    }
}

TEST(TargetQaThresholds, FloorAboveTheOneCentimetrePickLetsItThrough) {
    const Bad b = withBadPick(0.01);
    EXPECT_EQ(flagged(b, options({{"loo_min_m", 0.008}})), std::vector<std::size_t>{b.bad});
    // Let through, the pick still pulls its scan's other re-solves (a correct target there reads
    // 16 mm and is flagged in its place): a floor above a bad pick hides it.
    EXPECT_FALSE(isFlagged(b, options({{"loo_min_m", 0.013}}), b.bad)) << describe(b, options({{"loo_min_m", 0.013}}));
    // The floor does not hold back what is above the ceiling.
    const Bad c = withBadPick(0.03);
    EXPECT_EQ(flagged(c, options({{"loo_min_m", 0.05}})), std::vector<std::size_t>{c.bad});
}

TEST(TargetQaThresholds, CeilingAloneDecidesWhenTheFactorIsOutOfReach) {
    // factor 100 x a millimetre median is 10 cm: only the ceiling can flag.
    const Bad b = withBadPick(0.03);
    EXPECT_EQ(flagged(b, options({{"loo_factor", 100.0}, {"loo_max_m", 0.025}})), std::vector<std::size_t>{b.bad});
    EXPECT_FALSE(isFlagged(b, options({{"loo_factor", 100.0}, {"loo_max_m", 0.035}}), b.bad));
    const Bad a = withBadPick(0.01);
    EXPECT_TRUE(flagged(a, options({{"loo_factor", 100.0}})).empty()); // under the default 20 mm
    EXPECT_EQ(flagged(a, options({{"loo_factor", 100.0}, {"loo_max_m", 0.008}})), std::vector<std::size_t>{a.bad});
}

TEST(TargetQaThresholds, FactorAroundTheOneCentimetrePick) {
    // With the ceiling out of the way, a 1 cm pick against a median of about 1 mm is flagged at a
    // factor of 4 and not at 30.
    const Bad b = withBadPick(0.01);
    EXPECT_EQ(flagged(b, options({{"loo_factor", 4.0}, {"loo_max_m", 1.0}})), std::vector<std::size_t>{b.bad});
    EXPECT_TRUE(flagged(b, options({{"loo_factor", 30.0}, {"loo_max_m", 1.0}})).empty());
}

TEST(TargetQaThresholds, OutOfRangeValuesAreRefusedByName) {
    ParameterSet p = qaParameters();
    const Status st = p.set("loo_factor", 0.5); // below 1: would flag the median itself
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("loo_factor"), std::string::npos) << st.error().message;
}

} // namespace
