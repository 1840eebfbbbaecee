// Columns are the islands of the top view (free-standing things that reach the ceiling band).
// An island counts as a column only when its footprint holds points over most of the storey's
// height, which rules out lamps and anything else hanging from the ceiling; the returns of a wall
// beside an island are not its own (a curtain hung close under the ceiling is an island a few
// centimetres off its wall, and the wall fills its height). The cross-section is fitted twice, as
// a circle (algebraic least squares) and as a square, and the better fit decides the kind; a
// "square" thinner than a grazed second face leaves it, or a circle the points do not follow, is
// no column.
#include "core/structure/Stages.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

constexpr int kHeightBins = 20;
constexpr double kMinHeightCoverage = 0.7;
constexpr double kWallClearM = 0.04;      // returns this close to a wall's plane are the wall's
constexpr double kMinPartialSide = 0.3;   // of the full one, the least of a second face seen at a graze
constexpr double kMaxCircleRmsShare = 0.05; // a cylinder's returns lie within this share of its radius
constexpr double kMergeGapM = 0.4;        // islands this close, together no bigger than a column, are one

struct Rect { Eigen::Vector2d centre; double w = 0, h = 0, angleDeg = 0; };

double rectResidual(const std::vector<Eigen::Vector2d>& pts, const Rect& r) {
    const double a = r.angleDeg * M_PI / 180.0;
    const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
    const Eigen::Vector2d& c = r.centre;
    const double hx = 0.5 * r.w, hy = 0.5 * r.h;
    double sq = 0;
    for (const auto& p : pts) {
        const double x = std::abs(ex.dot(p - c)), y = std::abs(ey.dot(p - c));
        const double d = std::min(std::abs(x - hx) + std::max(0.0, y - hy), std::abs(y - hy) + std::max(0.0, x - hx));
        sq += d * d;
    }
    return std::sqrt(sq / double(pts.size()));
}

// The bounding rectangle at `angleDeg`, between the 0.5% and 99.5% quantiles on each axis (a stray
// return does not stretch it).
Rect boundsAt(const std::vector<Eigen::Vector2d>& pts, double angleDeg, std::vector<double>& x, std::vector<double>& y) {
    const double a = angleDeg * M_PI / 180.0;
    const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
    x.resize(pts.size());
    y.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) { x[i] = ex.dot(pts[i]); y[i] = ey.dot(pts[i]); }
    auto range = [&](std::vector<double>& v) {
        const std::size_t k = v.size() / 200;
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        const double lo = v[k];
        std::nth_element(v.begin(), v.end() - 1 - std::ptrdiff_t(k), v.end());
        return std::make_pair(lo, v[v.size() - 1 - k]);
    };
    const auto [x0, x1] = range(x);
    const auto [y0, y1] = range(y);
    return {0.5 * (x0 + x1) * ex + 0.5 * (y0 + y1) * ey, x1 - x0, y1 - y0, angleDeg};
}

struct Face { double at = 0; std::size_t n = 0; };
struct FacePair { Face lo, hi; };

// The two faces of the points across `dir`: the median of the returns within 1.5 cm of each end,
// and how many there are. The two outermost returns at each end are left out (strays).
FacePair facesAlong(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& dir) {
    constexpr double kBand = 0.015;
    std::vector<double> v;
    v.reserve(pts.size());
    for (const auto& q : pts) v.push_back(dir.dot(q));
    std::sort(v.begin(), v.end());
    const std::size_t k = std::min<std::size_t>(2, v.size() / 100);
    FacePair f;
    std::size_t i = k;
    while (i < v.size() && v[i] <= v[k] + kBand) ++i;
    f.lo = {v[(k + i) / 2], i - k};
    std::size_t j = v.size() - 1 - k;
    while (j > 0 && v[j] >= v[v.size() - 1 - k] - kBand) --j;
    f.hi = {v[(j + 1 + v.size() - 1 - k) / 2], v.size() - 1 - k - j};
    return f;
}

