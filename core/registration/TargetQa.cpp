#include "core/registration/TargetQa.h"

#include "core/registration/RigidSolve.h"

#include <algorithm>
#include <map>

namespace scantag::registration {

namespace {

// LOO residuals of every active observation; inactive ones stay empty.
std::vector<std::optional<double>> looRound(const std::vector<Observation>& obs, const std::vector<bool>& active,
                                            const std::vector<Eigen::Isometry3d>& poses) {
    std::vector<std::optional<double>> out(obs.size());
    const std::size_t nScans = poses.size();
    for (std::size_t s = 0; s < nScans; ++s) {
        // World positions from the other scans.
        std::map<std::string, std::pair<Eigen::Vector3d, int>> others;
        for (std::size_t i = 0; i < obs.size(); ++i) {
            if (!active[i] || obs[i].scan == s) continue;
            auto& a = others.try_emplace(obs[i].target, Eigen::Vector3d::Zero(), 0).first->second;
            a.first += poses[obs[i].scan] * obs[i].local;
            ++a.second;
        }
        std::vector<std::size_t> mine;
        for (std::size_t i = 0; i < obs.size(); ++i)
            if (active[i] && obs[i].scan == s && others.count(obs[i].target)) mine.push_back(i);
        for (std::size_t left : mine) {
            std::vector<Eigen::Vector3d> from, to;
            for (std::size_t i : mine) {
                if (i == left) continue;
                const auto& a = others[obs[i].target];
                from.push_back(obs[i].local);
                to.push_back(a.first / a.second);
            }
            auto fit = solveRigid(from, to, "leave-one-out");
            if (!fit) continue;
            const auto& a = others[obs[left].target];
            out[left] = (fit->toFromFrom * obs[left].local - a.first / a.second).norm();
        }
    }
    return out;
}

} // namespace

std::vector<LooResult> leaveOneOut(const std::vector<Observation>& obs, const std::vector<Eigen::Isometry3d>& poses,
                                   const QaOptions& o) {
    std::vector<LooResult> res(obs.size());
    std::vector<bool> active(obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) active[i] = !obs[i].excluded && obs[i].scan < poses.size();
    for (std::size_t round = 0; round < obs.size(); ++round) {
        const auto loo = looRound(obs, active, poses);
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
    }
    return res;
}

ParameterSet qaParameters() {
    return ParameterSet("target_qa",
                        {ParamSpec::real("loo_factor", "Outlier factor", "x median", 3.0, 1.0, 100.0,
                                         "Flag a leave-one-out residual above this multiple of the median"),
                         ParamSpec::real("loo_min_m", "Outlier floor", "m", 0.005, 0.0, 1.0, "Never flag below this"),
                         ParamSpec::real("loo_max_m", "Outlier ceiling", "m", 0.020, 0.0001, 10.0, "Always flag above this")});
}

QaOptions qaOptionsFrom(const ParameterSet& p) {
    return QaOptions{p.getDouble("loo_factor"), p.getDouble("loo_min_m"), p.getDouble("loo_max_m")};
}

} // namespace scantag::registration
