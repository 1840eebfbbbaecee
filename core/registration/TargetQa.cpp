#include "core/registration/TargetQa.h"

#include "core/params/ParamTable.h"

#include "core/registration/RigidSolve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace scantag::registration {

namespace {

// One correspondence of a re-solve: a target in the held-out scan's frame and the same target in
// the reference frame (another scan's frame, or world through the current poses).
struct Pair {
    Eigen::Vector3d from, to;
    const std::string* target;
};

constexpr std::size_t kMaxSubsets = 2000;   // 3-subsets tried per re-solve (all of them below this)
constexpr double kMinTriangleHeightM = 0.10; // a thinner triangle pins the rotation too loosely
constexpr double kMaxRotationChangeRad = 30.0 * 3.14159265358979323846 / 180.0;

double rotationAngle(const Eigen::Matrix3d& r) {
    return std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0));
}

// Smallest height of the triangle: the distance of each vertex from the opposite side.
double smallestHeight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const double area2 = (b - a).cross(c - a).norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return longest > 0 ? area2 / longest : 0;
}

// Robust rigid re-solve: every 3-subset of distinct targets (or an evenly spread selection when
// there are too many) proposes a pose; the one with most pairs within `inlierM` wins (ties: lower
// summed inlier residual), then it is refitted on its inliers. A wrong label is simply an outlier
// of the winning proposal, where a plain least-squares solve would smear it over every residual.
// Proposals from thin triangles, and proposals rotating more than kMaxRotationChangeRad away from
// `expected` (the current relative pose), are refused: with few targets such a proposal can
// "explain" three points with a wildly wrong pose and still collect inliers by coincidence.
// `expected` can itself be wrong by far more than the guard (a swapped pair can throw the first
// chained pose of a scan off by metres), which would refuse every right proposal; so when nothing
// passes the guard, the proposals are tried again without it.
std::optional<Eigen::Isometry3d> robustPose(const std::vector<Pair>& pairs, const Eigen::Isometry3d& expected, double inlierM,
                                            bool guardRotation = true) {
    const std::size_t n = pairs.size();
    if (n < 3) return std::nullopt;
    const std::size_t total = n * (n - 1) * (n - 2) / 6;
    const std::size_t stride = std::max<std::size_t>(1, total / kMaxSubsets);
    std::size_t bestCount = 0, counter = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    std::vector<std::size_t> bestInliers;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t c = b + 1; c < n; ++c) {
                if (counter++ % stride != 0) continue;
                const auto &pa = pairs[a], &pb = pairs[b], &pc = pairs[c];
                if (*pa.target == *pb.target || *pa.target == *pc.target || *pb.target == *pc.target) continue;
                if (smallestHeight(pa.from, pb.from, pc.from) < kMinTriangleHeightM) continue;
                auto fit = solveRigid({pa.from, pb.from, pc.from}, {pa.to, pb.to, pc.to}, "leave-one-out");
                if (!fit || fit->rmsM > inlierM) continue;
                const Eigen::Matrix3d change = expected.linear().transpose() * fit->toFromFrom.linear();
                if (guardRotation && rotationAngle(change) > kMaxRotationChangeRad) continue;
                std::vector<std::size_t> inliers;
                double cost = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    const double d = (fit->toFromFrom * pairs[i].from - pairs[i].to).norm();
                    if (d <= inlierM) { inliers.push_back(i); cost += d; }
                }
                if (inliers.size() > bestCount || (inliers.size() == bestCount && cost < bestCost)) {
                    bestCount = inliers.size();
                    bestCost = cost;
                    bestInliers = std::move(inliers);
                }
            }
    if (bestCount < 3) return guardRotation ? robustPose(pairs, expected, inlierM, false) : std::nullopt;
    // The fallback's pairs hold a target once per other scan that sees it, all with the same `from`;
    // solveRigid refuses coincident points, so inliers of one target are merged (mean `to`).
    struct Merged { Eigen::Vector3d from, toSum = Eigen::Vector3d::Zero(); int n = 0; };
    std::map<std::string, Merged> merged;
    for (std::size_t i : bestInliers) {
        Merged& m = merged[*pairs[i].target];
        m.from = pairs[i].from;
        m.toSum += pairs[i].to;
        ++m.n;
    }
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& [target, m] : merged) {
        from.push_back(m.from);
        to.push_back(m.toSum / m.n);
    }
    auto fit = solveRigid(from, to, "leave-one-out");
    if (!fit) return std::nullopt;
    return fit->toFromFrom;
}

