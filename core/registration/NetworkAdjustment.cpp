#include "core/registration/NetworkAdjustment.h"

#include "core/params/ParamTable.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <map>
#include <set>

namespace scantag::registration {

namespace {

// world = R(omega) * R0 * local + t; pose = [omega(3), t(3)].
struct ObservationCost {
    Eigen::Vector3d rotatedLocal; // R0 * local

    template <typename T> bool operator()(const T* pose, const T* target, T* res) const {
        const T p[3] = {T(rotatedLocal.x()), T(rotatedLocal.y()), T(rotatedLocal.z())};
        T q[3];
        ceres::AngleAxisRotatePoint(pose, p, q);
        for (int k = 0; k < 3; ++k) res[k] = q[k] + pose[3 + k] - target[k];
        return true;
    }
};

Eigen::Isometry3d poseFrom(const double* pose, const Eigen::Matrix3d& r0) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d w(pose[0], pose[1], pose[2]);
    const double a = w.norm();
    const Eigen::Matrix3d dr = a > 0 ? Eigen::AngleAxisd(a, w / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
    out.linear() = dr * r0;
    out.translation() = Eigen::Vector3d(pose[3], pose[4], pose[5]);
    return out;
}

class StopCallback final : public ceres::IterationCallback {
public:
    explicit StopCallback(const TaskContext& ctx) : ctx_(ctx) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
        return ctx_.cancelled() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
    }

private:
    const TaskContext& ctx_;
};

} // namespace

