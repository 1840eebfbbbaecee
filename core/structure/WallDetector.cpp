// Walls as in Valero et al. §5.1: a top-view image I of the points near the ceiling (above
// furniture, doors and windows, so every wall shows as an unbroken line even behind a wardrobe
// or over an open door), the room as the free region reached from the scanners, its boundary,
// Hough lines on that boundary, corners from adjacent lines, then a least-squares vertical plane
// per side from the points near it. A scan too sparse for the band to close (real scans of a few
// hundred thousand points) gets the room as the space its lines of sight cleared instead.
#include "core/structure/Stages.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace scantag::structure::detail {

namespace {

constexpr int kMaxImageSide = 6000;
constexpr double kSteepNormalZ = 0.5; // |n.z| below this: a surface steeper than 60 degrees

// Point i (at q) is in the top view's band: from 4 cm to bandM below the fitted ceiling plane,
// which need not be level, within the image limit, and on a steep surface when normals are known.
// A real ceiling is not flat to the centimetre (PCL's room_scan1 sags into the band over metres),
// and would fill the band.
bool inWallBand(const Cloud& c, std::size_t i, const Eigen::Vector3d& q, const HorizontalPlane& ceiling, double bandM,
                const Eigen::AlignedBox2d& limit) {
    const double below = -ceiling.heightAbove(q);
    return below >= 0.04 && below <= bandM && limit.contains(q.head<2>()) &&
           (c.normals.size() != c.positions.size() || std::abs(c.normals[i].z()) < kSteepNormalZ);
}

struct Line2 {
    Eigen::Vector2d n; // unit normal
    double c = 0;      // n.p + c = 0
    double dist(const Eigen::Vector2d& p) const { return n.dot(p) + c; }
};

std::optional<Eigen::Vector2d> intersect(const Line2& a, const Line2& b) {
    const double det = a.n.x() * b.n.y() - a.n.y() * b.n.x();
    if (std::abs(det) < std::sin(5.0 * M_PI / 180.0)) return std::nullopt;
    return Eigen::Vector2d((-a.c * b.n.y() + b.c * a.n.y()) / det, (-a.n.x() * b.c + b.n.x() * a.c) / det);
}

double signedArea(const std::vector<Eigen::Vector2d>& poly) {
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % poly.size()];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return 0.5 * a;
}