// LOO residuals of every active observation; inactive ones stay empty.
// Primary: for each other scan that also sees the held-out target and shares >= 3 further targets,
// the scan-to-scan pose is re-solved robustly from those (local frames only, so nothing from the
// current, possibly contaminated, adjustment enters) and the held-out target's disagreement is taken;
// the LOO value is the smallest over those scans: a correct label agrees with at least one clean
// scan, a wrong one with none. Fallback (no such scan, e.g. sparse networks): one robust re-solve
// against the other scans' observations placed in world by the current poses.
std::vector<std::optional<double>> looRound(const std::vector<Observation>& obs, const std::vector<bool>& active,
                                            const std::vector<std::optional<Eigen::Isometry3d>>& poses, double inlierM) {
    std::vector<std::optional<double>> out(obs.size());
    const std::size_t nScans = poses.size();
    std::vector<std::map<std::string, std::size_t>> byScan(nScans);
    for (std::size_t i = 0; i < obs.size(); ++i)
        if (active[i]) byScan[obs[i].scan].emplace(obs[i].target, i);
    for (std::size_t left = 0; left < obs.size(); ++left) {
        if (!active[left]) continue;
        const std::size_t s = obs[left].scan;
        const std::string& t = obs[left].target;
        std::optional<double> best;
        for (std::size_t o = 0; o < nScans; ++o) {
            if (o == s) continue;
            const auto there = byScan[o].find(t);
            if (there == byScan[o].end()) continue;
            std::vector<Pair> pairs;
            for (const auto& [target, i] : byScan[s]) {
                if (target == t) continue;
                if (auto j = byScan[o].find(target); j != byScan[o].end())
                    pairs.push_back({obs[i].local, obs[j->second].local, &target});
            }
            // Without both poses there is no expectation to guard the rotation with.
            const bool known = poses[o] && poses[s];
            const Eigen::Isometry3d expected = known ? poses[o]->inverse() * *poses[s] : Eigen::Isometry3d::Identity();
            const auto pose = robustPose(pairs, expected, inlierM, known);
            if (!pose) continue;
            const double d = (*pose * obs[left].local - obs[there->second].local).norm();
            if (!best || d < *best) best = d;
        }
        if (!best) {
            std::vector<Pair> pairs;
            std::vector<Eigen::Vector3d> refs; // the held-out target as the other scans place it
            for (std::size_t i = 0; i < obs.size(); ++i) {
                if (!active[i] || obs[i].scan == s || !poses[obs[i].scan]) continue;
                const Eigen::Vector3d world = *poses[obs[i].scan] * obs[i].local;
                if (obs[i].target == t) { refs.push_back(world); continue; }
                if (auto j = byScan[s].find(obs[i].target); j != byScan[s].end())
                    pairs.push_back({obs[j->second].local, world, &obs[i].target});
            }
            if (refs.empty()) continue;
            const auto pose = robustPose(pairs, poses[s].value_or(Eigen::Isometry3d::Identity()), inlierM, poses[s].has_value());
            if (!pose) continue;
            for (const auto& r : refs) {
                const double d = (*pose * obs[left].local - r).norm();
                if (!best || d < *best) best = d;
            }
        }
        out[left] = best;
    }
    return out;
}

} // namespace

std::vector<LooResult> leaveOneOut(const std::vector<Observation>& obs, const std::vector<Eigen::Isometry3d>& initial,
                                   const QaOptions& o, const Reposer& repose) {
    std::vector<LooResult> res(obs.size());
    std::vector<bool> active(obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) active[i] = !obs[i].excluded && obs[i].scan < initial.size();
    std::vector<std::optional<Eigen::Isometry3d>> poses(initial.begin(), initial.end());
    for (std::size_t round = 0; round < obs.size(); ++round) {
        const auto loo = looRound(obs, active, poses, o.maxFlagM);

        std::vector<double> values;
        std::size_t worst = obs.size();
        for (std::size_t i = 0; i < obs.size(); ++i) {
            if (!loo[i]) continue;
            values.push_back(*loo[i]);
            if (worst == obs.size() || *loo[i] > *loo[worst]) worst = i;
            if (!res[i].flagged) res[i].looM = loo[i];
        }
        if (worst == obs.size()) break;
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        const double median = values[values.size() / 2];
        const double w = *loo[worst];
        if (!(w > o.maxFlagM || (w > o.minFlagM && w > o.factor * median))) break;
        res[worst].flagged = true;
        res[worst].looM = w;
        active[worst] = false;
        if (repose) {
            std::vector<Observation> kept = obs;
            for (std::size_t i = 0; i < kept.size(); ++i) kept[i].excluded = !active[i];
            if (auto again = repose(kept); again.size() == poses.size()) poses = std::move(again);
        }
    }
    // A bad pick within the consensus tolerance pulls the re-solves of its scan's other targets
    // towards it, so a correct observation there can come out worst and be flagged first (a 1 cm
    // pick made a good one read 16 mm). With every flag in, each flagged observation is tried again
    // with only the other flags left out, and cleared if it then passes.
    for (std::size_t i = 0; i < obs.size(); ++i) {
        if (!res[i].flagged) continue;
        active[i] = true;
        const auto loo = looRound(obs, active, poses, o.maxFlagM);
        std::vector<double> values;
        for (const auto& v : loo)
            if (v) values.push_back(*v);
        bool passes = false;
        if (loo[i] && !values.empty()) {
            std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
            const double median = values[values.size() / 2], w = *loo[i];
            passes = !(w > o.maxFlagM || (w > o.minFlagM && w > o.factor * median));
        }
        if (passes) {
            res[i].flagged = false;
            res[i].looM = loo[i];
        } else {
            active[i] = false;
        }
    }
    return res;
}

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using O = QaOptions;
    static const ParamTable t = ParamTable("target_qa")
        .add(P::real("loo_factor", "Outlier factor", "x median", 3.0, 1.0, 100.0,
                     "Flag a leave-one-out residual above this multiple of the median"),
             &O::factor)
        .add(P::real("loo_min_m", "Outlier floor", "m", 0.005, 0.0, 1.0, "Never flag below this"), &O::minFlagM)
        .add(P::real("loo_max_m", "Outlier ceiling", "m", 0.020, 0.0001, 10.0, "Always flag above this"), &O::maxFlagM);
    return t;
}
} // namespace

QaOptions::QaOptions() { table().defaults(*this); }

ParameterSet qaParameters() { return table().parameters(); }

QaOptions qaOptionsFrom(const ParameterSet& p) { return table().read<QaOptions>(p); }

} // namespace scantag::registration