Result<NetworkResult> adjustNetwork(const std::vector<Observation>& obs, const std::vector<Eigen::Isometry3d>& initial,
                                    const AdjustOptions& o, const TaskContext& ctx) {
    const std::size_t nScans = initial.size();
    if (nScans == 0 || obs.empty()) return makeError(ErrorCode::InvalidArgument, "network adjustment: no scans or no observations");
    for (const auto& ob : obs)
        if (ob.scan >= nScans)
            return makeError(ErrorCode::InvalidArgument, "network adjustment: observation of " + ob.target + " names scan " +
                                                             std::to_string(ob.scan) + " of " + std::to_string(nScans));

    std::vector<std::array<double, 6>> pose(nScans);
    std::vector<Eigen::Matrix3d> r0(nScans);
    for (std::size_t s = 0; s < nScans; ++s) {
        r0[s] = initial[s].linear();
        pose[s] = {0, 0, 0, initial[s].translation().x(), initial[s].translation().y(), initial[s].translation().z()};
    }
    // Initial target positions: mean of their observations under the initial poses.
    std::map<std::string, std::array<double, 3>> target;
    std::map<std::string, int> targetCount;
    for (const auto& ob : obs) {
        if (ob.excluded) continue;
        const Eigen::Vector3d w = initial[ob.scan] * ob.local;
        auto& t = target.try_emplace(ob.target, std::array<double, 3>{0, 0, 0}).first->second;
        for (int k = 0; k < 3; ++k) t[std::size_t(k)] += w[k];
        ++targetCount[ob.target];
    }
    for (auto& [id, t] : target)
        for (auto& v : t) v /= targetCount[id];

    ceres::Problem problem;
    std::set<std::size_t> usedScans;
    int used = 0;
    for (const auto& ob : obs) {
        if (ob.excluded) continue;
        auto* cost = new ceres::AutoDiffCostFunction<ObservationCost, 3, 6, 3>(new ObservationCost{r0[ob.scan] * ob.local});
        problem.AddResidualBlock(cost, new ceres::HuberLoss(o.huberM), pose[ob.scan].data(), target[ob.target].data());
        usedScans.insert(ob.scan);
        ++used;
    }
    if (used == 0) return makeError(ErrorCode::InvalidArgument, "network adjustment: every observation is excluded");
    if (!usedScans.count(0))
        return makeError(ErrorCode::Degenerate, "network adjustment: the reference scan (scan 0) has no usable target observation");
    problem.SetParameterBlockConstant(pose[0].data());

    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.max_num_iterations = o.maxIterations;
    so.function_tolerance = 1e-12;
    so.parameter_tolerance = 1e-12;
    so.num_threads = 1;
    StopCallback stop(ctx);
    so.callbacks.push_back(&stop);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "network adjustment: cancelled");
    if (!summary.IsSolutionUsable())
        return makeError(ErrorCode::Degenerate, "network adjustment: the solver failed: " + summary.message);
    ctx.report(0.7);

    NetworkResult res;
    res.iterations = int(summary.iterations.size());
    for (std::size_t s = 0; s < nScans; ++s) res.worldFromScan.push_back(poseFrom(pose[s].data(), r0[s]));
    for (const auto& [id, t] : target) res.targets.emplace_back(id, Eigen::Vector3d(t[0], t[1], t[2]));
    double ss = 0;
    for (const auto& ob : obs) {
        ObservationResidual r{ob.scan, ob.target, Eigen::Vector3d::Zero(), ob.excluded};
        if (auto it = target.find(ob.target); it != target.end())
            r.dM = res.worldFromScan[ob.scan] * ob.local - Eigen::Vector3d(it->second[0], it->second[1], it->second[2]);
        else
            r.dM = Eigen::Vector3d::Constant(std::nan("")); // every observation of this target is excluded
        if (!ob.excluded) ss += r.dM.squaredNorm();
        res.residuals.push_back(r);
    }
    res.rmsM = std::sqrt(ss / used);

    // Redundancy: 3 equations per observation against 6 per free scan and 3 per target.
    const int freeScans = int(usedScans.size()) - (usedScans.count(0) ? 1 : 0);
    res.degreesOfFreedom = 3 * used - 6 * freeScans - 3 * int(target.size());
    res.varianceFactor = res.degreesOfFreedom > 0 ? ss / res.degreesOfFreedom : 0;
    const double scale = res.degreesOfFreedom > 0 ? res.varianceFactor : o.pickSigmaM * o.pickSigmaM;

    res.sigma.assign(nScans, PoseSigma{});
    res.sigma[0].known = usedScans.count(0) > 0;
    ceres::Covariance::Options co;
    // Dense SVD copes with rank deficiency and is instant at network sizes (tens of parameters).
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (std::size_t s : usedScans)
        if (s != 0) blocks.emplace_back(pose[s].data(), pose[s].data());
    if (!blocks.empty() && cov.Compute(blocks, &problem)) {
        for (std::size_t s : usedScans) {
            if (s == 0) continue;
            double c[36];
            if (!cov.GetCovarianceBlock(pose[s].data(), pose[s].data(), c)) continue;
            PoseSigma& sg = res.sigma[s];
            // Ceres' residuals are unweighted metres, so (J^T J)^-1 needs the variance factor.
            for (int k = 0; k < 3; ++k) {
                sg.rotationRad[k] = std::sqrt(std::max(0.0, c[k * 6 + k] * scale));
                sg.translationM[k] = std::sqrt(std::max(0.0, c[(k + 3) * 6 + (k + 3)] * scale));
            }
            sg.known = true;
        }
    } else if (!blocks.empty()) {
        ctx.warn("network adjustment: the pose covariance could not be computed (rank-deficient network)");
    }
    ctx.report(1.0);
    return res;
}

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using O = AdjustOptions;
    static const ParamTable t = ParamTable("network_adjustment")
        .add(P::real("huber_m", "Huber scale", "m", 0.01, 0.0001, 1.0,
                     "Observations farther than this from their target count linearly"),
             &O::huberM)
        .add(P::integer("max_iterations", "Maximum iterations", "", 100, 1, 10000), &O::maxIterations)
        .add(P::real("pick_sigma_m", "Pick sigma", "m", 0.002, 0.00001, 0.1,
                     "A-priori sigma per axis, used when the network has no redundancy"),
             &O::pickSigmaM);
    return t;
}
} // namespace

AdjustOptions::AdjustOptions() { table().defaults(*this); }

ParameterSet adjustParameters() { return table().parameters(); }

AdjustOptions adjustOptionsFrom(const ParameterSet& p) { return table().read<AdjustOptions>(p); }

} // namespace scantag::registration
