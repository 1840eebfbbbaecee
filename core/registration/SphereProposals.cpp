#include "core/registration/SphereProposals.h"

#include "core/params/ParamTable.h"
#include "core/registration/TargetFit.h"

#include "core/registration/detail/PointSearch.h"
#include "core/registration/detail/SphereModel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace scantag::registration {

namespace {

std::uint64_t cellKey(const Eigen::Vector3d& p, double cell) {
    auto c = [&](double v) { return std::uint64_t(std::int64_t(std::floor(v / cell)) + (1 << 20)) & 0x1fffff; };
    return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

} // namespace

Result<std::vector<SphereProposal>> proposeSphereTargets(const Scan& scan, const ProposalOptions& o, const TaskContext& ctx) {
    if (!(o.radiusM > 0) || !(o.voxelM > 0) || o.voxelM > o.radiusM)
        return makeError(ErrorCode::InvalidArgument, "sphere proposals: " + scan.name + ": need 0 < voxel <= radius");
    const Cloud& cloud = scan.cloud;
    const Eigen::Vector3f viewF = (scan.scannerOrigin - cloud.origin).cast<float>();
    const auto ds = detail::voxelDownsample(cloud.positions, float(o.voxelM));
    const auto& pts = ds.points;
    ctx.report(0.1);
    const detail::KdIndex index(pts);
    std::vector<Eigen::Vector3f> normals;
    if (!detail::estimateNormals(pts, index, o.normalNeighbours, viewF, normals, ctx.sub(0.1, 0.5)))
        return makeError(ErrorCode::Cancelled, "sphere proposals: " + scan.name + ": cancelled");

    // Votes: a normal towards the scanner means the centre lies one radius behind the surface.
    const double cell = o.radiusM / 3;
    std::unordered_map<std::uint64_t, std::pair<Eigen::Vector3d, int>> votes;
    votes.reserve(pts.size() / 4);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (normals[i].isZero()) continue;
        const Eigen::Vector3d c = (pts[i] - float(o.radiusM) * normals[i]).cast<double>();
        auto& v = votes.try_emplace(cellKey(c, cell), Eigen::Vector3d::Zero(), 0).first->second;
        v.first += c;
        ++v.second;
    }
    std::vector<std::pair<int, Eigen::Vector3d>> seeds;
    const int minVotes = std::max(8, o.minSupport / 3);
    for (const auto& [k, v] : votes)
        if (v.second >= minVotes) seeds.emplace_back(v.second, v.first / double(v.second));
    std::sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    ctx.report(0.6);

    const Eigen::Vector3d view = scan.scannerOrigin - cloud.origin;
    std::vector<SphereProposal> out;
    std::vector<std::pair<std::uint32_t, float>> nb;
    std::vector<Eigen::Vector3d> local;
    constexpr int kSectors = 12;
    for (std::size_t s = 0; s < seeds.size(); ++s) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "sphere proposals: " + scan.name + ": cancelled");
        Eigen::Vector3d c = seeds[s].second;
        bool dup = false;
        for (const auto& p : out) dup = dup || (p.centre - cloud.origin - c).norm() < o.radiusM;
        if (dup) continue;
        index.radius(c.cast<float>(), float(2 * o.radiusM), nb);
        if (nb.size() < std::size_t(o.minSupport)) continue;
        local.clear();
        for (const auto& [i, d2] : nb) local.push_back(pts[i].cast<double>());
        const auto ref = detail::refineSphere(local, c, o.radiusM, 2 * o.inlierBandM, 20, view);
        c = ref.centre;
        // Consensus on the refined centre.
        std::size_t support = 0, inside = 0;
        const Eigen::Vector3d axis = (c - view).normalized();
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        bool sector[kSectors] = {};
        for (const auto& [i, d2] : nb) {
            const Eigen::Vector3d q = pts[i].cast<double>() - c;
            const double d = q.norm();
            if (d < o.radiusM - 2 * o.inlierBandM) ++inside;
            if (std::abs(d - o.radiusM) > o.inlierBandM) continue;
            // On a sphere the surface normal is radial; a plane or an edge that merely passes through
            // the band has its own normals and gives no support.
            if (d <= 0 || std::abs(normals[i].cast<double>().dot(q) / d) < 0.85) continue;
            ++support;
            // Only the outer ring of the visible disc tells a sphere from a plane touching it, a
            // cylinder or an edge: it must be covered all round.
            if (std::hypot(q.dot(e1), q.dot(e2)) < 0.6 * o.radiusM) continue;
            const double ang = std::atan2(q.dot(e2), q.dot(e1)) + std::numbers::pi;
            sector[std::min(kSectors - 1, int(ang / (2 * std::numbers::pi) * kSectors))] = true;
        }
        const double coverage = double(std::count(sector, sector + kSectors, true)) / kSectors;
        if (support < std::size_t(o.minSupport) || coverage < o.minCoverage ||
            double(inside) > o.maxInsideFraction * double(support) || ref.rmsM > o.maxRmsM)
            continue;
        if ((c - view).norm() - ref.meanRangeM < 0.25 * o.radiusM) continue; // concave: seen from inside
        SphereProposal p;
        p.centre = c + cloud.origin;
        p.support = support;
        p.coverage = coverage;
        p.rmsM = ref.rmsM;
        p.score = coverage * std::max(0.0, 1.0 - ref.rmsM / o.maxRmsM);
        out.push_back(p);
        if (int(out.size()) >= o.maxCandidates) break;
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
    ctx.report(1.0);
    return out;
}

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using O = ProposalOptions;
    static const ParamTable t = ParamTable("sphere_proposals")
        .add(P::real("voxel_m", "Voxel size", "m", 0.01, 0.001, 0.1, "Down-sampling before voting"), &O::voxelM)
        .add(P::integer("normal_neighbours", "Normal neighbours", "", 12, 5, 100), &O::normalNeighbours)
        .add(P::real("inlier_band_m", "Inlier band", "m", 0.006, 0.0005, 0.05), &O::inlierBandM)
        .add(P::integer("min_support", "Minimum support", "points", 30, 5, 100000), &O::minSupport)
        .add(P::real("min_coverage", "Minimum cap coverage", "", 0.75, 0.0, 1.0), &O::minCoverage)
        .add(P::real("max_rms_m", "Maximum RMS", "m", 0.006, 0.0001, 0.1), &O::maxRmsM)
        .add(P::integer("max_candidates", "Maximum candidates", "", 50, 1, 10000), &O::maxCandidates);
    return t;
}
} // namespace

ProposalOptions::ProposalOptions() : radiusM(SphereFitOptions().radiusM) { table().defaults(*this); }

ParameterSet proposalParameters() { return table().parameters(); }

ProposalOptions proposalOptionsFrom(const ParameterSet& p, const ParameterSet& targetFit) {
    ProposalOptions o = table().read<ProposalOptions>(p);
    o.radiusM = sphereFitOptionsFrom(targetFit).radiusM;
    return o;
}

} // namespace scantag::registration
