// Openings are rectangles of empty cells (rays went through the wall plane). Each component's
// box is grown across rows and columns that hold no wall surface, i.e. are only occluded or
// unseen, because a curtain or a piece of furniture may hide part of an opening; an edge that
// stops at wall surface is firm, one that stops anywhere else is soft (the tags may move it).
// A poster, a wardrobe or a curtain never creates empty cells (their returns are on or in front
// of the plane), so they cannot make an opening on their own.
#include "core/structure/Stages.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace scantag::structure::detail {

namespace {

constexpr double kWallFractionStop = 0.1; // a row/column this much wall surface bounds an opening
// Of the cells in the final rectangle that were observed at all (empty or occupied), this share
// must be empty: a window half hidden by a curtain and half out of every scanner's view still
// qualifies, a wall with a few stray through-rays does not.
constexpr double kMinEmptyOfObserved = 0.7;
// A reveal (jamb, sill, head) seen obliquely from the scanners covers up to this many cells.
constexpr int kRevealCells = 4;
// Returns no deeper than this behind the plane can be the reveal itself, which is the wall's
// thickness deep: seen at 60 degrees or more, a 15 cm reveal reaches 25 cm and more into the
// opening, past kRevealCells, and its cells say nothing of the space behind. Walls thicker
// than this are rare indoors; a space behind shallower than this (a niche) reads as a window.
constexpr float kRevealDepthM = 0.35f;

struct Box { int c0, c1, r0, r1; }; // inclusive cells

double fraction(const LabelImage& img, bool column, int index, int from, int to, CellLabel l) {
    int n = 0, hit = 0;
    for (int k = from; k <= to; ++k, ++n) hit += (column ? img.at(index, k) : img.at(k, index)) == l;
    return n ? double(hit) / n : 0.0;
}

void addComponentBoxes(const cv::Mat& mask, int minArea, const cv::Mat& skipIfAny, std::vector<Box>& boxes) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<char> skip(std::size_t(n), 0);
    if (!skipIfAny.empty())
        for (int r = 0; r < mask.rows; ++r)
            for (int c = 0; c < mask.cols; ++c)
                if (skipIfAny.at<std::uint8_t>(r, c)) skip[std::size_t(labels.at<int>(r, c))] = 1;
    for (int i = 1; i < n; ++i) {
        if (skip[std::size_t(i)] || stats.at<int>(i, cv::CC_STAT_AREA) < minArea) continue;
        Box b{stats.at<int>(i, cv::CC_STAT_LEFT), 0, stats.at<int>(i, cv::CC_STAT_TOP), 0};
        b.c1 = b.c0 + stats.at<int>(i, cv::CC_STAT_WIDTH) - 1;
        b.r1 = b.r0 + stats.at<int>(i, cv::CC_STAT_HEIGHT) - 1;
        boxes.push_back(b);
    }
}

// The empty cells are not the opening itself, only where rays were seen going through it: behind
// a glazed window with nothing in range beyond, only the reveal (the wall's thickness around the
// frame, a strip one to four cells wide) returns points behind the plane, and a curtain may hide
// part of even that. So a seed is never judged by its own size; the box grown from it is
// (detectOpenings), and a seed is anything that is not speckle.
std::vector<Box> openingSeeds(const cv::Mat& empty, int minCells) {
    // Opening first removes speckle (grazing rays at edges) so that it cannot widen a seed's box,
    // closing then heals ray gaps.
    const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::Mat opened, closed;
    cv::morphologyEx(empty, opened, cv::MORPH_OPEN, k3);
    cv::morphologyEx(opened, opened, cv::MORPH_CLOSE, k3, {-1, -1}, 2);
    std::vector<Box> boxes;
    addComponentBoxes(opened, 1, {}, boxes);
    // The opening also erases strips under three cells wide, such as a sill reveal: keep those
    // that are long enough to be an opening's edge and that no seed above already covers.
    cv::morphologyEx(empty, closed, cv::MORPH_CLOSE, k3, {-1, -1}, 2);
    addComponentBoxes(closed, minCells, opened, boxes);
    return boxes;
}

} // namespace

