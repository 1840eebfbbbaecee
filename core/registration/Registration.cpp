#include "core/registration/Registration.h"

#include "core/registration/PickRegistration.h"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

namespace scantag::registration {

namespace {

std::optional<std::size_t> resolveScan(const std::vector<Scan>& scans, const std::string& ref) {
    for (std::size_t i = 0; i < scans.size(); ++i)
        if (scans[i].name == ref) return i;
    std::size_t idx = 0;
    auto r = std::from_chars(ref.data(), ref.data() + ref.size(), idx);
    if (r.ec == std::errc() && r.ptr == ref.data() + ref.size() && idx < scans.size()) return idx;
    return std::nullopt;
}

// The point of a grid cell, or of the nearest valid cell within 3 cells (a click can land on a
// no-return pixel at a sphere's rim).
std::optional<Eigen::Vector3d> cellPoint(const Cloud& c, int row, int col) {
    for (int rad = 0; rad <= 3; ++rad)
        for (int dr = -rad; dr <= rad; ++dr)
            for (int dc = -rad; dc <= rad; ++dc) {
                if (std::max(std::abs(dr), std::abs(dc)) != rad) continue;
                const int r = row + dr, k = col + dc;
                if (r < 0 || k < 0 || r >= c.grid.rows || k >= c.grid.cols) continue;
                if (c.grid.valid(r, k)) return c.pointD(std::size_t(c.grid.pointAt(r, k)));
            }
    return std::nullopt;
}

struct Solve {
    std::vector<std::optional<Eigen::Isometry3d>> greedy;
    std::vector<std::string> reasons;
    std::optional<NetworkResult> network;
    std::vector<Eigen::Isometry3d> poses; // identity for unregistered scans
};

Result<Solve> solveOnce(const std::vector<Scan>& scans, const std::vector<Observation>& obs, const RegistrationOptions& o,
                        const TaskContext& ctx) {
    std::vector<std::string> names;
    for (const auto& s : scans) names.push_back(s.name);
    std::vector<Pick> used;
    for (const auto& ob : obs)
        if (!ob.excluded) used.push_back({ob.target, scans[ob.scan].name, ob.local});
    auto greedy = registerFromPicks(names, used, ctx.sub(0, 0.3));
    if (!greedy) return greedy.error();
    Solve s;
    s.greedy = greedy->worldFromScan;
    for (std::size_t i = 0; i < scans.size(); ++i) s.poses.push_back(s.greedy[i].value_or(Eigen::Isometry3d::Identity()));
    std::size_t k = 0;
    for (std::size_t i = 1; i < scans.size(); ++i)
        if (!s.greedy[i]) s.reasons.push_back(k < greedy->unregisteredReasons.size() ? greedy->unregisteredReasons[k++] : "");
    if (o.adjust) {
        std::vector<Observation> net;
        for (const auto& ob : obs)
            if (s.greedy[ob.scan]) net.push_back(ob);
        auto adj = adjustNetwork(net, s.poses, o.adjustment, ctx.sub(0.3, 1.0));
        if (!adj) return adj.error();
        for (std::size_t i = 0; i < scans.size(); ++i)
            if (s.greedy[i]) s.poses[i] = adj->worldFromScan[i];
        s.network = std::move(adj).value();
    }
    return s;
}

std::string fmt(double v, int prec = 2) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(prec);
    os << v;
    return os.str();
}

} // namespace

