// Columns are the islands of the top view (free-standing things that reach the ceiling band).
// An island counts as a column only when its footprint holds points over most of the storey's
// height, which rules out lamps and anything else hanging from the ceiling. The cross-section
// is fitted twice, as a circle (algebraic least squares) and as a square (minimum-area
// rectangle), and the better fit decides the kind.
#include "core/structure/Stages.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

constexpr int kHeightBins = 20;
constexpr double kMinHeightCoverage = 0.7;

double rectResidual(const std::vector<Eigen::Vector2d>& pts, const cv::RotatedRect& r) {
    const double a = r.angle * M_PI / 180.0;
    const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
    const Eigen::Vector2d c(r.center.x, r.center.y);
    const double hx = 0.5 * r.size.width, hy = 0.5 * r.size.height;
    double sq = 0;
    for (const auto& p : pts) {
        const double x = std::abs(ex.dot(p - c)), y = std::abs(ey.dot(p - c));
        const double d = std::min(std::abs(x - hx) + std::max(0.0, y - hy), std::abs(y - hy) + std::max(0.0, x - hx));
        sq += d * d;
    }
    return std::sqrt(sq / double(pts.size()));
}

} // namespace

Status detectColumns(const Cloud& c, const std::vector<TopViewIsland>& islands, const StructureParams& p,
                     StructureResult& out) {
    out.columns.clear();
    const double zLo = out.floor.z + 0.1, zHi = out.ceiling.z - 0.1;
    // One column can leave several holes in the top view (a scanner's line of sight splitting its
    // shadow), so overlapping island boxes are one candidate; otherwise it is found twice.
    std::vector<Eigen::AlignedBox2d> boxes;
    for (const TopViewIsland& isl : islands) {
        if (isl.outline.size() < 4) continue;
        Eigen::AlignedBox2d b;
        for (const auto& q : isl.outline) b.extend(q);
        boxes.push_back(b);
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
                if (!boxes[i].intersection(boxes[j]).isEmpty()) {
                    boxes[i].extend(boxes[j]);
                    boxes.erase(boxes.begin() + std::ptrdiff_t(j));
                    merged = true;
                }
    }
    for (Eigen::AlignedBox2d box : boxes) {
        const Eigen::Vector2d ext = box.sizes();
        if (ext.maxCoeff() > p.columnMaxSizeM + 0.1 || ext.maxCoeff() < p.columnMinSizeM) continue;
        box.min() -= Eigen::Vector2d(0.05, 0.05);
        box.max() += Eigen::Vector2d(0.05, 0.05);
        std::vector<Eigen::Vector2d> pts;
        std::array<int, kHeightBins> bins{};
        for (const auto& pf : c.positions) {
            const Eigen::Vector3d q = pf.cast<double>() + c.origin;
            if (q.z() < zLo || q.z() > zHi || !box.contains(q.head<2>())) continue;
            pts.push_back(q.head<2>());
            ++bins[std::size_t(std::min(kHeightBins - 1, int((q.z() - zLo) / (zHi - zLo) * kHeightBins)))];
        }
        const int covered = int(std::count_if(bins.begin(), bins.end(), [](int b) { return b > 0; }));
        if (pts.size() < 30 || covered < kMinHeightCoverage * kHeightBins) continue;
        // Circle: x^2 + y^2 + D x + E y + F = 0, centred on the box for conditioning.
        const Eigen::Vector2d mid = box.center();
        Eigen::MatrixXd A(pts.size(), 3);
        Eigen::VectorXd rhs(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const Eigen::Vector2d d = pts[i] - mid;
            A(Eigen::Index(i), 0) = d.x(); A(Eigen::Index(i), 1) = d.y(); A(Eigen::Index(i), 2) = 1;
            rhs(Eigen::Index(i)) = -d.squaredNorm();
        }
        const Eigen::Vector3d sol = A.colPivHouseholderQr().solve(rhs);
        const Eigen::Vector2d cc = mid + Eigen::Vector2d(-0.5 * sol(0), -0.5 * sol(1));
        const double radius = std::sqrt(std::max(0.0, 0.25 * (sol(0) * sol(0) + sol(1) * sol(1)) - sol(2)));
        double circleSq = 0;
        for (const auto& q : pts) circleSq += std::pow((q - cc).norm() - radius, 2);
        const double circleRms = std::sqrt(circleSq / double(pts.size()));
        std::vector<cv::Point2f> cvPts;
        for (const auto& q : pts) cvPts.emplace_back(float(q.x() - mid.x()), float(q.y() - mid.y()));
        cv::RotatedRect rr = cv::minAreaRect(cvPts);
        rr.center.x += float(mid.x());
        rr.center.y += float(mid.y());
        const double rectRms = rectResidual(pts, rr);
        Column col;
        if (circleRms <= rectRms) {
            col.kind = ColumnKind::Cylinder;
            col.centre = cc;
            col.sizeM = 2 * radius;
            col.rmsM = circleRms;
        } else {
            col.kind = ColumnKind::Square;
            col.centre = Eigen::Vector2d(rr.center.x, rr.center.y);
            col.sizeM = 0.5 * (rr.size.width + rr.size.height);
            col.yawDeg = std::fmod(double(rr.angle) + 360.0, 90.0);
            col.rmsM = rectRms;
        }
        if (col.sizeM < p.columnMinSizeM || col.sizeM > p.columnMaxSizeM) continue;
        col.id = "C" + std::to_string(out.columns.size() + 1);
        out.columns.push_back(col);
    }
    return {};
}

} // namespace scantag::structure::detail
