// Walls whose top-view line is not their face. The top view looks at a band just under the
// ceiling; a bulkhead (a boxed-in duct or beam along a wall) fills that band in front of the wall,
// so the room's outline there runs along the bulkhead's face. PCL's real room_scan1 showed the
// same: its end wall came out 12 cm in front of the surface that most of its points lie on. The
// plane must still be fitted to the wall's face.
#include "test_structure_common.h"

#include "core/sim/Primitive.h"

#include <cmath>

namespace scantag::structure {
namespace {

struct BulkheadRoom {
    sim::SceneSpec scene;
    std::string wall; // the wall under the bulkhead
    StructureResult result;
};

constexpr double kBulkheadDepthM = 0.12, kBulkheadHeightM = 0.15;

const BulkheadRoom& bulkheadRoom() {
    static const BulkheadRoom room = [] {
        BulkheadRoom r;
        sim::SceneOptions o;
        o.seed = 6;
        o.furnished = false;
        auto scene = sim::makeScene(o);
        if (!scene) throw std::runtime_error(scene.error().describe());
        r.scene = std::move(*scene);
        // Along the longest wall, from corner to corner.
        const sim::WallSpec* w = &r.scene.walls.front();
        for (const auto& c : r.scene.walls)
            if ((c.end - c.start).norm() > (w->end - w->start).norm()) w = &c;
        r.wall = w->id;
        const Eigen::Vector2d e = (w->end - w->start).normalized(), in = w->plane.head<2>();
        const Eigen::Vector2d mid = 0.5 * (w->start + w->end) + 0.5 * kBulkheadDepthM * in;
        r.scene.primitives.push_back(sim::makeBox({mid.x(), mid.y(), r.scene.ceilingZ - 0.5 * kBulkheadHeightM},
                                                  {(w->end - w->start).norm(), kBulkheadDepthM, kBulkheadHeightM},
                                                  std::atan2(e.y(), e.x()), sim::Material{0.7, {230, 230, 225}, false},
                                                  sim::SurfaceRole::WallOther, "B1"));
        r.result = testing::detectedWithDefaults(testing::scansAtTruePoses(r.scene));
        return r;
    }();
    return room;
}

TEST(StructureWalls, ABulkheadAlongAWallDoesNotPullTheWallOffItsFace) {
    const BulkheadRoom& r = bulkheadRoom();
    ASSERT_EQ(r.result.walls.size(), r.scene.walls.size());
    for (const auto& tw : r.scene.walls) {
        const Wall* w = testing::matchWall(r.result, tw);
        ASSERT_NE(w, nullptr) << tw.id;
        EXPECT_LT(testing::angleDeg(w->plane.head<2>(), tw.plane.head<2>()), 0.5) << tw.id;
        for (const Eigen::Vector2d& end : {tw.start, tw.end})
            EXPECT_LT(std::abs(w->plane.head<2>().dot(end) + w->plane.w()), 0.01) << tw.id << (tw.id == r.wall ? " (bulkhead)" : "");
        EXPECT_LT((w->start - tw.start).norm(), 0.03) << tw.id;
        EXPECT_LT((w->end - tw.end).norm(), 0.03) << tw.id;
    }
}

TEST(StructureWalls, TheWallUnderABulkheadKeepsItsOpeningsAndGetsNoFalseOne) {
    const BulkheadRoom& r = bulkheadRoom();
    EXPECT_EQ(r.result.openings.size(), r.scene.openings.size());
    for (const auto& to : r.scene.openings) {
        const Opening* o = testing::matchOpening(r.result, to);
        ASSERT_NE(o, nullptr) << to.id << " on " << to.wall << ": " << testing::labelsUnder(r.result, r.scene, to);
        EXPECT_EQ(o->kind, testing::kindOf(to.type)) << to.id;
        if (o->firmLeft && o->firmRight) EXPECT_NEAR(o->widthM(), to.widthM, 0.03) << to.id;
    }
}

// Two scanners on the same side of a column (rect seed 38 with two scans) both lose the same 0.6 m
// of the far wall in its shadow, band and all: no closing up to 64 cm bridged it, the cleared
// space of the fallback gave two parallel neighbouring sides, and detection failed. The band's
// last closing (1.2 m) bridges it: nothing but a shadow or a scan gap breaks the band, which runs
// above every door and window. The door in that shadow no scanner saw; it stays unfound.
TEST(StructureWalls, AWallInTheShadowOfAColumnFromBothScannersIsStillFound) {
    sim::SceneOptions o;
    o.seed = 38;
    o.layout = sim::RoomLayout::Rectangular;
    o.scannerCount = 2;
    auto scene = sim::makeScene(o);
    ASSERT_TRUE(scene) << scene.error().describe();
    const auto scans = testing::scansAtTruePoses(*scene);
    const StructureResult r = testing::detectedWithDefaults(scans);
    ASSERT_EQ(r.walls.size(), scene->walls.size());
    for (const auto& tw : scene->walls) {
        const Wall* w = testing::matchWall(r, tw);
        ASSERT_NE(w, nullptr) << tw.id;
        EXPECT_LT((w->start - tw.start).norm(), 0.03) << tw.id;
        EXPECT_LT((w->end - tw.end).norm(), 0.03) << tw.id;
    }
}

} // namespace
} // namespace scantag::structure