// Vertical plane fit to the points near a side: the mode of the signed distances first (the wall
// face outnumbers posters, curtains and door leaves), then PCA in plan within a shrinking band.
// The top-view line can stand in front of the wall it bounds: a bulkhead or a sagging ceiling
// meets the near-ceiling band there (PCL's room_scan1 has its end wall 12 cm behind such a line).
// Nothing in a room stands behind its walls, so a surface up to kDeepBehindM behind the line
// that clearly outnumbers everything near the line is the wall; "clearly", because a closed door
// leaf set back in a short wall is also behind the face and may come close.
constexpr double kDeepBehindM = 0.2;
constexpr double kDeepModeRatio = 2.0;
// behindM: how far behind the line the wall still counts as near it. The line is only as good as
// the top view's cell, and a coarse top view (8 cm cells, closed over 9 of them, as a sparse or
// grazing scan needs) leaves its boundary up to a cell or two in front of the wall.
bool fitSide(const Cloud& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double zLo, double zHi,
             const StructureParams& p, double behindM, Line2& line, double& rms, std::size_t& count) {
    const Eigen::Vector2d dir = (b - a).normalized();
    const double len = (b - a).norm();
    const double endGap = std::min(0.15, 0.2 * len); // keep the neighbouring walls' points out
    std::vector<Eigen::Vector2d> pts;
    std::vector<double> sd;
    for (const auto& pf : c.positions) {
        const Eigen::Vector3d q = pf.cast<double>() + c.origin;
        if (q.z() < zLo || q.z() > zHi) continue;
        const Eigen::Vector2d xy = q.head<2>();
        const double u = dir.dot(xy - a);
        if (u < endGap || u > len - endGap) continue;
        const double d = line.dist(xy);
        if (d > p.wallAssignM || d < -std::max(behindM, kDeepBehindM)) continue;
        pts.push_back(xy);
        sd.push_back(d);
    }
    // Enough points of its own near the line, as before the deep search: a side whose gap a
    // partial scan bridged must still read as unsupported, whatever lies behind it.
    if (std::count_if(sd.begin(), sd.end(), [&](double d) { return d >= -behindM; }) < 20) return false;
    const double bin = 0.005, lo = -std::max(behindM, kDeepBehindM);
    const int nb = int(std::ceil((p.wallAssignM - lo) / bin)) + 1, nearFrom = int((-behindM - lo) / bin);
    std::vector<int> hist(std::size_t(nb), 0);
    for (double d : sd) ++hist[std::size_t(std::clamp(int((d - lo) / bin), 0, nb - 1))];
    int nearBin = nearFrom, nearCount = -1, deepBin = 0, deepCount = -1;
    for (int i = 0; i < nb; ++i) {
        const int s = hist[std::size_t(i)] + (i > 0 ? hist[std::size_t(i - 1)] : 0) + (i + 1 < nb ? hist[std::size_t(i + 1)] : 0);
        int& best = i >= nearFrom ? nearCount : deepCount;
        if (s > best) { best = s; (i >= nearFrom ? nearBin : deepBin) = i; }
    }
    const int bestBin = deepCount >= 20 && deepCount > kDeepModeRatio * nearCount ? deepBin : nearBin;
    line.c -= (bestBin + 0.5) * bin + lo;
    for (double band : {2.0 * p.wallFitM, p.wallFitM, p.wallFitM}) {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        Eigen::Matrix2d sq = Eigen::Matrix2d::Zero();
        std::size_t n = 0;
        for (const auto& xy : pts) {
            if (std::abs(line.dist(xy)) > band) continue;
            sum += xy;
            sq += xy * xy.transpose();
            ++n;
        }
        if (n < 20) return false;
        const Eigen::Vector2d mean = sum / double(n);
        const Eigen::Matrix2d cov = sq / double(n) - mean * mean.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
        Eigen::Vector2d normal = es.eigenvectors().col(0);
        if (normal.dot(line.n) < 0) normal = -normal;
        line.n = normal;
        line.c = -normal.dot(mean);
        rms = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
        count = n;
    }
    return true;
}

