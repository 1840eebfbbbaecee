// The 2x2 checkerboard centre fit declared in TargetFit.h.
#include "core/registration/TargetFit.h"

#include "core/registration/detail/PlateFit.h"
#include "core/registration/detail/PointSearch.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scantag::registration {

namespace {

using detail::mm;

Error refuse(const std::string& subject, const std::string& why) {
    return Error{ErrorCode::Degenerate, "target fit: " + subject + ": " + why};
}

// The 2x2 pattern predicts the brightness sign of a point from the side of each edge line it lies
// on; which diagonal is bright is left open (|sum|), so angles in [0, 90) cover every crossing.
double agreement(const std::vector<Eigen::Vector2d>& uv, const std::vector<int>& label, const Eigen::Vector2d& c, double angle) {
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle)), p(-d.y(), d.x());
    long sum = 0;
    for (std::size_t i = 0; i < uv.size(); ++i) {
        const Eigen::Vector2d q = uv[i] - c;
        sum += ((q.dot(d) >= 0) == (q.dot(p) >= 0)) ? label[i] : -label[i];
    }
    return std::abs(double(sum)) / double(uv.size());
}

struct Line {
    Eigen::Vector2d point, dir;
};

// Total least squares with Tukey weights on the distance to the current line.
Line fitLine(const std::vector<Eigen::Vector2d>& pts, Line start, double cutM, double& rmsM, std::size_t& used) {
    Line l = start;
    for (int it = 0; it < 6; ++it) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        double sw = 0;
        std::vector<double> w(pts.size());
        const Eigen::Vector2d nrm(-l.dir.y(), l.dir.x());
        for (std::size_t i = 0; i < pts.size(); ++i) {
            w[i] = detail::tukeyWeight(nrm.dot(pts[i] - l.point), cutM);
            mean += w[i] * pts[i];
            sw += w[i];
        }
        if (sw <= 0) break;
        mean /= sw;
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (std::size_t i = 0; i < pts.size(); ++i) cov += w[i] * (pts[i] - mean) * (pts[i] - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
        l.point = mean;
        l.dir = es.eigenvectors().col(1);
    }
    const Eigen::Vector2d nrm(-l.dir.y(), l.dir.x());
    double ss = 0;
    used = 0;
    for (const auto& p : pts) {
        const double r = nrm.dot(p - l.point);
        if (std::abs(r) < cutM) { ss += r * r; ++used; }
    }
    rmsM = used ? std::sqrt(ss / double(used)) : 0;
    return l;
}

} // namespace

