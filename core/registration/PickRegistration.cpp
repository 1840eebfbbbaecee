#include "core/registration/PickRegistration.h"

#include "core/registration/RigidSolve.h"

#include <cmath>
#include <set>

namespace scantag::registration {

Result<PickRegistrationResult> registerFromPicks(const std::vector<std::string>& scanNames,
                                                 const std::vector<Pick>& picks, const TaskContext& ctx) {
    const std::size_t n = scanNames.size();
    if (n == 0) return makeError(ErrorCode::InvalidArgument, "registration: no scans");
    std::map<std::string, std::size_t> scanIndex;
    for (std::size_t i = 0; i < n; ++i) scanIndex[scanNames[i]] = i;

    // obs[scan][target] = local centre
    std::vector<std::map<std::string, Eigen::Vector3d>> obs(n);
    std::set<std::string> unknownScans;
    for (const auto& p : picks) {
        auto it = scanIndex.find(p.scan);
        if (it == scanIndex.end()) { unknownScans.insert(p.scan); continue; }
        obs[it->second][p.target] = p.local;
    }
    for (const auto& s : unknownScans) ctx.warn("registration: picks name scan '" + s + "', which is not loaded; ignored");
    if (obs[0].empty())
        return makeError(ErrorCode::Degenerate, "registration: reference scan '" + scanNames[0] + "' has no target picks");

    PickRegistrationResult res;
    res.worldFromScan.assign(n, std::nullopt);
    res.worldFromScan[0] = Eigen::Isometry3d::Identity();

    auto worldTargets = [&]() { // mean world position of each target over registered scans
        std::map<std::string, std::pair<Eigen::Vector3d, int>> acc;
        for (std::size_t s = 0; s < n; ++s) {
            if (!res.worldFromScan[s]) continue;
            for (const auto& [t, p] : obs[s]) {
                auto& a = acc.try_emplace(t, Eigen::Vector3d::Zero(), 0).first->second;
                a.first += *res.worldFromScan[s] * p;
                ++a.second;
            }
        }
        std::map<std::string, Eigen::Vector3d> out;
        for (auto& [t, a] : acc) out[t] = a.first / double(a.second);
        return out;
    };

    std::map<std::size_t, std::string> lastError;
    for (std::size_t round = 1; round < n; ++round) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "registration: cancelled");
        const auto world = worldTargets();
        std::size_t best = n, bestShared = 0;
        for (std::size_t s = 1; s < n; ++s) {
            if (res.worldFromScan[s]) continue;
            std::size_t shared = 0;
            for (const auto& kv : obs[s]) shared += world.count(kv.first);
            if (shared > bestShared) { best = s; bestShared = shared; }
        }
        if (best == n) break;
        std::vector<Eigen::Vector3d> from, to;
        for (const auto& [t, p] : obs[best])
            if (auto w = world.find(t); w != world.end()) { from.push_back(p); to.push_back(w->second); }
        auto fit = solveRigid(from, to, "registration: scan '" + scanNames[best] + "'");
        if (!fit) {
            lastError[best] = fit.error().message;
            // Mark as tried by giving it no usable targets this run; keep the reason for the report.
            obs[best].clear();
            continue;
        }
        res.worldFromScan[best] = fit->toFromFrom;
        ctx.report(double(round) / double(n));
    }
    for (std::size_t s = 1; s < n; ++s)
        if (!res.worldFromScan[s])
            res.unregisteredReasons.push_back(lastError.count(s) ? lastError[s]
                                                                 : "registration: scan '" + scanNames[s] +
                                                                       "' shares fewer than 3 targets with the registered scans");

    // Residuals: spread of each target's world observations.
    std::map<std::string, std::vector<Eigen::Vector3d>> perTarget;
    for (std::size_t s = 0; s < n; ++s)
        if (res.worldFromScan[s])
            for (const auto& [t, p] : obs[s]) perTarget[t].push_back(*res.worldFromScan[s] * p);
    double ss = 0;
    std::size_t count = 0;
    for (const auto& [t, pts] : perTarget) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto& p : pts) mean += p;
        mean /= double(pts.size());
        double tss = 0;
        for (const auto& p : pts) tss += (p - mean).squaredNorm();
        TargetReport r{t, int(pts.size()), pts.size() > 1 ? std::sqrt(tss / double(pts.size())) : 0.0};
        if (pts.size() > 1) { ss += tss; count += pts.size(); }
        res.targets.push_back(r);
    }
    res.rmsM = count ? std::sqrt(ss / double(count)) : 0.0;
    ctx.report(1.0);
    return res;
}

} // namespace scantag::registration
