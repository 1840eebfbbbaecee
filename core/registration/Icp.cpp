#include "core/registration/Icp.h"

#include "core/params/ParamTable.h"

#include "core/registration/detail/PointSearch.h"

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <utility>

namespace scantag::registration {

namespace {

struct Normal6 {
    Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t pairs = 0, inliers = 0;
    double sumD2 = 0, sumR2 = 0;
    Normal6& operator+=(const Normal6& o) {
        h += o.h; g += o.g; pairs += o.pairs; inliers += o.inliers; sumD2 += o.sumD2; sumR2 += o.sumR2;
        return *this;
    }
};

Eigen::Isometry3d expSe3Small(const Eigen::Matrix<double, 6, 1>& x) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d w = x.head<3>();
    const double a = w.norm();
    if (a > 0) t.linear() = Eigen::AngleAxisd(a, w / a).toRotationMatrix();
    t.translation() = x.tail<3>();
    return t;
}

} // namespace

namespace {

// Target normals on demand: a subsampled source only ever meets a fraction of a dense target, so
// estimating all of them up front would cost more than the ICP itself. A state byte per point makes
// the first reader the writer; a reader that loses the race computes its own copy (same value).
class LazyNormals {
public:
    LazyNormals(const IcpCloud& target, const detail::KdIndex& index, int k)
        : target_(target), index_(index), k_(k), viewpoint_((target.viewpoint - target.origin).cast<float>()) {
        if (target.normals.size() != target.points.size()) {
            store_.resize(target.points.size());
            state_ = std::make_unique<std::atomic<std::uint8_t>[]>(target.points.size());
        }
    }
    Eigen::Vector3f operator()(std::uint32_t j) const {
        if (!state_) return target_.normals[j];
        auto& st = state_[j];
        if (st.load(std::memory_order_acquire) == 2) return store_[j];
        const Eigen::Vector3f n = detail::pointNormal(target_.points, index_, k_, viewpoint_, j);
        std::uint8_t expected = 0;
        if (st.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
            store_[j] = n;
            st.store(2, std::memory_order_release);
        }
        return n;
    }

private:
    const IcpCloud& target_;
    const detail::KdIndex& index_;
    int k_;
    Eigen::Vector3f viewpoint_;
    mutable std::vector<Eigen::Vector3f> store_;
    std::unique_ptr<std::atomic<std::uint8_t>[]> state_;
};

constexpr std::uint32_t kNoMatch = 0xffffffffu;

// One source point per voxel (the first in it): real points, so their noise is the scan's own.
std::vector<std::uint32_t> sampleSource(const IcpCloud& source, double voxelM) {
    if (voxelM <= 0) return {};
    return detail::voxelDownsample(source.points, float(voxelM)).sourceOfPoint;
}

} // namespace

