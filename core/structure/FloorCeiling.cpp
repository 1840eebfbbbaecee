// Floor and ceiling are the two strongest horizontal peaks of the voxel z histogram that lie a
// storey apart. Picking the strongest pair rather than the lowest and highest peaks keeps the
// outdoor ground seen through a window (below the floor) and lamps or table tops from winning:
// after voxel downsampling a peak's height is its horizontal area, and the floor, even half
// hidden by furniture, and the ceiling are the largest horizontal areas of a room.
#include "core/structure/Stages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

constexpr double kMinStoreyM = 1.8, kMaxStoreyM = 10.0;

// Least-squares plane through the points within band of z0, twice (second pass about the fit).
HorizontalPlane fitHorizontal(const Cloud& c, double z0, double band) {
    HorizontalPlane h;
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d centroid(0, 0, z0);
    for (int pass = 0; pass < 3; ++pass) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
        std::size_t count = 0;
        const double bandNow = pass == 0 ? band : 0.5 * band;
        for (const auto& pf : c.positions) {
            const Eigen::Vector3d q = pf.cast<double>() + c.origin;
            if (std::abs(n.dot(q - centroid)) > bandNow) continue;
            sum += q;
            sq += q * q.transpose();
            ++count;
        }
        if (count < 3) break;
        const Eigen::Vector3d mean = sum / double(count);
        const Eigen::Matrix3d cov = sq / double(count) - mean * mean.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
        Eigen::Vector3d normal = es.eigenvectors().col(0);
        if (normal.z() < 0) normal = -normal;
        if (normal.z() < std::cos(10.0 * M_PI / 180.0)) break; // not horizontal: keep the previous fit
        n = normal;
        centroid = mean;
        h.points = count;
        h.rmsM = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
    }
    h.normal = n;
    h.z = centroid.z();
    return h;
}

} // namespace

Status detectFloorCeiling(const Cloud& c, const StructureParams& p, StructureResult& out) {
    if (c.empty()) return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: the cloud is empty");
    float zmin = c.positions[0].z(), zmax = zmin;
    for (const auto& q : c.positions) { zmin = std::min(zmin, q.z()); zmax = std::max(zmax, q.z()); }
    const double bin = p.histogramBinM;
    const std::size_t bins = std::size_t(std::ceil((double(zmax) - zmin) / bin)) + 1;
    if (bins > 200000)
        return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: the cloud spans more than 2 km in height");
    std::vector<double> hist(bins, 0.0);
    for (const auto& q : c.positions) hist[std::size_t((q.z() - zmin) / bin)] += 1;
    // Smooth over +-1 bin so a plane straddling two bins keeps its full weight.
    std::vector<double> sm(bins, 0.0);
    for (std::size_t i = 0; i < bins; ++i)
        sm[i] = hist[i] + (i > 0 ? hist[i - 1] : 0) + (i + 1 < bins ? hist[i + 1] : 0);
    std::vector<std::size_t> peaks;
    for (std::size_t i = 0; i < bins; ++i)
        if ((i == 0 || sm[i] >= sm[i - 1]) && (i + 1 == bins || sm[i] > sm[i + 1]) && sm[i] > 0) peaks.push_back(i);
    std::sort(peaks.begin(), peaks.end(), [&](std::size_t a, std::size_t b) { return sm[a] > sm[b]; });
    if (peaks.size() > 64) peaks.resize(64);
    double best = 0;
    std::size_t lo = 0, hi = 0;
    for (std::size_t a : peaks)
        for (std::size_t b : peaks) {
            const double dz = (double(b) - double(a)) * bin;
            if (dz < kMinStoreyM || dz > kMaxStoreyM) continue;
            const double score = std::min(sm[a], sm[b]);
            if (score > best) { best = score; lo = a; hi = b; }
        }
    // A plane needs real support: at least 5% of the points in its peak.
    if (best < 0.05 * double(c.size()) / 3.0)
        return makeError(ErrorCode::Degenerate,
                         "structure: floor and ceiling: no pair of horizontal planes 1.8-10 m apart (is this a room?)");
    const double zLo = c.origin.z() + zmin + (double(lo) + 0.5) * bin;
    const double zHi = c.origin.z() + zmin + (double(hi) + 0.5) * bin;
    out.floor = fitHorizontal(c, zLo, p.planeBandM);
    out.ceiling = fitHorizontal(c, zHi, p.planeBandM);
    if (out.floor.points < 3 || out.ceiling.points < 3)
        return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: too few points to fit the planes");
    return {};
}

} // namespace scantag::structure::detail
