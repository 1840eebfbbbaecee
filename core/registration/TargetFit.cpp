#include "core/registration/TargetFit.h"

#include "core/params/ParamTable.h"

#include "core/registration/detail/PlateFit.h"
#include "core/registration/detail/PointSearch.h"
#include "core/registration/detail/SphereModel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace scantag::registration {

using detail::mm;
using detail::otsu;
using detail::PlaneFit;
using detail::pointsNear;
using detail::robustPlane;

namespace {

Error refuse(const std::string& subject, const std::string& why) {
    return Error{ErrorCode::Degenerate, "target fit: " + subject + ": " + why};
}

} // namespace

Result<TargetFit> fitSphereTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                  const SphereFitOptions& o, const std::string& subject) {
    if (!(o.radiusM > 0) || !(o.neighbourhoodFactor > 1) || !(o.tukeyM > 0))
        return makeError(ErrorCode::InvalidArgument, "target fit: " + subject + ": radius, neighbourhood and cut-off must be positive");
    const double searchM = o.neighbourhoodFactor * o.radiusM;
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t i : pointsNear(cloud, click, searchM)) pts.push_back(cloud.pointD(i));
    if (pts.size() < std::size_t(std::max(o.minPoints, 3)))
        return refuse(subject, "too few points near the click (" + std::to_string(pts.size()) + " within " + mm(searchM) +
                                   ", need " + std::to_string(o.minPoints) + ")");

    // Known-radius RANSAC for the seed: the neighbourhood also holds the wall or stand behind the
    // sphere, so starting Gauss-Newton from the click can lock onto the mount.
    std::mt19937_64 rng(0x5eed ^ pts.size());
    std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
    const double band = 0.5 * o.tukeyM;
    Eigen::Vector3d best = click;
    std::size_t bestCount = 0;
    for (int it = 0; it < 300; ++it) {
        const auto& a = pts[pick(rng)];
        const auto& b = pts[pick(rng)];
        const auto& c = pts[pick(rng)];
        Eigen::Vector3d centre;
        if (!detail::sphereThrough3(a, b, c, o.radiusM, scannerOrigin, centre)) continue;
        if ((centre - click).norm() > searchM) continue;
        std::size_t count = 0;
        for (const auto& p : pts) count += std::abs((p - centre).norm() - o.radiusM) < band;
        if (count > bestCount) { bestCount = count; best = centre; }
    }
    if (bestCount < 3) return refuse(subject, "no sphere of radius " + mm(o.radiusM) + " among the points near the click");
    const auto ref = detail::refineSphere(pts, best, o.radiusM, o.tukeyM, o.maxIterations, scannerOrigin);

    TargetFit fit;
    fit.centre = ref.centre;
    fit.rmsM = ref.rmsM;
    fit.pointsUsed = ref.inliers;
    fit.shiftM = (ref.centre - click).norm();
    if (ref.inliers < std::size_t(o.minPoints))
        return refuse(subject, "too few points on the sphere (" + std::to_string(ref.inliers) + ", need " +
                                   std::to_string(o.minPoints) + ")");
    if (ref.rmsM > o.maxRmsM) return refuse(subject, "fit RMS " + mm(ref.rmsM) + " exceeds " + mm(o.maxRmsM));
    // A patch of flat wall can pass the checks above with a sphere tangent to it (a cap a few
    // centimetres wide stays within the noise band), but a real sphere's visible cap is curved:
    // its points stand well off their best plane.
    if (const double planeRms = detail::planeRmsOfShell(pts, ref.centre, o.radiusM, o.tukeyM); planeRms < 0.1 * o.radiusM)
        return refuse(subject, "the points near the click are planar (" + mm(planeRms) + " RMS from a plane), not a sphere");
    // The scanner sees the front cap, so the centre lies beyond the surface points it fitted.
    if ((ref.centre - scannerOrigin).norm() - ref.meanRangeM < 0.25 * o.radiusM)
        return refuse(subject, "the fitted centre is on the scanner's side of the surface (not a sphere facing the scanner)");
    if (fit.shiftM > searchM) return refuse(subject, "the fitted centre is " + mm(fit.shiftM) + " from the click");
    return fit;
}