Result<IcpResult> icpPointToPlane(const IcpCloud& source, const Eigen::Isometry3d& init, const IcpCloud& target,
                                  const IcpOptions& o, const TaskContext& ctx) {
    if (source.points.size() < 6 || target.points.size() < 6)
        return makeError(ErrorCode::InvalidArgument, "ICP: the source or the target has fewer than 6 points");
    if (!(o.maxCorrespondenceM > 0) || !(o.tukeyM > 0) || o.maxIterations < 1)
        return makeError(ErrorCode::InvalidArgument, "ICP: correspondence distance, kernel and iterations must be positive");
    const detail::KdIndex index(target.points);
    const LazyNormals normals(target, index, o.normalNeighbours);
    if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "ICP: cancelled");
    // Coarse to fine: a quarter of the iterations on a sparser sample get most of the way for little.
    const std::vector<std::uint32_t> fine = sampleSource(source, o.sourceSampleM);
    const std::vector<std::uint32_t> coarse = o.maxIterations >= 8 ? sampleSource(source, 2 * o.sourceSampleM) : std::vector<std::uint32_t>{};
    const int coarseIterations = coarse.empty() ? 0 : o.maxIterations / 4;
    // Work in the target's float frame: world = target.origin + x. Source points map through
    // local(T) = (T translated by the origins), kept in double.
    Eigen::Isometry3d toTarget = Eigen::Translation3d(-target.origin) * init * Eigen::Translation3d(source.origin);
    const float maxD2 = float(o.maxCorrespondenceM * o.maxCorrespondenceM);

    IcpResult res;
    res.sourcePoints = source.points.size();
    res.targetPoints = target.points.size();
    res.pairedPoints = fine.empty() ? source.points.size() : fine.size();
    // The last match of each paired point bounds the next search: the nearest point is at most as far
    // as the old one, which prunes most of the kd-tree descent once the pose settles.
    std::vector<std::uint32_t> match;
    Normal6 last;
    for (int it = 0; it < o.maxIterations; ++it) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "ICP: cancelled");
        const std::vector<std::uint32_t>& sample = it < coarseIterations ? coarse : fine;
        const std::size_t count = sample.empty() ? source.points.size() : sample.size();
        if (it == 0 || it == coarseIterations) match.assign(count, kNoMatch);
        const Eigen::Matrix3f rf = toTarget.linear().cast<float>();
        const Eigen::Vector3f tf = toTarget.translation().cast<float>();
        last = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, count, 2048), Normal6{},
            [&](const tbb::blocked_range<std::size_t>& r, Normal6 acc) {
                for (std::size_t s = r.begin(); s < r.end(); ++s) {
                    const std::size_t i = sample.empty() ? s : sample[s];
                    const Eigen::Vector3f q = rf * source.points[i] + tf;
                    float bound = maxD2;
                    if (match[s] != kNoMatch) bound = std::min(maxD2, (q - target.points[match[s]]).squaredNorm() * 1.0001f + 1e-12f);
                    std::uint32_t j;
                    float d2;
                    if (!index.nearestWithin(q, bound, j, d2)) { match[s] = kNoMatch; continue; }
                    match[s] = j;
                    const Eigen::Vector3f n = normals(j);
                    if (n.isZero()) continue;
                    ++acc.pairs;
                    acc.sumD2 += d2;
                    const double res1 = n.dot(q - target.points[j]);
                    const double w = detail::tukeyWeight(res1, o.tukeyM);
                    if (w == 0) continue;
                    ++acc.inliers;
                    acc.sumR2 += res1 * res1;
                    Eigen::Matrix<double, 6, 1> jac;
                    jac.head<3>() = q.cast<double>().cross(n.cast<double>());
                    jac.tail<3>() = n.cast<double>();
                    acc.h.noalias() += w * jac * jac.transpose();
                    acc.g.noalias() += w * res1 * jac;
                }
                return acc;
            },
            [](Normal6 a, const Normal6& b) { return a += b; });
        if (last.inliers < 6) return makeError(ErrorCode::Degenerate, "ICP: fewer than 6 correspondences in the overlap");
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(last.h);
        if (es.eigenvalues()(0) <= 1e-9 * es.eigenvalues()(5))
            return makeError(ErrorCode::Degenerate, "ICP: the overlap does not constrain all six degrees of freedom");
        const Eigen::Matrix<double, 6, 1> step = -last.h.ldlt().solve(last.g);
        toTarget = expSe3Small(step) * toTarget;
        res.iterations = it + 1;
        ctx.report(0.9 * double(it + 1) / o.maxIterations);
        if (it >= coarseIterations && step.tail<3>().norm() < o.convergenceM && step.head<3>().norm() < o.convergenceRad) {
            res.converged = true;
            break;
        }
    }
    res.worldFromSource = Eigen::Translation3d(target.origin) * toTarget * Eigen::Translation3d(-source.origin);
    std::size_t pairs = last.pairs;
    double sumD2 = last.sumD2;
    if (!fine.empty()) {
        // Overlap and RMSE of every source point at the final pose, as a full-resolution run reports them.
        const Eigen::Matrix3f rf = toTarget.linear().cast<float>();
        const Eigen::Vector3f tf = toTarget.translation().cast<float>();
        const auto all = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, source.points.size(), 4096), std::pair<std::size_t, double>{0, 0.0},
            [&](const tbb::blocked_range<std::size_t>& r, std::pair<std::size_t, double> acc) {
                for (std::size_t i = r.begin(); i < r.end(); ++i) {
                    std::uint32_t j;
                    float d2;
                    if (index.nearestWithin(rf * source.points[i] + tf, maxD2, j, d2)) { ++acc.first; acc.second += d2; }
                }
                return acc;
            },
            [](auto a, const auto& b) { return std::pair<std::size_t, double>{a.first + b.first, a.second + b.second}; });
        pairs = all.first;
        sumD2 = all.second;
    }
    res.fitness = double(pairs) / double(source.points.size());
    res.inlierRmseM = pairs ? std::sqrt(sumD2 / double(pairs)) : 0;
    res.planeRmseM = last.inliers ? std::sqrt(last.sumR2 / double(last.inliers)) : 0;
    res.shiftM = (res.worldFromSource.translation() - init.translation()).norm();
    res.rotationRad = Eigen::AngleAxisd(res.worldFromSource.linear() * init.linear().transpose()).angle();
    ctx.report(1.0);
    return res;
}