Result<RegistrationResult> registerScans(const std::vector<Scan>& scans, const std::vector<Pick>& picks,
                                         const RegistrationOptions& o, const TaskContext& ctx) {
    if (scans.empty()) return makeError(ErrorCode::InvalidArgument, "registration: no scans");
    RegistrationResult res;

    // Picks -> observations, snapped.
    std::vector<Observation> obs;
    for (const auto& p : picks) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "registration: cancelled");
        const auto si = resolveScan(scans, p.scan);
        if (!si) return makeError(ErrorCode::InvalidArgument, "registration: pick of " + p.target + " names scan '" + p.scan +
                                                                  "', which is neither a loaded scan's name nor its index");
        const Scan& scan = scans[*si];
        PickOutcome out{p.target, *si, p.local, p.local, std::nullopt, {}};
        if (p.isCell()) {
            const auto& g = scan.cloud.grid;
            if (g.empty())
                return makeError(ErrorCode::InvalidArgument, "registration: pick of " + p.target + " in " + scan.name +
                                                                 " gives a grid cell, but the scan is not organised");
            if (p.row >= g.rows || p.col >= g.cols)
                return makeError(ErrorCode::InvalidArgument, "registration: pick of " + p.target + " in " + scan.name + ": cell (" +
                                                                 std::to_string(p.row) + ", " + std::to_string(p.col) +
                                                                 ") is outside the " + std::to_string(g.rows) + " x " +
                                                                 std::to_string(g.cols) + " grid");
            const auto pt = cellPoint(scan.cloud, p.row, p.col);
            if (!pt) {
                out.refusal = "no point within 3 cells of the picked cell";
                res.picks.push_back(out);
                continue;
            }
            out.raw = out.centre = *pt;
        }
        if (o.snap) {
            const std::string subject = p.target + " in " + scan.name;
            auto fit = o.targetKind == TargetKind::Disc ? fitDiscTarget(scan.cloud, out.raw, scan.scannerOrigin, o.disc, subject)
                       : o.targetKind == TargetKind::Checkerboard
                           ? fitCheckerboardTarget(scan.cloud, out.raw, scan.scannerOrigin, o.checker, subject)
                           : fitSphereTarget(scan.cloud, out.raw, scan.scannerOrigin, o.sphere, subject);
            if (fit) {
                out.fit = *fit;
                out.centre = fit->centre;
            } else {
                out.refusal = fit.error().message;
            }
        }
        res.picks.push_back(out);
        if (!out.refusal.empty()) {
            res.warnings.push_back(out.refusal);
            continue;
        }
        Observation ob{*si, p.target, out.centre, false};
        ob.excluded = o.exclude.count(p.target) || o.exclude.count(p.target + "@" + scan.name);
        obs.push_back(ob);
    }
    ctx.report(0.1);

    auto first = solveOnce(scans, obs, o, ctx.sub(0.1, 0.4));
    if (!first) return first.error();
    Solve solve = std::move(first).value();
    const Reposer repose = [&](const std::vector<Observation>& kept) {
        std::vector<std::optional<Eigen::Isometry3d>> poses;
        auto again = solveOnce(scans, kept, o, TaskContext{ctx.stop, {}, {}}); // quiet: a QA re-solve
        if (!again) return poses;
        for (std::size_t i = 0; i < scans.size(); ++i)
            poses.push_back(again->greedy[i] ? std::optional(again->poses[i]) : std::nullopt);
        return poses;
    };
    auto loo = leaveOneOut(obs, solve.poses, o.qa, repose);
    if (o.excludeFlagged) {
        bool any = false;
        for (std::size_t i = 0; i < obs.size(); ++i)
            if (loo[i].flagged && !obs[i].excluded) { obs[i].excluded = true; any = true; }
        if (any) {
            auto again = solveOnce(scans, obs, o, ctx.sub(0.4, 0.6));
            if (!again) return again.error();
            solve = std::move(again).value();
        }
    }
    res.adjusted = solve.network.has_value();

    // Residuals: against the adjusted target positions, or (greedy only) the mean of the observations.
    std::map<std::string, Eigen::Vector3d> world;
    if (solve.network) {
        for (const auto& [id, x] : solve.network->targets) world[id] = x;
        res.degreesOfFreedom = solve.network->degreesOfFreedom;
    } else {
        std::map<std::string, std::pair<Eigen::Vector3d, int>> acc;
        for (const auto& ob : obs)
            if (!ob.excluded && solve.greedy[ob.scan]) {
                auto& a = acc.try_emplace(ob.target, Eigen::Vector3d::Zero(), 0).first->second;
                a.first += solve.poses[ob.scan] * ob.local;
                ++a.second;
            }
        for (const auto& [id, a] : acc) world[id] = a.first / a.second;
    }
    std::map<std::string, TargetRow> rows;
    double ss = 0;
    int used = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
        const auto& ob = obs[i];
        auto& row = rows.try_emplace(ob.target, TargetRow{ob.target, 0, 0, false}).first->second;
        if (ob.excluded) row.rejected = true;
        if (!solve.greedy[ob.scan]) continue;
        ResidualRow r{ob.scan, ob.target, Eigen::Vector3d::Constant(std::nan("")), loo[i].looM, loo[i].flagged, ob.excluded};
        if (auto w = world.find(ob.target); w != world.end()) r.dM = solve.poses[ob.scan] * ob.local - w->second;
        if (!ob.excluded) {
            ++row.observations;
            row.rmsM += r.dM.squaredNorm();
            ss += r.dM.squaredNorm();
            ++used;
        }
        if (r.flagged)
            res.warnings.push_back("target " + ob.target + " in " + scans[ob.scan].name + ": leave-one-out residual " +
                                   fmt(*r.looM * 1000, 1) + " mm; wrong correspondence or bad pick?" +
                                   (ob.excluded ? " (excluded)" : ""));
        res.residuals.push_back(r);
    }
    // A target seen once fits exactly; its residual says nothing, so it stays out of the RMS.
    for (auto& [id, row] : rows) {
        if (row.observations < 2) {
            for (const auto& r : res.residuals)
                if (r.target == id && !r.excluded) { ss -= r.dM.squaredNorm(); --used; }
            row.rmsM = 0;
        } else {
            row.rmsM = std::sqrt(row.rmsM / row.observations);
        }
        res.targets.push_back(row);
    }
    res.rmsM = used > 0 ? std::sqrt(std::max(0.0, ss) / used) : 0;

    std::size_t reason = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        ScanOutcome s;
        s.name = scans[i].name;
        s.registered = solve.greedy[i].has_value();
        if (!s.registered && i > 0) s.reason = reason < solve.reasons.size() ? solve.reasons[reason++] : "";
        s.targetPose = s.worldFromScan = solve.poses[i];
        if (solve.network) s.sigma = solve.network->sigma[i];
        res.scans.push_back(s);
    }
    ctx.report(0.6);

    if (o.icp) {
        // Each scan against all the others as the targets placed them; scan 0 stays fixed.
        for (std::size_t i = 1; i < scans.size(); ++i) {
            if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "registration: cancelled");
            ScanOutcome& s = res.scans[i];
            if (!s.registered) continue;
            std::vector<IcpReference> refs;
            for (std::size_t k = 0; k < scans.size(); ++k)
                if (k != i && res.scans[k].registered) refs.push_back({&scans[k], res.scans[k].targetPose});
            auto icp = refineScan(scans[i], s.targetPose, refs, o.icpOptions,
                                  ctx.sub(0.6 + 0.4 * double(i - 1) / double(scans.size() - 1),
                                          0.6 + 0.4 * double(i) / double(scans.size() - 1)));
            if (!icp) {
                if (icp.error().code == ErrorCode::Cancelled) return icp.error();
                s.icpNote = icp.error().message;
                res.warnings.push_back(s.icpNote);
                continue;
            }
            s.icp = *icp;
            s.worldFromScan = icp->worldFromSource;
            const double moveM = (icp->worldFromSource.translation() - s.targetPose.translation()).norm();
            if (!s.sigma.known) {
                s.icpNote = "ICP: " + s.name + ": no target-solution uncertainty to compare the ICP move with";
            } else if (moveM > o.icpOptions.warnSigmaFactor * s.sigma.translationNormM() ||
                       icp->rotationRad > o.icpOptions.warnSigmaFactor * s.sigma.rotationNormRad()) {
                s.icpNote = "ICP: " + s.name + ": moved the pose " + fmt(moveM * 1000) + " mm / " +
                            fmt(icp->rotationRad * 180 / std::numbers::pi * 1000, 1) + " mdeg, more than " +
                            fmt(o.icpOptions.warnSigmaFactor, 1) + " sigma of the target solution (" +
                            fmt(s.sigma.translationNormM() * 1000) + " mm / " +
                            fmt(s.sigma.rotationNormRad() * 180 / std::numbers::pi * 1000, 1) + " mdeg)";
                res.warnings.push_back(s.icpNote);
            }
        }
    }
    ctx.report(1.0);
    return res;
}

} // namespace scantag::registration
