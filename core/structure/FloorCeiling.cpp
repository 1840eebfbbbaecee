// Floor and ceiling are the two strongest horizontal peaks of the voxel z histogram that lie a
// storey apart. Picking the strongest pair rather than the lowest and highest peaks keeps the
// outdoor ground seen through a window (below the floor) and lamps or table tops from winning:
// after voxel downsampling a peak's height is its horizontal area, and the floor, even half
// hidden by furniture, and the ceiling are the largest horizontal areas of a room.
#include "core/structure/Stages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>

namespace scantag::structure::detail {

namespace {

constexpr double kMinStoreyM = 1.8, kMaxStoreyM = 10.0;

// Least-squares plane through the points within band of z0, then again about each fit. A plane
// that is not level (an unlevelled rig) meets the first, level band only in a strip, and each
// pass takes in more of it: the passes go on while the normal still turns, with the full band,
// and the last two use half of it.
HorizontalPlane fitHorizontal(const Cloud& c, double z0, double band) {
    HorizontalPlane h;
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d centroid(0, 0, z0);
    constexpr int kMaxPasses = 12;
    for (int pass = 0, narrow = 0; pass < kMaxPasses && narrow < 3; ++pass) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
        std::size_t count = 0;
        const double bandNow = narrow > 0 ? 0.5 * band : band;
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
        // Settled (turned by less than 0.01 degrees), or out of passes for the full band.
        if (narrow > 0 || normal.dot(n) > std::cos(1e-2 * M_PI / 180.0) || pass + 3 >= kMaxPasses) ++narrow;
        n = normal;
        centroid = mean;
        h.points = count;
        h.rmsM = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
    }
    h.normal = n;
    h.z = centroid.z();
    h.centroidXY = centroid.head<2>();
    return h;
}

struct Histogram {
    float zmin = 0;
    double bin = 0.01;
    std::vector<double> smooth;
    std::vector<std::size_t> peaks; // strongest first
    double zOf(const Cloud& c, std::size_t i) const { return c.origin.z() + zmin + (double(i) + 0.5) * bin; }
};

template <typename Keep>
std::optional<Histogram> histogram(const Cloud& c, double bin, Keep keep) {
    Histogram h;
    h.bin = bin;
    bool any = false;
    float zmax = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (!keep(i)) continue;
        const float z = c.positions[i].z();
        if (!any) { h.zmin = zmax = z; any = true; }
        h.zmin = std::min(h.zmin, z);
        zmax = std::max(zmax, z);
    }
    if (!any) return std::nullopt;
    const std::size_t bins = std::size_t(std::ceil((double(zmax) - h.zmin) / bin)) + 1;
    if (bins > 200000) return std::nullopt;
    std::vector<double> raw(bins, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i)
        if (keep(i)) raw[std::min(bins - 1, std::size_t((c.positions[i].z() - h.zmin) / bin))] += 1;
    // Smooth over +-1 bin so a plane straddling two bins keeps its full weight.
    h.smooth.assign(bins, 0.0);
    for (std::size_t i = 0; i < bins; ++i) h.smooth[i] = raw[i] + (i > 0 ? raw[i - 1] : 0) + (i + 1 < bins ? raw[i + 1] : 0);
    for (std::size_t i = 0; i < bins; ++i)
        if ((i == 0 || h.smooth[i] >= h.smooth[i - 1]) && (i + 1 == bins || h.smooth[i] > h.smooth[i + 1]) && h.smooth[i] > 0)
            h.peaks.push_back(i);
    std::sort(h.peaks.begin(), h.peaks.end(), [&](std::size_t a, std::size_t b) { return h.smooth[a] > h.smooth[b]; });
    if (h.peaks.size() > 64) h.peaks.resize(64);
    return h;
}

} // namespace

Status detectFloorCeiling(const Cloud& c, const std::vector<Eigen::Vector3d>& scanners, const StructureParams& p,
                          StructureResult& out) {
    if (c.empty()) return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: the cloud is empty");
    auto h = histogram(c, p.histogramBinM, [](std::size_t) { return true; });
    if (!h) return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: the cloud spans more than 2 km in height");
    double sLo = 1e300, sHi = -1e300;
    for (const auto& s : scanners) { sLo = std::min(sLo, s.z()); sHi = std::max(sHi, s.z()); }
    // A plane needs real support: at least 5% of the points in its peak (smoothed over 3 bins).
    const double minSupport = 0.05 * double(c.size()) / 3.0;
    double best = 0;
    std::size_t lo = 0, hi = 0;
    for (std::size_t a : h->peaks)
        for (std::size_t b : h->peaks) {
            const double za = h->zOf(c, a), zb = h->zOf(c, b), dz = zb - za;
            if (dz < kMinStoreyM || dz > kMaxStoreyM) continue;
            if (!scanners.empty() && !(za < sLo - 0.2 && zb > sHi + 0.2)) continue;
            // Strongest ceiling first (nothing above it competes), then the strongest floor.
            const double score = h->smooth[b] * 1e12 + h->smooth[a];
            if (std::min(h->smooth[a], h->smooth[b]) >= minSupport && score > best) { best = score; lo = a; hi = b; }
        }
    if (best == 0 && !scanners.empty()) // scanner heights unusable (e.g. unknown origins): strongest pair
        for (std::size_t a : h->peaks)
            for (std::size_t b : h->peaks) {
                const double dz = h->zOf(c, b) - h->zOf(c, a);
                if (dz < kMinStoreyM || dz > kMaxStoreyM) continue;
                const double score = std::min(h->smooth[a], h->smooth[b]);
                if (score >= minSupport && score > best) { best = score; lo = a; hi = b; }
            }
    if (best == 0)
        return makeError(ErrorCode::Degenerate,
                         "structure: floor and ceiling: no pair of horizontal planes 1.8-10 m apart (is this a room?)");
    out.floor = fitHorizontal(c, h->zOf(c, lo), p.planeBandM);
    out.ceiling = fitHorizontal(c, h->zOf(c, hi), p.planeBandM);
    if (out.floor.points < 3 || out.ceiling.points < 3)
        return makeError(ErrorCode::Degenerate, "structure: floor and ceiling: too few points to fit the planes");
    return {};
}

bool refineFloorInside(const Cloud& c, const std::vector<Eigen::Vector3d>& scanners, const StructureParams& p,
                       StructureResult& out) {
    double sLo = out.ceiling.z - 0.2;
    for (const auto& s : scanners) sLo = std::min(sLo, s.z() - 0.2);
    std::vector<std::uint8_t> inside(c.size(), 0);
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3d q = c.pointD(i);
        inside[i] = q.z() < sLo && signedDistanceInside(out.polygon, q.head<2>()) > 0.1;
    }
    auto h = histogram(c, p.histogramBinM, [&](std::size_t i) { return inside[i] != 0; });
    if (!h || h->peaks.empty()) return false;
    const double z = h->zOf(c, h->peaks.front());
    if (std::abs(z - out.floor.z) <= p.planeBandM || out.ceiling.z - z < kMinStoreyM) return false;
    out.floor = fitHorizontal(c, z, p.planeBandM);
    return true;
}

} // namespace scantag::structure::detail