Result<IcpResult> refineScan(const Scan& source, const Eigen::Isometry3d& init, const std::vector<IcpReference>& refs,
                             const IcpOptions& o, const TaskContext& ctx) {
    if (refs.empty()) return makeError(ErrorCode::InvalidArgument, "ICP: " + source.name + ": no reference scans");
    IcpCloud src;
    src.origin = source.cloud.origin;
    src.points = detail::voxelDownsample(source.cloud.positions, float(o.voxelM)).points;
    IcpCloud tgt;
    tgt.origin = refs.front().worldFromScan * refs.front().scan->cloud.origin;
    std::vector<Eigen::Vector3f> world;
    // Normals are estimated per reference, so each is oriented towards its own scanner.
    for (const IcpReference& ref : refs) {
        const Scan* r = ref.scan;
        auto ds = detail::voxelDownsample(r->cloud.positions, float(o.voxelM));
        const detail::KdIndex idx(ds.points);
        std::vector<Eigen::Vector3f> n;
        if (!detail::estimateNormals(ds.points, idx, o.normalNeighbours, (r->scannerOrigin - r->cloud.origin).cast<float>(), n,
                                     TaskContext{ctx.stop, {}, ctx.log}))
            return makeError(ErrorCode::Cancelled, "ICP: cancelled");
        const Eigen::Isometry3d toTgt = Eigen::Translation3d(-tgt.origin) * ref.worldFromScan * Eigen::Translation3d(r->cloud.origin);
        const Eigen::Matrix3f rf = toTgt.linear().cast<float>();
        const Eigen::Vector3f tf = toTgt.translation().cast<float>();
        for (std::size_t i = 0; i < ds.points.size(); ++i) {
            tgt.points.push_back(rf * ds.points[i] + tf);
            tgt.normals.push_back(rf * n[i]);
        }
    }
    auto res = icpPointToPlane(src, init, tgt, o, ctx);
    if (!res) return Error{res.error().code, "ICP: " + source.name + ": " + res.error().message.substr(5)};
    return res;
}

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using O = IcpOptions;
    static const ParamTable t = ParamTable("icp")
        .add(P::real("voxel_m", "Voxel size", "m", 0.02, 0.0, 0.5, "Down-sampling of both clouds; 0 keeps all"), &O::voxelM)
        .add(P::integer("normal_neighbours", "Normal neighbours", "", 12, 3, 100), &O::normalNeighbours)
        .add(P::real("max_correspondence_m", "Maximum pair distance", "m", 0.05, 0.001, 5.0,
                     "Farther pairs are outside the overlap"),
             &O::maxCorrespondenceM)
        .add(P::real("tukey_m", "Robust cut-off", "m", 0.02, 0.0005, 1.0), &O::tukeyM)
        .add(P::integer("max_iterations", "Maximum iterations", "", 30, 1, 1000), &O::maxIterations)
        .add(P::real("warn_sigma_factor", "Warning factor", "x sigma", 3.0, 0.1, 100.0,
                     "Warn when ICP moves a pose more than this multiple of its target-solution sigma"),
             &O::warnSigmaFactor);
    return t;
}
} // namespace

IcpOptions::IcpOptions() { table().defaults(*this); }

ParameterSet icpParameters() { return table().parameters(); }

IcpOptions icpOptionsFrom(const ParameterSet& p) { return table().read<IcpOptions>(p); }

} // namespace scantag::registration
