#include "core/registration/Icp.h"

#include "core/registration/detail/PointSearch.h"

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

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

Result<IcpResult> icpPointToPlane(const IcpCloud& source, const Eigen::Isometry3d& init, const IcpCloud& target,
                                  const IcpOptions& o, const TaskContext& ctx) {
    if (source.points.size() < 6 || target.points.size() < 6)
        return makeError(ErrorCode::InvalidArgument, "ICP: the source or the target has fewer than 6 points");
    if (!(o.maxCorrespondenceM > 0) || !(o.tukeyM > 0) || o.maxIterations < 1)
        return makeError(ErrorCode::InvalidArgument, "ICP: correspondence distance, kernel and iterations must be positive");
    const detail::KdIndex index(target.points);
    std::vector<Eigen::Vector3f> estimated;
    const std::vector<Eigen::Vector3f>* normals = &target.normals;
    if (target.normals.size() != target.points.size()) {
        if (!detail::estimateNormals(target.points, index, o.normalNeighbours, (target.viewpoint - target.origin).cast<float>(),
                                     estimated, ctx.sub(0, 0.2)))
            return makeError(ErrorCode::Cancelled, "ICP: cancelled");
        normals = &estimated;
    }
    // Work in the target's float frame: world = target.origin + x. Source points map through
    // local(T) = (T translated by the origins), kept in double.
    Eigen::Isometry3d toTarget = Eigen::Translation3d(-target.origin) * init * Eigen::Translation3d(source.origin);
    const float maxD2 = float(o.maxCorrespondenceM * o.maxCorrespondenceM);

    IcpResult res;
    res.sourcePoints = source.points.size();
    res.targetPoints = target.points.size();
    Normal6 last;
    for (int it = 0; it < o.maxIterations; ++it) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "ICP: cancelled");
        const Eigen::Matrix3f rf = toTarget.linear().cast<float>();
        const Eigen::Vector3f tf = toTarget.translation().cast<float>();
        last = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, source.points.size(), 2048), Normal6{},
            [&](const tbb::blocked_range<std::size_t>& r, Normal6 acc) {
                for (std::size_t i = r.begin(); i < r.end(); ++i) {
                    const Eigen::Vector3f q = rf * source.points[i] + tf;
                    std::uint32_t j;
                    float d2;
                    if (!index.nearestWithin(q, maxD2, j, d2)) continue;
                    const Eigen::Vector3f& n = (*normals)[j];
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
        ctx.report(0.2 + 0.8 * double(it + 1) / o.maxIterations);
        if (step.tail<3>().norm() < o.convergenceM && step.head<3>().norm() < o.convergenceRad) {
            res.converged = true;
            break;
        }
    }
    res.worldFromSource = Eigen::Translation3d(target.origin) * toTarget * Eigen::Translation3d(-source.origin);
    res.fitness = double(last.pairs) / double(source.points.size());
    res.inlierRmseM = last.pairs ? std::sqrt(last.sumD2 / double(last.pairs)) : 0;
    res.planeRmseM = last.inliers ? std::sqrt(last.sumR2 / double(last.inliers)) : 0;
    res.shiftM = (res.worldFromSource.translation() - init.translation()).norm();
    res.rotationRad = Eigen::AngleAxisd(res.worldFromSource.linear() * init.linear().transpose()).angle();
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

ParameterSet icpParameters() {
    return ParameterSet("icp",
                        {ParamSpec::real("voxel_m", "Voxel size", "m", 0.02, 0.0, 0.5, "Down-sampling of both clouds; 0 keeps all"),
                         ParamSpec::integer("normal_neighbours", "Normal neighbours", "", 12, 3, 100),
                         ParamSpec::real("max_correspondence_m", "Maximum pair distance", "m", 0.05, 0.001, 5.0,
                                         "Farther pairs are outside the overlap"),
                         ParamSpec::real("tukey_m", "Robust cut-off", "m", 0.02, 0.0005, 1.0),
                         ParamSpec::integer("max_iterations", "Maximum iterations", "", 30, 1, 1000),
                         ParamSpec::real("warn_sigma_factor", "Warning factor", "x sigma", 3.0, 0.1, 100.0,
                                         "Warn when ICP moves a pose more than this multiple of its target-solution sigma")});
}

IcpOptions icpOptionsFrom(const ParameterSet& p) {
    IcpOptions o;
    o.voxelM = p.getDouble("voxel_m");
    o.normalNeighbours = int(p.getInt("normal_neighbours"));
    o.maxCorrespondenceM = p.getDouble("max_correspondence_m");
    o.tukeyM = p.getDouble("tukey_m");
    o.maxIterations = int(p.getInt("max_iterations"));
    return o;
}

} // namespace scantag::registration