Result<TargetFit> fitDiscTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                const DiscFitOptions& o, const std::string& subject) {
    if (!cloud.hasIntensity())
        return makeError(ErrorCode::InvalidArgument, "target fit: " + subject + ": the scan has no intensity; a disc target needs it");
    if (!(o.discRadiusM > 0) || !(o.neighbourhoodM > o.discRadiusM))
        return makeError(ErrorCode::InvalidArgument, "target fit: " + subject + ": the neighbourhood must exceed the disc radius");
    const auto near = pointsNear(cloud, click, o.neighbourhoodM);
    if (near.size() < std::size_t(o.minPoints))
        return refuse(subject, "too few points near the click (" + std::to_string(near.size()) + ", need " +
                                   std::to_string(o.minPoints) + ")");
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t i : near) pts.push_back(cloud.pointD(i));
    const PlaneFit plane = robustPlane(pts, 0.02);
    if (plane.inliers.size() < std::size_t(o.minPoints))
        return refuse(subject, "too few points on the target plate (" + std::to_string(plane.inliers.size()) + ")");
    if (plane.rmsM > o.maxPlaneRmsM) return refuse(subject, "plate plane RMS " + mm(plane.rmsM) + " exceeds " + mm(o.maxPlaneRmsM));

    // In-plane coordinates around the click's projection.
    Eigen::Vector3d n = plane.normal;
    if (n.dot(scannerOrigin - plane.point) < 0) n = -n;
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    const Eigen::Vector3d base = click - n * n.dot(click - plane.point);
    std::vector<Eigen::Vector3f> uv; // z = 0 so the 3-D index serves in the plane
    std::vector<float> inten;
    for (std::size_t k : plane.inliers) {
        const Eigen::Vector3d d = pts[k] - base;
        uv.emplace_back(float(d.dot(e1)), float(d.dot(e2)), 0.f);
        inten.push_back(cloud.intensity[near[k]]);
    }
    const double thr = otsu(inten);
    std::vector<Eigen::Vector3f> bright, dark;
    for (std::size_t i = 0; i < uv.size(); ++i) (inten[i] > thr ? bright : dark).push_back(uv[i]);
    if (bright.size() < 10 || dark.size() < 10)
        return refuse(subject, "no bright disc on a dark plate near the click (" + std::to_string(bright.size()) + " bright, " +
                                   std::to_string(dark.size()) + " dark points)");

    // Edge samples: midpoints of bright points and their nearest dark point, when that pair straddles
    // the edge (closer than three typical spacings).
    const detail::KdIndex darkIndex(dark), brightIndex(bright);
    std::vector<float> spacing;
    for (std::size_t i = 0; i < bright.size(); i += std::max<std::size_t>(1, bright.size() / 200)) {
        std::uint32_t idx[2];
        float d2[2];
        if (brightIndex.knn(bright[i], 2, idx, d2) == 2) spacing.push_back(std::sqrt(d2[1]));
    }
    std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
    const float maxPair = 3.0f * spacing[spacing.size() / 2];
    std::vector<Eigen::Vector2d> edge;
    for (const auto& b : bright) {
        std::uint32_t idx;
        float d2;
        if (darkIndex.nearest(b, idx, d2) && std::sqrt(d2) < maxPair)
            edge.push_back(((b + dark[idx]) * 0.5f).head<2>().cast<double>());
    }
    if (edge.size() < 8) return refuse(subject, "the disc edge has too few samples (" + std::to_string(edge.size()) + ")");

    // Kasa's algebraic circle, then geometric Gauss-Newton with Tukey weights.
    Eigen::MatrixXd a(Eigen::Index(edge.size()), 3);
    Eigen::VectorXd rhs(Eigen::Index(edge.size()));
    for (std::size_t i = 0; i < edge.size(); ++i) {
        a.row(Eigen::Index(i)) << edge[i].x(), edge[i].y(), 1.0;
        rhs(Eigen::Index(i)) = edge[i].squaredNorm();
    }
    const Eigen::Vector3d sol = a.colPivHouseholderQr().solve(rhs);
    Eigen::Vector2d c(sol(0) / 2, sol(1) / 2);
    double r = std::sqrt(std::max(0.0, sol(2) + c.squaredNorm()));
    const double cut = std::max(0.01, double(maxPair));
    for (int it = 0; it < 20; ++it) {
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for (const auto& p : edge) {
            const Eigen::Vector2d d = p - c;
            const double dist = d.norm();
            if (dist < 1e-9) continue;
            const double res = dist - r;
            const double w = detail::tukeyWeight(res, cut);
            const Eigen::Vector3d j(-d.x() / dist, -d.y() / dist, -1.0);
            h += w * j * j.transpose();
            g += w * j * res;
        }
        if (std::abs(h.determinant()) < 1e-15) break;
        const Eigen::Vector3d step = -h.ldlt().solve(g);
        c += step.head<2>();
        r += step(2);
        if (step.norm() < 1e-8) break;
    }
    double ss = 0;
    std::size_t used = 0;
    for (const auto& p : edge) {
        const double res = (p - c).norm() - r;
        if (detail::tukeyWeight(res, cut) > 0) { ss += res * res; ++used; }
    }
    TargetFit fit;
    fit.centre = base + c.x() * e1 + c.y() * e2;
    fit.rmsM = used ? std::sqrt(ss / double(used)) : 0;
    fit.pointsUsed = plane.inliers.size();
    fit.shiftM = (fit.centre - click).norm();
    fit.normal = n;
    if (std::abs(r - o.discRadiusM) > o.radiusToleranceM)
        return refuse(subject, "the edge circle has radius " + mm(r) + ", expected " + mm(o.discRadiusM));
    if (fit.shiftM > o.neighbourhoodM) return refuse(subject, "the fitted centre is " + mm(fit.shiftM) + " from the click");
    return fit;
}

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using S = SphereFitOptions;
    using D = DiscFitOptions;
    using C = CheckerFitOptions;
    // The disc and checkerboard fits have their own minimum (60): they split the plate's
    // intensities and fit an edge, which needs more points than a sphere (issue 16: the CLI gave
    // them the sphere's 25 while the GUI used 60). One RMS limit serves all three fits.
    static const ParamTable t = ParamTable("target_fit")
        .add(P::real("target_radius_m", "Sphere radius", "m", kSphereTargetRadiusM, 0.005, 1.0,
                     "Known radius of the sphere targets"),
             &S::radiusM)
        .add(P::real("neighbourhood_factor", "Neighbourhood", "x radius", 2.0, 1.1, 5.0,
                     "Points within this multiple of the radius around the click are fitted"),
             &S::neighbourhoodFactor)
        .add(P::integer("min_points", "Minimum points", "", 25, 5, 100000, "Fewer sphere inliers: the fit is refused"),
             &S::minPoints)
        .add(P::real("max_rms_m", "Maximum RMS", "m", 0.006, 0.0001, 0.1, "Larger fit RMS: the fit is refused"),
             &S::maxRmsM, &D::maxPlaneRmsM, &C::maxPlaneRmsM, &C::maxEdgeRmsM)
        .add(P::real("tukey_m", "Robust cut-off", "m", 0.010, 0.0005, 0.2, "Residuals beyond this get no weight"),
             &S::tukeyM)
        .add(P::real("disc_radius_m", "Disc radius", "m", 0.06, 0.005, 1.0, "Radius of the bright disc of planar targets"),
             &D::discRadiusM)
        .add(P::real("disc_neighbourhood_m", "Disc neighbourhood", "m", 0.15, 0.01, 2.0,
                     "Points within this distance of the click are fitted"),
             &D::neighbourhoodM)
        .add(P::integer("disc_min_points", "Disc minimum points", "", 60, 5, 100000,
                        "Fewer plate points around a disc: the fit is refused"),
             &D::minPoints)
        .add(P::real("checker_neighbourhood_m", "Checkerboard neighbourhood", "m", 0.12, 0.01, 2.0,
                     "Points within this distance of the click are fitted (2x2 checkerboard targets)"),
             &C::neighbourhoodM)
        .add(P::integer("checker_min_points", "Checkerboard minimum points", "", 60, 5, 100000,
                        "Fewer plate points around a checkerboard: the fit is refused"),
             &C::minPoints);
    return t;
}
} // namespace

SphereFitOptions::SphereFitOptions() { table().defaults(*this); }
DiscFitOptions::DiscFitOptions() { table().defaults(*this); }
CheckerFitOptions::CheckerFitOptions() { table().defaults(*this); }

ParameterSet targetFitParameters() { return table().parameters(); }
SphereFitOptions sphereFitOptionsFrom(const ParameterSet& p) { return table().read<SphereFitOptions>(p); }
DiscFitOptions discFitOptionsFrom(const ParameterSet& p) { return table().read<DiscFitOptions>(p); }
CheckerFitOptions checkerFitOptionsFrom(const ParameterSet& p) { return table().read<CheckerFitOptions>(p); }

std::optional<TargetKind> targetKindFromName(const std::string& name) {
    if (name == "sphere") return TargetKind::Sphere;
    if (name == "disc") return TargetKind::Disc;
    if (name == "checkerboard") return TargetKind::Checkerboard;
    return std::nullopt;
}

} // namespace scantag::registration
