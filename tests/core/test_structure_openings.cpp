// Opening detection on hand-made wall label images (no simulated room), so each rule of
// OpeningDetector is pinned on its own: a glazed window with nothing in range behind it shows
// only its reveal as seen-through cells, a curtain hides part of even that, and clutter in front
// of a wall (occluded cells with stray through-rays) is no opening.
#include "core/structure/Stages.h"

#include <gtest/gtest.h>

namespace scantag::structure {
namespace {

constexpr double kCellM = 0.02;

struct WallImage {
    StructureParams params;
    StructureResult result;
    std::vector<detail::WallEvidence> evidence{1};

    // A 4 m x 2.6 m wall of plain surface seen from the room.
    WallImage() {
        Wall w;
        w.id = "W1";
        w.start = {0, 0};
        w.end = {4, 0};
        w.plane = {0, 1, 0, 0};
        w.heightM = 2.6;
        w.labels.cols = 200;
        w.labels.rows = 130;
        w.labels.cellM = kCellM;
        w.labels.cells.assign(200 * 130, CellLabel::Occupied);
        result.walls.push_back(w);
        auto& ev = evidence[0];
        ev.depthBehind.assign(200 * 130, 0.f);
        ev.onPlane.assign(200 * 130, 6);
        ev.through.assign(200 * 130, 0);
    }
    // Cells [c0, c1] x [r0, r1] get the label; empty cells are seen through to depthM behind.
    void fill(int c0, int c1, int r0, int r1, CellLabel l, float depthM = 0.15f) {
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
                const std::size_t i = std::size_t(r) * 200 + std::size_t(c);
                result.walls[0].labels.cells[i] = l;
                evidence[0].onPlane[i] = l == CellLabel::Occupied ? 6 : 0;
                evidence[0].through[i] = l == CellLabel::Empty ? 6 : 0;
                evidence[0].depthBehind[i] = l == CellLabel::Empty ? depthM : 0.f;
            }
    }
    // A glazed window at u 1.6..2.6 m, z 0.9..2.2 m: nothing in range behind the glass (unseen),
    // only the reveal returns from behind the plane: sill and head two cells deep, jambs four.
    void glazedWindow(bool leftJamb, bool rightJamb) {
        fill(80, 129, 45, 109, CellLabel::Unseen);
        fill(80, 129, 45, 46, CellLabel::Empty);
        fill(80, 129, 108, 109, CellLabel::Empty);
        if (leftJamb) fill(80, 83, 45, 109, CellLabel::Empty);
        if (rightJamb) fill(126, 129, 45, 109, CellLabel::Empty);
    }
    const std::vector<Opening>& detect() {
        const Status s = detail::detectOpenings(params, evidence, result);
        EXPECT_TRUE(s) << s.error().describe();
        return result.openings;
    }
};

TEST(OpeningDetector, CurtainedGlazedWindowIsFoundFromItsRevealAlone) {
    WallImage w;
    w.glazedWindow(false, true);
    w.fill(70, 100, 40, 125, CellLabel::Occluded); // a curtain over the window's left part
    const auto& o = w.detect();
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0].kind, OpeningKind::Window); // the reveal is only a wall's thickness deep
    EXPECT_TRUE(o[0].firmRight);
    EXPECT_NEAR(o[0].u1, 2.6, 0.03);
    EXPECT_FALSE(o[0].firmLeft); // behind the curtain: only a bound
    EXPECT_LE(o[0].u0, 1.6 + 0.03);
    EXPECT_GE(o[0].u0, 1.4 - 0.03);
    EXPECT_NEAR(o[0].z0, 0.9, 0.03);
    EXPECT_GE(o[0].z1, 2.2 - 0.03);
}

TEST(OpeningDetector, WindowWithBothJambsHiddenIsFoundFromSillAndHead) {
    WallImage w;
    w.glazedWindow(false, false);
    w.fill(70, 95, 40, 125, CellLabel::Occluded);
    w.fill(115, 140, 40, 125, CellLabel::Occluded);
    const auto& o = w.detect();
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0].kind, OpeningKind::Window);
    EXPECT_LE(o[0].u0, 1.6 + 0.03);
    EXPECT_GE(o[0].u1, 2.6 - 0.03);
    EXPECT_NEAR(o[0].z0, 0.9, 0.03);
}

TEST(OpeningDetector, InteriorOpeningLookingIntoANearRoomIsAHole) {
    WallImage w;
    w.fill(80, 129, 45, 109, CellLabel::Empty, 1.5f);
    const auto& o = w.detect();
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0].kind, OpeningKind::Hole);
    EXPECT_NEAR(o[0].widthM(), 1.0, 0.03);
    EXPECT_NEAR(o[0].heightM(), 1.3, 0.03);
}

TEST(OpeningDetector, WardrobeAndCurtainWithStrayThroughRaysAreNoOpening) {
    WallImage w;
    w.fill(10, 60, 0, 100, CellLabel::Occluded);   // a wardrobe against the wall
    w.fill(120, 160, 20, 125, CellLabel::Occluded); // a curtain over plain wall
    for (int k = 0; k < 12; ++k) w.fill(12 + 4 * k, 12 + 4 * k, 5 + 7 * k, 5 + 7 * k, CellLabel::Empty, 0.3f);
    w.fill(130, 133, 60, 61, CellLabel::Empty, 0.3f); // a few grazing rays in a small clump
    w.fill(20, 40, 110, 110, CellLabel::Empty, 0.3f); // a one-cell line of through-rays above it
    EXPECT_TRUE(w.detect().empty());
}

} // namespace
} // namespace scantag::structure
