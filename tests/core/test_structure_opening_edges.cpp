// The reveal stage (OpeningEdges.cpp) on a hand-made wall: a 4 m wall on y = 0 (the room at
// y > 0) with a window hole at u 1.6..2.6 m, z 0.9..2.2 m in a 15 cm thick wall, scanned by one
// scanner that sees the hole's left reveal (it faces +u, the scanner stands at u = 3.2 m) and not
// its right one. The label image's edges come in 12 mm inside the opening, as they did before.
#include "core/structure/Stages.h"

#include <gtest/gtest.h>

#include <random>

namespace scantag::structure {
namespace {

constexpr double kU0 = 1.6, kU1 = 2.6, kZ0 = 0.9, kZ1 = 2.2, kThick = 0.15, kIn = 0.012;

struct RevealWall {
    StructureResult result;
    Scan scan;
    std::mt19937 rng{7};

    RevealWall() {
        result.floor.z = 0;
        result.ceiling.z = 2.6;
        Wall w;
        w.id = "W1";
        w.start = {0, 0};
        w.end = {4, 0};
        w.plane = {0, 1, 0, 0};
        w.heightM = 2.6;
        w.labels.cellM = 0.02;
        result.walls.push_back(w);
        Opening o;
        o.id = "O1";
        o.wall = "W1";
        o.kind = OpeningKind::Window;
        o.u0 = o.seenU0 = kU0 + kIn;
        o.u1 = o.seenU1 = kU1 - kIn;
        o.z0 = o.seenZ0 = kZ0 + kIn;
        o.z1 = o.seenZ1 = kZ1 - kIn;
        result.openings.push_back(o);
        scan.name = "s";
        scan.scannerOrigin = Eigen::Vector3d(3.2, 2.5, 1.5);
    }
    void add(double x, double y, double z) {
        std::normal_distribution<double> noise(0, 0.003);
        const Eigen::Vector3d eye = scan.scannerOrigin, q(x, y, z);
        const Eigen::Vector3d p = q + noise(rng) * (q - eye).normalized(); // range noise along the ray
        scan.cloud.positions.push_back(p.cast<float>());
    }
    // The wall's face around the hole, every 5 mm; `warp` moves the face off the plane by up to
    // that much, as an unlevelled or bent real wall does.
    void face(double warp = 0) {
        for (double u = 1.0; u < 3.2; u += 0.005)
            for (double z = 0.6; z < 2.5; z += 0.005) {
                if (u > kU0 && u < kU1 && z > kZ0 && z < kZ1) continue;
                add(u, warp * std::sin(7 * u + 3 * z), z);
            }
    }
    // The left reveal (x = kU0, from the face back through the wall's thickness).
    void leftReveal() {
        for (double y = 0; y > -kThick; y -= 0.004)
            for (double z = kZ0; z < kZ1; z += 0.005) add(kU0, y, z);
    }
    void sillAndHead() {
        for (double y = 0; y > -kThick; y -= 0.004)
            for (double u = kU0; u < kU1; u += 0.005) {
                add(u, y, kZ0);
                add(u, y, kZ1);
            }
    }
    const Opening& refine() {
        std::vector<Scan> scans{scan};
        const Status s = detail::refineOpeningEdges(scans, StructureParams{}, result, TaskContext{});
        EXPECT_TRUE(s) << s.error().describe();
        return result.openings[0];
    }
};

TEST(OpeningEdges, EdgesWithASeenRevealMoveOntoIt) {
    RevealWall w;
    w.face();
    w.leftReveal();
    w.sillAndHead();
    const Opening& o = w.refine();
    EXPECT_NEAR(o.u0, kU0, 0.002);
    EXPECT_NEAR(o.z0, kZ0, 0.002);
    EXPECT_NEAR(o.z1, kZ1, 0.002);
    EXPECT_DOUBLE_EQ(o.seenU0, o.u0); // a firm edge: the wall is seen up to it
    // The right reveal faces away from the scanner: that edge keeps the label image's estimate.
    EXPECT_DOUBLE_EQ(o.u1, kU1 - kIn);
    // The centre follows the rectangle.
    EXPECT_NEAR(o.centre.x(), 0.5 * (o.u0 + o.u1), 1e-9);
    EXPECT_NEAR(o.centre.z(), 0.5 * (o.z0 + o.z1), 1e-9);
}

// A soft edge is a bound: the box grew over cells nothing saw. Where its reveal was seen all the
// same (a scanner looked through the opening at the jamb while the wall beside it was hidden),
// the edge is measured there and becomes firm; rect 34 with two scans had a closed door 7 cm too
// wide that way.
TEST(OpeningEdges, ASoftEdgeWhoseRevealWasSeenIsMeasured) {
    RevealWall w;
    w.face();
    w.leftReveal();
    w.sillAndHead();
    Opening& o0 = w.result.openings[0];
    o0.firmLeft = false;
    o0.u0 = kU0 - 0.07; // the growth's bound; seenU0 stays where the seen cells end
    const Opening& o = w.refine();
    EXPECT_NEAR(o.u0, kU0, 0.002);
    EXPECT_TRUE(o.firmLeft);
    EXPECT_DOUBLE_EQ(o.seenU0, o.u0);
}

// Behind a curtain there is no reveal to find: the soft edge keeps its bound and stays soft.
TEST(OpeningEdges, ASoftEdgeWithNoRevealIsLeftAlone) {
    RevealWall w;
    w.face();
    w.sillAndHead();
    Opening& o0 = w.result.openings[0];
    o0.firmLeft = false;
    o0.u0 = kU0 - 0.07;
    const double u0 = o0.u0, seen = o0.seenU0;
    const Opening& o = w.refine();
    EXPECT_DOUBLE_EQ(o.u0, u0);
    EXPECT_DOUBLE_EQ(o.seenU0, seen);
    EXPECT_FALSE(o.firmLeft);
    EXPECT_NEAR(o.z0, kZ0, 0.002);
}

TEST(OpeningEdges, AFaceOffItsPlaneIsNoRevealButARevealBesideItStillIs) {
    // A face 2.5 cm off its plane in places puts returns in the reveal band all along the wall
    // side of every edge, up to the edge: that is a level, not a peak, and moves nothing.
    RevealWall w;
    w.face(0.025);
    const Opening& o = w.refine();
    EXPECT_DOUBLE_EQ(o.u0, kU0 + kIn);
    EXPECT_DOUBLE_EQ(o.u1, kU1 - kIn);
    EXPECT_DOUBLE_EQ(o.z0, kZ0 + kIn);
    // A reveal stands far above that level.
    RevealWall r;
    r.face(0.025);
    r.leftReveal();
    EXPECT_NEAR(r.refine().u0, kU0, 0.002);
}

TEST(OpeningEdges, AClosedLeafBehindTheRevealBandDoesNotMoveTheEdge) {
    // A door leaf 5 cm back spans the whole opening; its returns are behind the band.
    RevealWall w;
    w.face();
    w.leftReveal();
    for (double u = kU0; u < kU1; u += 0.005)
        for (double z = kZ0; z < kZ1; z += 0.005) w.add(u, -0.054, z);
    const Opening& o = w.refine();
    EXPECT_NEAR(o.u0, kU0, 0.002);
    // The edges without a seen reveal stay where the label image put them.
    EXPECT_DOUBLE_EQ(o.u1, kU1 - kIn);
    EXPECT_DOUBLE_EQ(o.z0, kZ0 + kIn);
    EXPECT_DOUBLE_EQ(o.z1, kZ1 - kIn);
}

TEST(OpeningEdges, AnEdgeDoesNotTakeTheRevealOfAnOpeningBesideIt) {
    // A second hole starts 1.5 cm right of the first (a thin mullion); the scanner sees its left
    // reveal, 1.5 cm from the first hole's right edge, whose own reveal it does not see.
    RevealWall w;
    w.face();
    w.leftReveal();
    Opening o2 = w.result.openings[0];
    o2.id = "O2";
    o2.u0 = o2.seenU0 = kU1 + 0.015 + kIn;
    o2.u1 = o2.seenU1 = kU1 + 0.5;
    w.result.openings.push_back(o2);
    for (double y = 0; y > -kThick; y -= 0.004)
        for (double z = kZ0; z < kZ1; z += 0.005) w.add(kU1 + 0.015, y, z);
    const Opening& o = w.refine();
    EXPECT_DOUBLE_EQ(o.u1, kU1 - kIn);
    EXPECT_NEAR(w.result.openings[1].u0, kU1 + 0.015, 0.002);
}

TEST(OpeningEdges, CancelledIsReportedAndChangesNothing) {
    RevealWall w;
    w.face();
    w.leftReveal();
    std::stop_source stop;
    stop.request_stop();
    std::vector<Scan> scans{w.scan};
    TaskContext ctx;
    ctx.stop = stop.get_token();
    const Status s = detail::refineOpeningEdges(scans, StructureParams{}, w.result, ctx);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, ErrorCode::Cancelled);
    EXPECT_DOUBLE_EQ(w.result.openings[0].u0, kU0 + kIn);
}

} // namespace
} // namespace scantag::structure