// The rectangle whose outline the points lie on best, over every orientation (0.5 degree steps,
// then 0.05 about the best). Not the minimum-area one: a column seen from one side shows two
// faces, an L, whose minimum-area rectangle may as well stand on the L's diagonal.
Rect bestRectangle(const std::vector<Eigen::Vector2d>& pts) {
    std::vector<double> x, y;
    Rect best;
    double bestRes = 1e300;
    auto tryAt = [&](double deg) {
        const Rect r = boundsAt(pts, deg, x, y);
        if (const double res = rectResidual(pts, r); res < bestRes) { bestRes = res; best = r; }
    };
    for (int k = 0; k < 180; ++k) tryAt(0.5 * k);
    const double coarse = best.angleDeg;
    for (int k = -10; k <= 10; ++k) tryAt(coarse + 0.05 * k);
    best.angleDeg = std::fmod(best.angleDeg + 360.0, 90.0);
    return best;
}

} // namespace

Status detectColumns(const Cloud& c, const std::vector<TopViewIsland>& islands, const StructureParams& p,
                     StructureResult& out) {
    out.columns.clear();
    auto onWall = [&](const Eigen::Vector2d& q) {
        for (const Wall& w : out.walls) {
            const Eigen::Vector2d e = w.end - w.start;
            const double u = e.dot(q - w.start) / std::max(e.squaredNorm(), 1e-18);
            if (u > 0 && u < 1 && std::abs(w.plane.head<2>().dot(q) + w.plane.w()) < kWallClearM) return true;
        }
        return false;
    };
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
    // Two scanners on opposite sides of a column see two opposite faces, and its grazed sides
    // not at all: two thin islands with the column's unseen inside between them.
    auto oneColumn = [&](const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b) {
        if (!a.intersection(b).isEmpty()) return true;
        const Eigen::AlignedBox2d both = a.merged(b);
        const Eigen::Vector2d gap = (both.sizes() - a.sizes() - b.sizes()).cwiseMax(0.0);
        return gap.maxCoeff() < kMergeGapM && both.sizes().maxCoeff() <= p.columnMaxSizeM;
    };
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
                if (oneColumn(boxes[i], boxes[j])) {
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
            if (q.z() < zLo || q.z() > zHi || !box.contains(q.head<2>()) || onWall(q.head<2>())) continue;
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
        const Rect rr = bestRectangle(pts);
        const double rectRms = rectResidual(pts, rr);
        Column col;
        if (circleRms <= rectRms) {
            if (circleRms > kMaxCircleRmsShare * radius) continue;
            col.kind = ColumnKind::Cylinder;
            col.centre = cc;
            col.sizeM = 2 * radius;
            col.rmsM = circleRms;
        } else {
            col.kind = ColumnKind::Square;
            col.yawDeg = rr.angleDeg;
            col.rmsM = rectRms;
            // Each face of the square at the median of the returns within 1.5 cm of that end of
            // the points (range noise puts the extremes a centimetre out). Every scanner may stand
            // on one side: one face seen whole, the next only along part of its width, at a graze.
            // The column is the square on the whole face, placed from the better-seen face on
            // each axis (a column seen all round has two equal sides, and nothing moves). A
            // thinner rectangle (a curtain's pleats) is no column.
            const double a = rr.angleDeg * M_PI / 180.0;
            const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
            const FacePair fx = facesAlong(pts, ex), fy = facesAlong(pts, ey);
            const double side = std::max(fx.hi.at - fx.lo.at, fy.hi.at - fy.lo.at);
            if (std::min(fx.hi.at - fx.lo.at, fy.hi.at - fy.lo.at) < kMinPartialSide * side) continue;
            auto centreOn = [&](const FacePair& f) { return f.lo.n >= f.hi.n ? f.lo.at + 0.5 * side : f.hi.at - 0.5 * side; };
            col.centre = ex * centreOn(fx) + ey * centreOn(fy);
            col.sizeM = side;
        }
        if (col.sizeM < p.columnMinSizeM || col.sizeM > p.columnMaxSizeM) continue;
        col.id = "C" + std::to_string(out.columns.size() + 1);
        out.columns.push_back(col);
    }
    return {};
}

} // namespace scantag::structure::detail