Status detectOpenings(const StructureParams& p, const std::vector<WallEvidence>& evidence, StructureResult& out) {
    out.openings.clear();
    for (std::size_t w = 0; w < out.walls.size(); ++w) {
        const Wall& wall = out.walls[w];
        const LabelImage& img = wall.labels;
        if (img.cells.empty()) continue;
        const double cell = img.cellM;
        cv::Mat empty(img.rows, img.cols, CV_8U);
        for (int r = 0; r < img.rows; ++r)
            for (int c = 0; c < img.cols; ++c) empty.at<std::uint8_t>(r, c) = img.at(c, r) == CellLabel::Empty ? 255 : 0;
        const int minCells = std::max(2, int(p.minOpeningSizeM / cell));
        std::vector<Box> boxes = openingSeeds(empty, minCells);
        for (Box b : boxes) {
            // Grow each side over rows/columns without wall surface.
            auto growable = [&](bool column, int index, int from, int to) {
                return fraction(img, column, index, from, to, CellLabel::Occupied) < kWallFractionStop;
            };
            bool firm[4] = {false, false, false, false}; // left, right, bottom, top
            for (bool changed = true; changed;) {
                changed = false;
                if (b.c0 > 0 && growable(true, b.c0 - 1, b.r0, b.r1)) { --b.c0; changed = true; }
                if (b.c1 + 1 < img.cols && growable(true, b.c1 + 1, b.r0, b.r1)) { ++b.c1; changed = true; }
                if (b.r0 > 0 && growable(false, b.r0 - 1, b.c0, b.c1)) { --b.r0; changed = true; }
                if (b.r1 + 1 < img.rows && growable(false, b.r1 + 1, b.c0, b.c1)) { ++b.r1; changed = true; }
            }
            firm[0] = b.c0 > 0;                 // stopped by wall surface, not by the wall's end
            firm[1] = b.c1 + 1 < img.cols;
            firm[2] = true;                     // the floor or wall surface
            firm[3] = b.r1 + 1 < img.rows;
            // An edge grown over occlusion is soft: compare the grown box with the empty cells.
            int ec0 = b.c1, ec1 = b.c0, er0 = b.r1, er1 = b.r0, emptyCells = 0, occupiedCells = 0;
            for (int r = b.r0; r <= b.r1; ++r)
                for (int c = b.c0; c <= b.c1; ++c)
                    if (img.at(c, r) == CellLabel::Occupied) ++occupiedCells;
                    else if (img.at(c, r) == CellLabel::Empty) {
                        ++emptyCells;
                        ec0 = std::min(ec0, c); ec1 = std::max(ec1, c); er0 = std::min(er0, r); er1 = std::max(er1, r);
                    }
            const int bw = b.c1 - b.c0 + 1, bh = b.r1 - b.r0 + 1;
            if (bw < minCells || bh < minCells || emptyCells < (minCells / 2) * (minCells / 2) ||
                emptyCells < kMinEmptyOfObserved * (emptyCells + occupiedCells))
                continue;
            const int slack = 3;
            if (ec0 - b.c0 > slack) firm[0] = false;
            if (b.c1 - ec1 > slack) firm[1] = false;
            if (er0 - b.r0 > slack) firm[2] = false;
            if (b.r1 - er1 > slack) firm[3] = false;
            // Firm edges move inside their boundary cells by the share of rays that went through
            // there (cells are labelled whole; the edge rarely falls on a cell border).
            // Rays through an opening and returns on the wall come at different densities (one
            // per voxel at different ranges), so each count is scaled by its density in clean
            // cells: inside the opening and in the wall ring around it.
            const auto& ev = evidence[w];
            auto at = [&](int c, int r) { return std::size_t(r) * std::size_t(img.cols) + std::size_t(c); };
            double rhoT = 0, rhoO = 0;
            int nT = 0, nO = 0;
            for (int r = std::max(0, b.r0 - 3); r <= std::min(img.rows - 1, b.r1 + 3); ++r)
                for (int c = std::max(0, b.c0 - 3); c <= std::min(img.cols - 1, b.c1 + 3); ++c) {
                    const bool inner = r > b.r0 + 1 && r < b.r1 - 1 && c > b.c0 + 1 && c < b.c1 - 1;
                    const bool ring = r < b.r0 - 1 || r > b.r1 + 1 || c < b.c0 - 1 || c > b.c1 + 1;
                    if (inner && img.at(c, r) == CellLabel::Empty) { rhoT += ev.through[at(c, r)]; ++nT; }
                    if (ring && img.at(c, r) == CellLabel::Occupied) { rhoO += ev.onPlane[at(c, r)]; ++nO; }
                }
            rhoT = nT ? std::max(1.0, rhoT / nT) : 1.0;
            rhoO = nO ? std::max(1.0, rhoO / nO) : 1.0;
            auto meanThrough = [&](bool column, int index, int from, int to) {
                if (index < 0 || (column ? index >= img.cols : index >= img.rows)) return 0.0;
                double sum = 0;
                int n = 0;
                for (int k = from + 1; k < to; ++k) {
                    const std::size_t i = column ? at(index, k) : at(k, index);
                    const double t = ev.through[i] / rhoT, o = ev.onPlane[i] / rhoO;
                    if (t + o <= 0) continue;
                    sum += t / (t + o);
                    ++n;
                }
                return n ? sum / n : 0.0;
            };
            double u0 = b.c0, u1 = b.c1 + 1.0, z0 = b.r0, z1 = b.r1 + 1.0;
            if (firm[0]) u0 += 1.0 - meanThrough(true, b.c0, b.r0, b.r1) - meanThrough(true, b.c0 - 1, b.r0, b.r1);
            if (firm[1]) u1 += meanThrough(true, b.c1 + 1, b.r0, b.r1) + meanThrough(true, b.c1, b.r0, b.r1) - 1.0;
            if (firm[2] && b.r0 > 0) z0 += 1.0 - meanThrough(false, b.r0, b.c0, b.c1) - meanThrough(false, b.r0 - 1, b.c0, b.c1);
            if (firm[3]) z1 += meanThrough(false, b.r1 + 1, b.c0, b.c1) + meanThrough(false, b.r1, b.c0, b.c1) - 1.0;
            Opening o;
            o.wall = wall.id;
            o.u0 = u0 * cell;
            o.u1 = std::min(u1 * cell, (wall.end - wall.start).norm());
            o.z0 = z0 * cell;
            o.z1 = std::min(z1 * cell, wall.heightM);
            o.firmLeft = firm[0]; o.firmRight = firm[1]; o.firmBottom = firm[2]; o.firmTop = firm[3];
            o.seenU0 = std::max(ec0 * cell, o.u0);
            o.seenU1 = std::min((ec1 + 1) * cell, o.u1);
            o.seenZ0 = std::max(er0 * cell, o.z0);
            o.seenZ1 = std::min((er1 + 1) * cell, o.z1);
            // What lies behind is measured away from the reveal (its returns are only the wall's
            // thickness deep): off the rim, and deeper than a reveal reaches. A rim of seen-through
            // cells around an interior nothing came back from means the space behind is beyond
            // range: outside, a window. Behind a hole is a room or a corridor, whose surfaces end
            // nearly every ray within reach; through a window many go on to a facade or the ground
            // far off, while the ground close under the sill can end the rest nearer than a
            // corridor's far wall. So a hole needs three quarters of its interior within reach.
            // depthBehindM stays the median over all seen-through cells (what the model reports).
            std::vector<float> depths, inner;
            for (int r = b.r0; r <= b.r1; ++r)
                for (int c = b.c0; c <= b.c1; ++c) {
                    if (img.at(c, r) != CellLabel::Empty) continue;
                    depths.push_back(ev.depthBehind[at(c, r)]);
                    if (r >= er0 + kRevealCells && r <= er1 - kRevealCells && c >= ec0 + kRevealCells && c <= ec1 - kRevealCells &&
                        depths.back() > kRevealDepthM)
                        inner.push_back(depths.back());
                }
            auto quantile = [](std::vector<float>& v, double q) {
                const auto k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
                std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
                return double(v[k]);
            };
            o.depthBehindM = quantile(depths, 0.5);
            const bool beyondRange = inner.empty();
            if (o.z0 <= p.doorFloorGapM) { o.kind = OpeningKind::Door; o.z0 = 0; o.seenZ0 = std::min(o.seenZ0, p.doorFloorGapM); }
            else o.kind = !beyondRange && quantile(inner, 0.75) < p.holeMaxDepthM ? OpeningKind::Hole : OpeningKind::Window;
            // An opening from floor to ceiling leaves no wall above it, yet the wall was found by its
            // surface near the ceiling: what the label image shows as seen through from top to
            // bottom is a wall the rays missed (a sparse scan, a rig off level), not an opening.
            if (o.z0 <= p.doorFloorGapM && o.z1 >= 0.97 * wall.heightM) continue;
            // Two boxes grown into the same opening (a mullion, a curtain) are one.
            bool merged = false;
            for (Opening& prev : out.openings) {
                if (prev.wall != o.wall) continue;
                const double ou = std::min(prev.u1, o.u1) - std::max(prev.u0, o.u0);
                const double oz = std::min(prev.z1, o.z1) - std::max(prev.z0, o.z0);
                if (ou > 0 && oz > 0) {
                    prev.u0 = std::min(prev.u0, o.u0); prev.u1 = std::max(prev.u1, o.u1);
                    prev.z0 = std::min(prev.z0, o.z0); prev.z1 = std::max(prev.z1, o.z1);
                    prev.seenU0 = std::min(prev.seenU0, o.seenU0); prev.seenU1 = std::max(prev.seenU1, o.seenU1);
                    prev.seenZ0 = std::min(prev.seenZ0, o.seenZ0); prev.seenZ1 = std::max(prev.seenZ1, o.seenZ1);
                    merged = true;
                    break;
                }
            }
            if (!merged) out.openings.push_back(o);
        }
    }
    for (std::size_t i = 0; i < out.openings.size(); ++i) {
        Opening& o = out.openings[i];
        o.id = "O" + std::to_string(i + 1);
        placeOpening(o, out);
    }
    return {};
}

} // namespace scantag::structure::detail