// The room as the space the scanners saw through: every return between floor and ceiling clears
// the cells its line of sight crosses in plan, from each scanner that contributed it. Unlike the
// band's walls, which must close by themselves, this needs no dense far wall: a sparse scan (PCL's
// room_scan1 has 112 k points for a 10 x 4.6 m room) still clears the room up to wherever its rays
// ended. Lines of sight through a door or window clear a narrow wedge beyond it; an opening of the
// cleared region (0.5 m) cuts such wedges off where they are narrower than that.
// A scan that saw only part of the way round (PCL's room scans see all of it, the pump room E57
// of pye57 a quarter) cannot bound a room: then the result is empty and `why` says so.
// Returns kept only for being on a sparse surface (MergedCloud::sparse) clear no space: in a scan
// this sparse they are the few far ones seen through an opening, and their rays would clear
// wedges beyond it too wide for the cut to take off (PCL's room_scan2 grew a notch of three
// false walls beyond its end wall).
cv::Mat carvedRoom(const MergedCloud& m, const StructureResult& out, double cell, double bandM, const Eigen::Vector2d& o, int rows,
                   int cols, const Eigen::AlignedBox2d& limit, std::string& why) {
    const Cloud& c = m.cloud;
    cv::Mat cleared(rows, cols, CV_8U, cv::Scalar(0));
    constexpr int kSectors = 36;
    std::vector<std::array<bool, kSectors>> seen(m.scanners.size());
    std::vector<cv::Point> from;
    for (const auto& s : m.scanners) from.emplace_back(int((s.x() - o.x()) / cell), int((s.y() - o.y()) / cell));
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3d q = c.pointD(i);
        if (out.floor.heightAbove(q) < 0.1 || out.ceiling.heightAbove(q) > -0.04 || !limit.contains(q.head<2>())) continue;
        if (!m.sparse.empty() && m.sparse[i]) continue;
        const cv::Point to(int((q.x() - o.x()) / cell), int((q.y() - o.y()) / cell));
        const std::uint32_t mask = i < m.scanMask.size() ? m.scanMask[i] : ~std::uint32_t(0);
        for (std::size_t s = 0; s < from.size(); ++s) {
            if (!(mask >> s & 1u)) continue;
            const Eigen::Vector2d d = q.head<2>() - m.scanners[s].head<2>();
            seen[s][std::size_t(std::clamp(int((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors), 0, kSectors - 1))] = true;
            // Every cell of the line of sight but the one it ends in (the surface).
            cv::LineIterator it(cleared, from[s], to, 8);
            for (int k = 0; k + 1 < it.count; ++k, ++it) **it = 255;
        }
    }
    int widest = 0;
    for (const auto& sectors : seen) widest = std::max(widest, int(std::count(sectors.begin(), sectors.end(), true)));
    if (widest * 10 < 300) {
        why = "the scans see only " + std::to_string(widest * 10) + " degrees around the scanner (a partial scan), which bounds no room";
        return {};
    }
    cv::morphologyEx(cleared, cleared, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    // What the band near the ceiling does show of the walls still bounds the room: above a door or
    // a window the wall runs on, and cuts off the wedge seen through it.
    cv::Mat wall(rows, cols, CV_8U, cv::Scalar(0));
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3d q = c.pointD(i);
        if (!inWallBand(c, i, q, out.ceiling, bandM, limit)) continue;
        wall.at<std::uint8_t>(int((q.y() - o.y()) / cell), int((q.x() - o.x()) / cell)) = 255;
    }
    cv::morphologyEx(wall, wall, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    cleared &= ~wall;
    const int open = std::max(3, int(std::lround(0.5 / cell)) | 1);
    cv::morphologyEx(cleared, cleared, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {open, open}));
    // Keep the parts that hold a scanner.
    cv::Mat labels;
    cv::connectedComponents(cleared, labels, 4);
    cv::Mat room(rows, cols, CV_8U, cv::Scalar(0));
    for (const auto& px : from)
        if (px.x >= 0 && px.y >= 0 && px.x < cols && px.y < rows && labels.at<int>(px.y, px.x) > 0) room |= labels == labels.at<int>(px.y, px.x);
    // Beams and lamp fittings inside the room show in the band too, as thin lines that notch the
    // region; closing removes them (and with them columns thinner than 5 cells).
    cv::morphologyEx(room, room, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    if (cv::countNonZero(room) * cell * cell < 1.0) {
        why = "the space the scanners' lines of sight cleared around them is smaller than 1 m2";
        return {};
    }
    return room;
}

} // namespace

double signedDistanceInside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
    bool inside = false;
    double best = 1e300;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[j];
        const Eigen::Vector2d& b = poly[i];
        if ((b.y() > p.y()) != (a.y() > p.y()) && p.x() < (a.x() - b.x()) * (p.y() - b.y()) / (a.y() - b.y()) + b.x())
            inside = !inside;
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp(ab.dot(p - a) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
        best = std::min(best, (a + t * ab - p).norm());
    }
    return inside ? best : -best;
}