Result<TargetFit> fitCheckerboardTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                        const CheckerFitOptions& o, const std::string& subject) {
    if (!cloud.hasIntensity())
        return makeError(ErrorCode::InvalidArgument,
                         "target fit: " + subject + ": the scan has no intensity; a checkerboard target needs it");
    if (!(o.neighbourhoodM > 0) || !(o.searchM > 0) || o.searchM >= o.neighbourhoodM)
        return makeError(ErrorCode::InvalidArgument,
                         "target fit: " + subject + ": the checkerboard search must be positive and inside the neighbourhood");
    const auto near = detail::pointsNear(cloud, click, o.neighbourhoodM);
    if (near.size() < std::size_t(o.minPoints))
        return refuse(subject, "too few points near the click (" + std::to_string(near.size()) + ", need " +
                                   std::to_string(o.minPoints) + ")");
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t i : near) pts.push_back(cloud.pointD(i));
    const detail::PlaneFit plane = detail::robustPlane(pts, 0.02);
    if (plane.inliers.size() < std::size_t(o.minPoints))
        return refuse(subject, "too few points on the target plate (" + std::to_string(plane.inliers.size()) + ")");
    if (plane.rmsM > o.maxPlaneRmsM) return refuse(subject, "plate plane RMS " + mm(plane.rmsM) + " exceeds " + mm(o.maxPlaneRmsM));

    Eigen::Vector3d n = plane.normal;
    if (n.dot(scannerOrigin - plane.point) < 0) n = -n;
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    const Eigen::Vector3d base = click - n * n.dot(click - plane.point);
    std::vector<Eigen::Vector2d> uv;
    std::vector<float> inten;
    for (std::size_t k : plane.inliers) {
        const Eigen::Vector3d d = pts[k] - base;
        uv.emplace_back(d.dot(e1), d.dot(e2));
        inten.push_back(cloud.intensity[near[k]]);
    }
    const double thr = detail::otsu(inten);
    std::vector<int> label(uv.size());
    std::size_t brightCount = 0;
    for (std::size_t i = 0; i < uv.size(); ++i) {
        label[i] = inten[i] > thr ? 1 : -1;
        brightCount += label[i] > 0;
    }
    if (brightCount < 10 || uv.size() - brightCount < 10)
        return refuse(subject, "no bright and dark squares near the click (" + std::to_string(brightCount) + " bright, " +
                                   std::to_string(uv.size() - brightCount) + " dark points)");

    // Coarse search on at most ~800 points: angle every 3 degrees, centre every 5 mm, then finer.
    std::vector<Eigen::Vector2d> few;
    std::vector<int> fewLabel;
    const std::size_t stride = std::max<std::size_t>(1, uv.size() / 800);
    for (std::size_t i = 0; i < uv.size(); i += stride) { few.push_back(uv[i]); fewLabel.push_back(label[i]); }
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double angle = 0, best = -1;
    const double deg = std::numbers::pi / 180;
    const int cells = int(std::ceil(o.searchM / 0.005));
    for (int a = 0; a < 30; ++a)
        for (int i = -cells; i <= cells; ++i)
            for (int j = -cells; j <= cells; ++j) {
                const Eigen::Vector2d cc(i * 0.005, j * 0.005);
                if (cc.norm() > o.searchM) continue;
                const double s = agreement(few, fewLabel, cc, a * 3 * deg);
                if (s > best) { best = s; c = cc; angle = a * 3 * deg; }
            }
    {
        const Eigen::Vector2d c0 = c;
        const double a0 = angle;
        for (int a = -3; a <= 3; ++a)
            for (int i = -3; i <= 3; ++i)
                for (int j = -3; j <= 3; ++j) {
                    const Eigen::Vector2d cc = c0 + Eigen::Vector2d(i, j) * 0.0015;
                    const double s = agreement(uv, label, cc, a0 + a * deg);
                    if (s > best) { best = s; c = cc; angle = a0 + a * deg; }
                }
    }
    if (best < o.minAgreement)
        return refuse(subject, "no 2x2 checkerboard near the click (the best crossing explains " +
                                   std::to_string(int(std::lround(100 * (0.5 + 0.5 * best)))) + "% of the points' brightness)");

    // Edge samples: midpoints of bright points and their nearest dark point closer than three
    // typical spacings (the disc fit's rule), then assigned to the nearer of the two coarse lines.
    std::vector<Eigen::Vector3f> bright, dark;
    for (std::size_t i = 0; i < uv.size(); ++i)
        (label[i] > 0 ? bright : dark).emplace_back(float(uv[i].x()), float(uv[i].y()), 0.f);
    const detail::KdIndex darkIndex(dark), brightIndex(bright);
    std::vector<float> spacing;
    for (std::size_t i = 0; i < bright.size(); i += std::max<std::size_t>(1, bright.size() / 200)) {
        std::uint32_t idx[2];
        float d2[2];
        if (brightIndex.knn(bright[i], 2, idx, d2) == 2) spacing.push_back(std::sqrt(d2[1]));
    }
    std::nth_element(spacing.begin(), spacing.begin() + std::ptrdiff_t(spacing.size() / 2), spacing.end());
    const double pitch = spacing[spacing.size() / 2];
    const float maxPair = float(3 * pitch);
    const double cut = std::max(0.01, 3 * pitch);
    std::vector<Eigen::Vector2d> edge;
    for (const auto& b : bright) {
        std::uint32_t idx;
        float d2;
        if (darkIndex.nearest(b, idx, d2) && std::sqrt(d2) < maxPair) edge.push_back(((b + dark[idx]) * 0.5f).head<2>().cast<double>());
    }
    Line la{c, Eigen::Vector2d(std::cos(angle), std::sin(angle))};
    Line lb{c, Eigen::Vector2d(-std::sin(angle), std::cos(angle))};
    double rmsA = 0, rmsB = 0;
    std::size_t usedA = 0, usedB = 0;
    // Near the crossing a sample's line is ambiguous (and its nearest dark point may lie across the
    // other edge), so samples within 1.5 cut-offs of it are left out; assignment is redone as the lines move.
    for (int round = 0; round < 3; ++round) {
        std::vector<Eigen::Vector2d> sa, sb;
        for (const auto& p : edge) {
            if ((p - c).norm() < 1.5 * cut) continue;
            const double da = std::abs(Eigen::Vector2d(-la.dir.y(), la.dir.x()).dot(p - la.point));
            const double db = std::abs(Eigen::Vector2d(-lb.dir.y(), lb.dir.x()).dot(p - lb.point));
            if (std::min(da, db) > cut) continue;
            (da < db ? sa : sb).push_back(p);
        }
        if (sa.size() < 8 || sb.size() < 8)
            return refuse(subject, "the checkerboard edges have too few samples (" + std::to_string(sa.size()) + " and " +
                                       std::to_string(sb.size()) + ")");
        // Each edge must run through the crossing, not end at it (a single edge or a plate corner).
        for (const auto* s : {&sa, &sb}) {
            const Line& l = s == &sa ? la : lb;
            std::size_t before = 0, after = 0;
            for (const auto& p : *s) (l.dir.dot(p - c) < 0 ? before : after)++;
            if (std::min(before, after) < 4)
                return refuse(subject, "an edge ends at the crossing (not a 2x2 checkerboard: " + std::to_string(before) + " / " +
                                           std::to_string(after) + " samples either side)");
        }
        la = fitLine(sa, la, cut, rmsA, usedA);
        lb = fitLine(sb, lb, cut, rmsB, usedB);
        // Intersection of the two lines.
        Eigen::Matrix2d m;
        m << la.dir, -lb.dir;
        if (std::abs(m.determinant()) < 1e-6) return refuse(subject, "the checkerboard edges are parallel");
        const Eigen::Vector2d ts = m.inverse() * (lb.point - la.point);
        c = la.point + ts(0) * la.dir;
    }
    const double crossDeg = std::acos(std::clamp(std::abs(la.dir.dot(lb.dir)), 0.0, 1.0)) / deg;
    if (crossDeg < 80) return refuse(subject, "the checkerboard edges cross at " + std::to_string(int(std::lround(crossDeg))) + " degrees, not 90");
    TargetFit fit;
    fit.centre = base + c.x() * e1 + c.y() * e2;
    fit.rmsM = std::sqrt((rmsA * rmsA * double(usedA) + rmsB * rmsB * double(usedB)) / double(std::max<std::size_t>(1, usedA + usedB)));
    fit.pointsUsed = plane.inliers.size();
    fit.shiftM = (fit.centre - click).norm();
    fit.normal = n;
    if (fit.rmsM > o.maxEdgeRmsM) return refuse(subject, "checkerboard edge RMS " + mm(fit.rmsM) + " exceeds " + mm(o.maxEdgeRmsM));
    if (c.norm() > o.searchM + cut) return refuse(subject, "the fitted centre is " + mm(fit.shiftM) + " from the click");
    return fit;
}

} // namespace scantag::registration