Status detectWalls(const MergedCloud& merged, const StructureParams& p, StructureResult& out, std::vector<TopViewIsland>& islands,
                   const TaskContext& ctx) {
    const Cloud& c = merged.cloud;
    const std::vector<Eigen::Vector3d>& scanners = merged.scanners;
    // The top view is tried at the configured cell first. A sparse or partial scan (few returns
    // per wall pixel in the band, gaps where nothing was seen) leaves the region around the
    // scanners open; then coarser cells, single returns and a wider closing bridge the gaps (up
    // to 1.2 m: the band runs above every door and window, so only a shadow breaks it, such as a
    // column's on the far wall from two scanners on one side of it), and last a deeper band. The
    // band stays above furniture: a deeper one would close the region on the clutter around the
    // scanners instead of on the walls.
    struct Attempt { double cell, bandM; int minCount, closePx; };
    const double cell0 = p.topViewCellM, band0 = p.wallBandBelowCeilingM;
    const Attempt attempts[] = {{cell0, band0, 3, 3},
                                {2 * cell0, band0, 1, 5},
                                {4 * cell0, band0, 1, 5},
                                {4 * cell0, band0, 1, 9},
                                {4 * cell0, band0, 1, 15},
                                {4 * cell0, std::max(band0, 0.4), 1, 9}};
    // Image bounds: no further than 30 m from a scanner (stray far returns).
    Eigen::AlignedBox2d box;
    for (const auto& s : scanners) box.extend(s.head<2>());
    const Eigen::AlignedBox2d limit(box.min() - Eigen::Vector2d(30, 30), box.max() + Eigen::Vector2d(30, 30));
    double cell = p.topViewCellM;
    Eigen::Vector2d o;
    int cols = 0, rows = 0;
    cv::Mat interior;
    std::string openReason;
    bool carved = false; // the room is the cleared space, not the band's closed region
    // The image over `bounds` at the current cell, with a margin of 4 cells.
    auto frame = [&](const Eigen::AlignedBox2d& bounds) {
        o = bounds.min() - Eigen::Vector2d(4 * cell, 4 * cell);
        cols = int(std::ceil((bounds.max().x() - o.x()) / cell)) + 4;
        rows = int(std::ceil((bounds.max().y() - o.y()) / cell)) + 4;
    };
    for (std::size_t at = 0; at < std::size(attempts); ++at) {
        const Attempt& a = attempts[at];
        cell = a.cell;
        auto inBand = [&](std::size_t i, const Eigen::Vector3d& q) { return inWallBand(c, i, q, out.ceiling, a.bandM, limit); };
        Eigen::AlignedBox2d bounds;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Eigen::Vector3d q = c.pointD(i);
            if (!inBand(i, q)) continue;
            bounds.extend(q.head<2>());
        }
        if (bounds.isEmpty()) return makeError(ErrorCode::Degenerate, "structure: walls: no points below the ceiling");
        bounds.extend(box);
        frame(bounds);
        if (cols > kMaxImageSide || rows > kMaxImageSide) {
            openReason = "the top view would be " + std::to_string(cols) + " x " + std::to_string(rows) + " pixels; raise top_view_cell_m";
            continue;
        }
        cv::Mat count(rows, cols, CV_16U, cv::Scalar(0));
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Eigen::Vector3d q = c.pointD(i);
            if (!inBand(i, q)) continue;
            auto& v = count.at<std::uint16_t>(int((q.y() - o.y()) / cell), int((q.x() - o.x()) / cell));
            if (v < 65535) ++v;
        }
        // A wall column holds many voxels over the band; a stray return one or two.
        cv::Mat occupied = count >= a.minCount;
        cv::morphologyEx(occupied, occupied, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {a.closePx, a.closePx}));
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "structure: walls cancelled");

        // The room: free pixels reachable from the scanners.
        cv::Mat room(rows + 2, cols + 2, CV_8U, cv::Scalar(0));
        cv::Mat freeMask;
        cv::bitwise_not(occupied, freeMask);
        bool seeded = false;
        for (const auto& s : scanners) {
            const cv::Point px(int((s.x() - o.x()) / cell), int((s.y() - o.y()) / cell));
            if (px.x < 0 || px.y < 0 || px.x >= cols || px.y >= rows || !freeMask.at<std::uint8_t>(px.y, px.x)) continue;
            if (room.at<std::uint8_t>(px.y + 1, px.x + 1)) continue;
            cv::Mat fillMask;
            cv::copyMakeBorder(occupied, fillMask, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
            cv::Mat scratch = freeMask.clone();
            cv::floodFill(scratch, fillMask, px, cv::Scalar(128), nullptr, 0, 0, 4 | cv::FLOODFILL_MASK_ONLY | (1 << 8));
            cv::Mat reached = fillMask == 1;
            room |= reached;
            seeded = true;
        }
        if (!seeded) { openReason = "every scanner stands on an occupied top-view pixel"; continue; }
        interior = room(cv::Rect(1, 1, cols, rows)).clone();
        if (cv::countNonZero(interior.row(0)) || cv::countNonZero(interior.row(rows - 1)) || cv::countNonZero(interior.col(0)) ||
            cv::countNonZero(interior.col(cols - 1))) {
            openReason = "the region around the scanners is not closed by walls near the ceiling";
            interior.release();
            continue;
        }
        if (at > 0)
            ctx.info("structure: walls: top view closed at attempt " + std::to_string(at + 1) + " (cell " + std::to_string(cell) +
                     " m, band " + std::to_string(a.bandM) + " m below the ceiling)");
        break;
    }
    if (interior.empty()) {
        // Last, the space the lines of sight cleared (see carvedRoom), at the coarsest cell.
        cell = 4 * cell0;
        Eigen::AlignedBox2d bounds = box;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Eigen::Vector3d q = c.pointD(i);
            if (limit.contains(q.head<2>()) && (merged.sparse.empty() || !merged.sparse[i])) bounds.extend(q.head<2>());
        }
        frame(bounds);
        if (cols <= kMaxImageSide && rows <= kMaxImageSide) {
            std::string why;
            interior = carvedRoom(merged, out, cell, std::max(band0, 0.4), o, rows, cols, limit, why);
            carved = !interior.empty();
            if (!interior.empty()) ctx.info("structure: walls: " + openReason + "; the room is the space the scanners' lines of sight cleared instead");
            else openReason += ", and " + why;
        }
    }
    if (interior.empty()) return makeError(ErrorCode::Degenerate, "structure: walls: " + openReason);
    auto toWorld = [&](double px, double py) { return Eigen::Vector2d(o.x() + (px + 0.5) * cell, o.y() + (py + 0.5) * cell); };

    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(interior, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    int outer = -1;
    double outerArea = 0;
    for (int i = 0; i < int(contours.size()); ++i)
        if (hierarchy[std::size_t(i)][3] < 0 && cv::contourArea(contours[std::size_t(i)]) > outerArea) {
            outerArea = cv::contourArea(contours[std::size_t(i)]);
            outer = i;
        }
    if (outer < 0 || outerArea * cell * cell < 1.0)
        return makeError(ErrorCode::Degenerate, "structure: walls: the room region is smaller than 1 m2");
    // Islands (holes of the room region) are column candidates.
    for (int ch = hierarchy[std::size_t(outer)][2]; ch >= 0; ch = hierarchy[std::size_t(ch)][0]) {
        TopViewIsland isl;
        for (const auto& q : contours[std::size_t(ch)]) isl.outline.push_back(toWorld(q.x, q.y));
        islands.push_back(std::move(isl));
    }

    // Hough lines on the boundary; collinear duplicates merged (the strongest is kept).
    const auto& contour = contours[std::size_t(outer)];
    cv::Mat edge(rows, cols, CV_8U, cv::Scalar(0));
    for (const auto& q : contour) edge.at<std::uint8_t>(q) = 255;
    std::vector<cv::Vec3f> hough;
    const int minVotes = std::max(10, int(0.6 * p.minWallLengthM / cell));
    cv::HoughLines(edge, hough, 1.0, CV_PI / 720.0, minVotes);
    std::vector<Line2> lines;
    for (const auto& h : hough) {
        const double rho = h[0], th = h[1];
        Line2 l;
        l.n = Eigen::Vector2d(std::cos(th), std::sin(th));
        // rho is in pixels from the image origin at pixel corners; world = o + (px + 0.5) * cell.
        l.c = -(rho * cell + l.n.dot(o) + 0.5 * cell * (l.n.x() + l.n.y()));
        bool dup = false;
        for (const auto& m : lines) {
            const double cosA = std::abs(m.n.dot(l.n));
            if (cosA > std::cos(3.0 * M_PI / 180.0)) {
                const double sign = m.n.dot(l.n) > 0 ? 1 : -1;
                if (std::abs(m.c - sign * l.c) < 0.1) { dup = true; break; }
            }
        }
        if (!dup) lines.push_back(l);
        if (lines.size() >= 64) break;
    }
    if (lines.size() < 3) return makeError(ErrorCode::Degenerate, "structure: walls: fewer than 3 wall lines in the top view");

    // Walk the boundary: each pixel goes to the strongest line (lines are in vote order) within
    // 2 px, so a weak line crossing a wall at a shallow angle cannot cut it in pieces; runs of
    // pixels on one line give the sides.
    std::vector<int> label(contour.size(), -1);
    for (std::size_t i = 0; i < contour.size(); ++i) {
        const Eigen::Vector2d w = toWorld(contour[i].x, contour[i].y);
        for (std::size_t k = 0; k < lines.size(); ++k)
            if (std::abs(lines[k].dist(w)) <= 2 * cell) { label[i] = int(k); break; }
    }
    struct Run { int line; std::size_t len; };
    std::vector<Run> runs;
    for (int l : label) {
        if (l < 0) continue;
        if (!runs.empty() && runs.back().line == l) ++runs.back().len;
        else runs.push_back({l, 1});
    }
    if (runs.size() > 1 && runs.front().line == runs.back().line) { runs.front().len += runs.back().len; runs.pop_back(); }
    const std::size_t minRun = std::size_t(std::max(3.0, 0.5 * p.minWallLengthM / cell));
    // Consecutive runs on the same or a nearly parallel, nearby line are one side.
    auto sameSide = [&](int a, int b) {
        if (a == b) return true;
        const Line2& la = lines[std::size_t(a)];
        const Line2& lb = lines[std::size_t(b)];
        const double cosA = la.n.dot(lb.n);
        return std::abs(cosA) > std::cos(5.0 * M_PI / 180.0) && std::abs(la.c - (cosA > 0 ? 1 : -1) * lb.c) < 0.1;
    };
    std::vector<int> sides;
    std::vector<std::size_t> sideLen;
    for (const Run& r : runs) {
        if (r.len < minRun) continue;
        if (!sides.empty() && sameSide(sides.back(), r.line)) {
            sideLen.back() += r.len;
            continue;
        }
        sides.push_back(r.line);
        sideLen.push_back(r.len);
    }
    while (sides.size() > 1 && sameSide(sides.front(), sides.back())) {
        sideLen.front() += sideLen.back();
        sides.pop_back();
        sideLen.pop_back();
    }
    auto eraseSide = [&](std::size_t i) {
        sides.erase(sides.begin() + std::ptrdiff_t(i));
        sideLen.erase(sideLen.begin() + std::ptrdiff_t(i));
    };
    // Two parallel sides in a row have no corner: a step shorter than minRun between them (a
    // notch in a sparse scan's region). The shorter one goes, until every corner exists.
    auto parallel = [&](int a, int b) { return std::abs(lines[std::size_t(a)].n.dot(lines[std::size_t(b)].n)) > std::cos(5.0 * M_PI / 180.0); };
    for (bool dropped = true; dropped && sides.size() >= 3;) {
        dropped = false;
        for (std::size_t i = 0; i < sides.size(); ++i) {
            const std::size_t j = (i + 1) % sides.size();
            if (!parallel(sides[i], sides[j])) continue;
            eraseSide(sideLen[i] < sideLen[j] ? i : j);
            dropped = true;
            break;
        }
    }
    if (sides.size() < 3) return makeError(ErrorCode::Degenerate, "structure: walls: the room boundary has fewer than 3 sides");

    // Corners of the coarse polygon, then a plane fit per side, then the final corners.
    auto cornersOf = [&](const std::vector<Line2>& ls) -> std::optional<std::vector<Eigen::Vector2d>> {
        std::vector<Eigen::Vector2d> poly;
        for (std::size_t i = 0; i < ls.size(); ++i) {
            auto x = intersect(ls[(i + ls.size() - 1) % ls.size()], ls[i]);
            if (!x) return std::nullopt;
            poly.push_back(*x);
        }
        return poly;
    };
    // A side shorter than min_wall_length_m between its corners is a notch of the region (a sparse
    // scan's), not a wall: it goes and its neighbours meet, or merge when they are one line.
    while (sides.size() > 3) {
        std::vector<Line2> ls;
        for (int sd : sides) ls.push_back(lines[std::size_t(sd)]);
        const auto poly = cornersOf(ls);
        if (!poly) break;
        std::size_t shortest = sides.size();
        double shortestLen = p.minWallLengthM;
        for (std::size_t i = 0; i < sides.size(); ++i)
            if (const double len = ((*poly)[(i + 1) % sides.size()] - (*poly)[i]).norm(); len < shortestLen) {
                shortest = i;
                shortestLen = len;
            }
        if (shortest == sides.size()) break;
        eraseSide(shortest);
        const std::size_t a = (shortest + sides.size() - 1) % sides.size(), b = shortest % sides.size();
        if (sameSide(sides[a], sides[b])) {
            sideLen[a] += sideLen[b];
            eraseSide(b);
        } else if (parallel(sides[a], sides[b])) {
            eraseSide(sideLen[a] < sideLen[b] ? a : b);
        }
    }
    if (sides.size() < 3) return makeError(ErrorCode::Degenerate, "structure: walls: the room boundary has fewer than 3 sides");
    std::vector<Line2> sideLines;
    for (int s : sides) sideLines.push_back(lines[std::size_t(s)]);
    auto coarse = cornersOf(sideLines);
    if (!coarse) return makeError(ErrorCode::Degenerate, "structure: walls: two adjacent wall lines are parallel");
    // Orient normals into the room: the room's interior lies on the positive side.
    const bool ccw = signedArea(*coarse) > 0;
    if (!ccw) {
        std::reverse(sideLines.begin(), sideLines.end());
        coarse = cornersOf(sideLines);
    }
    const std::size_t n = sideLines.size();
    std::vector<double> rms(n, 0);
    std::vector<std::size_t> counts(n, 0);
    const double zLo = out.floor.z + 0.05, zHi = out.ceiling.z - 0.05;
    for (std::size_t i = 0; i < n; ++i) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "structure: walls cancelled");
        const Eigen::Vector2d a = (*coarse)[i], b = (*coarse)[(i + 1) % n];
        Line2& l = sideLines[i];
        const Eigen::Vector2d e = (b - a).normalized();
        l.n = Eigen::Vector2d(-e.y(), e.x());
        l.c = -l.n.dot(a);
        // A side without enough points of its own (a gap of a partial scan bridged in the top
        // view) keeps its top-view line and reports 0 points, so it reads as unsupported.
        // The cleared space of a sparse scan ends on the returns themselves, which are few, so
        // its boundary is not held to the band's cell (PCL's two stations of one room disagree
        // by 20 cm on its width when it is).
        const double behind = carved ? p.wallAssignM : std::max(p.wallAssignM, 2 * cell);
        if (Line2 fitted = l; fitSide(c, a, b, zLo, zHi, p, behind, fitted, rms[i], counts[i])) l = fitted;
        else {
            counts[i] = 0;
            rms[i] = 0;
            ctx.info("structure: walls: side " + std::to_string(i + 1) + " has too few points to fit; kept its top-view line");
        }
        ctx.report(double(i + 1) / double(n));
    }
    auto fine = cornersOf(sideLines);
    if (!fine) return makeError(ErrorCode::Degenerate, "structure: walls: two adjacent fitted walls are parallel");
    out.polygon = *fine;
    out.walls.clear();
    for (std::size_t i = 0; i < n; ++i) {
        Wall w;
        w.id = "W" + std::to_string(i + 1);
        w.start = out.polygon[i];
        w.end = out.polygon[(i + 1) % n];
        const Eigen::Vector2d e = (w.end - w.start).normalized();
        const Eigen::Vector2d inward(-e.y(), e.x());
        w.plane = Eigen::Vector4d(inward.x(), inward.y(), 0, -inward.dot(w.start));
        w.heightM = out.ceiling.z - out.floor.z;
        w.rmsM = rms[i];
        w.points = counts[i];
        if ((w.end - w.start).norm() < p.minWallLengthM)
            return makeError(ErrorCode::Degenerate, "structure: walls: wall " + w.id + " is shorter than min_wall_length_m");
        out.walls.push_back(w);
    }
    return {};
}

} // namespace scantag::structure::detail
