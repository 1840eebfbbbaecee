// Structure detection on simulated furnished rooms (rect, L, skew) against their ground truth,
// before and after RFID refinement; plus cancel and degenerate input.
#include "test_structure_common.h"

#include <cmath>
#include <stop_token>

namespace scantag::structure {
namespace {

using testing::room;
using sim::RoomLayout;

// Each room also runs with moldings (skirting, crown, architraves), which must change nothing the
// other checks measure.
struct Case { RoomLayout layout; std::uint64_t seed; bool moldings = false; };

// The case's name, for the test name and for gtest's printout of the parameter (without it gtest
// prints the struct's bytes, padding included, and CTest names changed from build to build).
std::string nameOf(const Case& c) {
    return std::string(sim::toString(c.layout)) + "_seed" + std::to_string(c.seed) + (c.moldings ? "_moldings" : "");
}
void PrintTo(const Case& c, std::ostream* os) { *os << nameOf(c); }

class StructureOnRoom : public ::testing::TestWithParam<Case> {
protected:
    static const sim::SceneSpec& truthOf(const Case& c) { return room(c.layout, c.seed, 0.2, c.moldings).scene; }
};

const StructureResult& detected(const Case& c, bool withTags) { return testing::detected(c.layout, c.seed, c.moldings, withTags); }

// Tolerances below are about 2-3x what these rooms measure (figure in brackets: the worst over the
// twelve cases, docs/benchmarks.md "Test tolerances") and what the 150-room sweep measures, so a
// regression of a few times fails rather than one of ten.
TEST_P(StructureOnRoom, FloorAndCeilingWithinMillimetres) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), false);
    EXPECT_NEAR(r.floor.z, truth.floorZ, 0.0003);     // [0.12 mm; sweep 0.1 mm]
    EXPECT_NEAR(r.ceiling.z, truth.ceilingZ, 0.004);  // [1.42 mm; sweep <= 1.6 mm, benches <= 2.0 mm]
    EXPECT_GT(r.floor.normal.z(), std::cos(0.5 * M_PI / 180));
}

TEST_P(StructureOnRoom, EveryWallFoundNoFalseWall) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), false);
    ASSERT_EQ(r.walls.size(), truth.walls.size());
    for (const auto& tw : truth.walls) {
        const Wall* w = testing::matchWall(r, tw);
        ASSERT_NE(w, nullptr) << tw.id;
        EXPECT_LT(testing::angleDeg(w->plane.head<2>(), tw.plane.head<2>()), 0.5) << tw.id;
        // Plane offset: the true wall's ends against the fitted plane.
        for (const Eigen::Vector2d& e : {tw.start, tw.end})
            EXPECT_LT(std::abs(w->plane.head<2>().dot(e) + w->plane.w()), 0.005) << tw.id; // [2.03 mm; sweep <= 1.9 mm]
        // Endpoints (corners, including the non-orthogonal ones).
        EXPECT_LT((w->start - tw.start).norm(), 0.006) << tw.id; // [2.13 mm; sweep <= 2.8 mm]
        EXPECT_LT((w->end - tw.end).norm(), 0.006) << tw.id;
        EXPECT_LT(w->rmsM, 0.006) << tw.id; // [3.71 mm: 3 mm range noise plus moldings]
    }
}

TEST_P(StructureOnRoom, OpeningsFoundWithTheirKindNoFalseOnes) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), false);
    EXPECT_EQ(r.openings.size(), truth.openings.size());
    for (const auto& to : truth.openings) {
        const Opening* o = testing::matchOpening(r, to);
        ASSERT_NE(o, nullptr) << to.id << " " << sim::toString(to.type) << (to.open ? " open" : " closed") << " on " << to.wall
                              << ": " << testing::labelsUnder(r, truth, to);
        EXPECT_EQ(o->kind, testing::kindOf(to.type)) << to.id;
        // Edges bounded by wall surface are measured; edges behind a curtain are only bounds.
        const bool firmU = o->firmLeft && o->firmRight, firmZ = o->firmBottom && o->firmTop;
        if (firmU) EXPECT_NEAR(o->widthM(), to.widthM, 0.03) << to.id;
        else EXPECT_LT(o->widthM(), to.widthM + 0.3) << to.id;
        if (firmZ) EXPECT_NEAR(o->heightM(), to.heightM, 0.03) << to.id;
        if (firmU && firmZ) EXPECT_LT((o->centre - to.centre).norm(), 0.03) << to.id;
    }
}

// Each firm edge on its own, without tags: on the reveal where a scanner sees it (to a few mm),
// else from the label image (its boundary cell, to under two cm). Edges moved onto their reveals
// were 0.5-1.5 cm inside the opening before (OpeningEdges.cpp).
TEST_P(StructureOnRoom, FirmOpeningEdgesLieWithinMillimetresOfTheTruth) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), false);
    int onReveal = 0, edges = 0;
    for (const auto& to : truth.openings) {
        const Opening* o = testing::matchOpening(r, to);
        ASSERT_NE(o, nullptr) << to.id;
        const Wall* w = nullptr;
        for (const Wall& x : r.walls) if (x.id == o->wall) w = &x;
        ASSERT_NE(w, nullptr);
        const double uc = (to.centre.head<2>() - w->start).dot((w->end - w->start).normalized());
        const double err[4] = {o->u0 - (uc - 0.5 * to.widthM), o->u1 - (uc + 0.5 * to.widthM), o->z0 - to.sillM,
                               o->z1 - (to.sillM + to.heightM)};
        const bool firm[4] = {o->firmLeft, o->firmRight, o->firmBottom && to.type != sim::OpeningType::Door, o->firmTop};
        const char* name[4] = {"left", "right", "bottom", "top"};
        for (int k = 0; k < 4; ++k) {
            if (!firm[k]) continue;
            ++edges;
            onReveal += std::abs(err[k]) < 0.004;
            EXPECT_LT(std::abs(err[k]), 0.02) << to.id << " " << name[k];
        }
    }
    // Most reveals face some scanner; the rest keep the label image's estimate.
    ASSERT_GT(edges, 0);
    EXPECT_GE(onReveal, edges * 3 / 4) << onReveal << " of " << edges << " firm edges within 4 mm";
}

TEST_P(StructureOnRoom, TagsSnapOpeningsToTheirSizeAndGiveEpcs) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), true);
    ASSERT_EQ(r.openings.size(), truth.openings.size());
    for (const auto& to : truth.openings) {
        const Opening* o = testing::matchOpening(r, to);
        ASSERT_NE(o, nullptr) << to.id;
        EXPECT_EQ(o->tag, to.tag) << to.id;
        EXPECT_EQ(o->kind, testing::kindOf(to.type)) << to.id;
        // The size is the tag's, which tags.csv rounds to the millimetre.
        EXPECT_NEAR(o->widthM(), to.widthM, 0.0015) << to.id;  // [0.50 mm; benches 0.5 mm]
        EXPECT_NEAR(o->heightM(), to.heightM, 0.0015) << to.id;
        EXPECT_NEAR(o->z0, to.sillM, 0.006) << to.id;                // [2.79 mm]
        EXPECT_LT((o->centre - to.centre).norm(), 0.015) << to.id;  // [6.08 mm]
    }
    for (const auto& tw : truth.walls) {
        const Wall* w = testing::matchWall(r, tw);
        ASSERT_NE(w, nullptr);
        EXPECT_EQ(w->tag, tw.tag) << tw.id;
    }
    EXPECT_EQ(r.floor.tag, truth.floorTag);
    EXPECT_EQ(r.ceiling.tag, truth.ceilingTag);
    for (const auto& t : r.tags) {
        EXPECT_NE(t.status, "count-mismatch") << t.epc << " " << t.change;
        if (t.element == "wall" || t.element == "opening" || t.element == "column")
            EXPECT_EQ(t.status, "matched") << t.element << " " << t.epc << " " << t.change;
    }
}

TEST_P(StructureOnRoom, FreeStandingColumns) {
    const auto& truth = truthOf(GetParam());
    const auto& r = detected(GetParam(), false);
    std::size_t expected = 0;
    for (const auto& f : truth.furniture) {
        if (f.type != "column") continue;
        ++expected;
        const Column* best = nullptr;
        for (const Column& c : r.columns)
            if ((c.centre - f.centre.head<2>()).norm() < 0.1) best = &c;
        ASSERT_NE(best, nullptr) << f.id;
        EXPECT_EQ(std::string(toString(best->kind)), f.kind) << f.id;
        EXPECT_LT((best->centre - f.centre.head<2>()).norm(), 0.02) << f.id;
        EXPECT_NEAR(best->sizeM, f.dimsM.x(), 0.02) << f.id;
    }
    EXPECT_EQ(r.columns.size(), expected);
}

TEST_P(StructureOnRoom, PointUseMarksStructureAndOutside) {
    const auto& r = detected(GetParam(), false);
    ASSERT_EQ(r.use.size(), r.cloud.size());
    std::map<PointUse, std::size_t> n;
    for (PointUse u : r.use) ++n[u];
    EXPECT_GT(n[PointUse::Floor], 1000u);
    EXPECT_GT(n[PointUse::Ceiling], 1000u);
    EXPECT_GT(n[PointUse::Wall], 1000u);
    EXPECT_GT(n[PointUse::Free], 1000u); // the furniture is left for the next stage
    EXPECT_GT(n[PointUse::Outside], 100u); // corridor and outdoors seen through openings
}

INSTANTIATE_TEST_SUITE_P(Rooms, StructureOnRoom,
                         // L seed 2012 is the bundled sample room (cmake/SampleProject.cmake): its walls once
                         // failed to close in the top view. From a sweep of 60 seeds: in L 7 the outlier filter
                         // took the returns of a wall seen only at 70 degrees, the top view leaked and a wall
                         // sat 8 cm in the room; L 5 has a door whose jamb was seen so obliquely its edge
                         // came out 4 cm in; in L 8 (a window's reveal seen far into it) and skew 5 (the far
                         // returns through a curtained window filtered out) a window was taken for a hole; in
                         // L 29 with moldings a column's shadow on a wall left the top view open until 8 cm
                         // cells, two walls kept lines 10-12 cm in front of them, and the column, seen on one
                         // face, was lost.
                         ::testing::Values(Case{RoomLayout::Rectangular, 1}, Case{RoomLayout::LShaped, 2},
                                           Case{RoomLayout::LShaped, 2012}, Case{RoomLayout::Skewed, 3},
                                           Case{RoomLayout::LShaped, 7}, Case{RoomLayout::LShaped, 5},
                                           Case{RoomLayout::LShaped, 8}, Case{RoomLayout::Skewed, 5},
                                           Case{RoomLayout::LShaped, 29, true},
                                           Case{RoomLayout::Rectangular, 1, true}, Case{RoomLayout::LShaped, 2, true},
                                           Case{RoomLayout::Skewed, 3, true}),
                         [](const auto& info) { return nameOf(info.param); });

TEST(Structure, CancelBeforeStartAndMidway) {
    const auto& r = room(RoomLayout::Rectangular, 1);
    std::stop_source src;
    src.request_stop();
    TaskContext ctx;
    ctx.stop = src.get_token();
    auto res = detectStructure(r.scans, StructureParams{}, {}, ctx);
    ASSERT_FALSE(res);
    EXPECT_EQ(res.error().code, ErrorCode::Cancelled);

    std::stop_source mid;
    TaskContext ctx2;
    ctx2.stop = mid.get_token();
    double last = 0;
    ctx2.progress = [&](double f) { last = f; if (f >= 0.5) mid.request_stop(); };
    auto res2 = detectStructure(r.scans, StructureParams{}, {}, ctx2);
    ASSERT_FALSE(res2);
    EXPECT_EQ(res2.error().code, ErrorCode::Cancelled);
    EXPECT_LT(last, 1.0);
}

TEST(Structure, ProgressIsMonotoneAndReachesOne) {
    const auto& r = room(RoomLayout::Rectangular, 1);
    TaskContext ctx;
    std::vector<double> seen;
    ctx.progress = [&](double f) { seen.push_back(f); };
    auto res = detectStructure(r.scans, StructureParams{}, {}, ctx);
    ASSERT_TRUE(res) << res.error().describe();
    ASSERT_FALSE(seen.empty());
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1] - 1e-12);
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST(Structure, EmptyInputIsAClearError) {
    auto none = detectStructure(std::span<const Scan>{}, StructureParams{}, {});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().code, ErrorCode::Degenerate);
    EXPECT_NE(none.error().message.find("no scans"), std::string::npos);
    std::vector<Scan> empty(2);
    auto e = detectStructure(empty, StructureParams{}, {});
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().code, ErrorCode::Degenerate);
    EXPECT_NE(e.error().message.find("no points"), std::string::npos) << e.error().message;
}

Scan gridScan(const std::function<bool(double, double, double)>& keep, double extent, double step) {
    Scan s;
    s.scannerOrigin = Eigen::Vector3d(0, 0, 1.5);
    for (double x = -extent; x <= extent; x += step)
        for (double y = -extent; y <= extent; y += step)
            for (double z : {0.0, 2.7})
                if (keep(x, y, z)) s.cloud.positions.emplace_back(float(x), float(y), float(z));
    return s;
}

TEST(Structure, NoCeilingOrNoWallsIsAClearError) {
    // One horizontal plane: no storey.
    std::vector<Scan> floorOnly{gridScan([](double, double, double z) { return z == 0.0; }, 3, 0.02)};
    auto a = detectStructure(floorOnly, StructureParams{}, {});
    ASSERT_FALSE(a);
    EXPECT_EQ(a.error().code, ErrorCode::Degenerate);
    EXPECT_NE(a.error().message.find("floor and ceiling"), std::string::npos) << a.error().message;
    // Floor and ceiling, no walls: the top view never closes.
    std::vector<Scan> slabs{gridScan([](double, double, double) { return true; }, 3, 0.02)};
    auto b = detectStructure(slabs, StructureParams{}, {});
    ASSERT_FALSE(b);
    EXPECT_EQ(b.error().code, ErrorCode::Degenerate);
    EXPECT_NE(b.error().message.find("walls"), std::string::npos) << b.error().message;
}

// A rig that is not levelled (PCL's room_scan1 has a floor 1.0 and a ceiling 0.7 degrees off):
// the whole room, scans and all, tilted 1.5 degrees. The ceiling then runs 8 cm above and below
// its mean height across the L room, and with the top-view band taken about that flat height the
// detection failed outright.
TEST(Structure, AnUnlevelledRigStillGivesEveryWall) {
    const auto& r = room(RoomLayout::LShaped, 2);
    const Eigen::Isometry3d tilt(Eigen::AngleAxisd(1.5 * M_PI / 180, Eigen::Vector3d(0.6, 0.8, 0)));
    std::vector<Scan> scans = r.scans;
    for (auto& s : scans) s.worldFromScan = tilt * s.worldFromScan;
    auto res = detectStructure(scans, StructureParams{}, {});
    ASSERT_TRUE(res) << res.error().describe();
    EXPECT_NEAR(std::acos(res->ceiling.normal.z()) * 180 / M_PI, 1.5, 0.2);
    ASSERT_EQ(res->walls.size(), r.scene.walls.size());
    for (const auto& tw : r.scene.walls) {
        // In plan a wall moves by up to its height x sin(1.5 deg), 7 cm at the ceiling; the fit
        // averages over the height.
        const Wall* w = testing::matchWall(*res, tw);
        ASSERT_NE(w, nullptr) << tw.id;
        EXPECT_LT((w->start - tw.start).norm(), 0.08) << tw.id;
        EXPECT_LT((w->end - tw.end).norm(), 0.08) << tw.id;
    }
}

TEST(Structure, UnmatchedTagsAreReportedNotForced) {
    const auto& r = room(RoomLayout::Rectangular, 1);
    std::vector<rfid::TagRecord> tags = r.tags;
    rfid::TagRecord bogus;
    bogus.epc = "30340000000000000000beef";
    bogus.element = rfid::Element::Opening;
    bogus.kind = rfid::Kind::Window;
    bogus.widthM = 3.9;
    bogus.heightM = 0.2;
    tags.push_back(bogus);
    auto res = detectStructure(r.scans, StructureParams{}, tags);
    ASSERT_TRUE(res) << res.error().describe();
    bool reported = false;
    for (const auto& t : res->tags)
        if (t.epc == bogus.epc) { reported = true; EXPECT_EQ(t.status, "unmatched"); EXPECT_TRUE(t.matched.empty()); }
    EXPECT_TRUE(reported);
    for (const auto& o : res->openings) EXPECT_NE(o.tag, bogus.epc);
}

TEST(Structure, ParameterSetDefaultsMatchTheStruct) {
    const ParameterSet set = structureParameters();
    const StructureParams fromSet = StructureParams::from(set), plain;
    EXPECT_EQ(fromSet.voxelSizeM, plain.voxelSizeM);
    EXPECT_EQ(fromSet.wallBandBelowCeilingM, plain.wallBandBelowCeilingM);
    EXPECT_EQ(fromSet.tagToleranceM, plain.tagToleranceM);
    EXPECT_EQ(fromSet.threads, plain.threads);
    ParameterSet bad("other", {});
    auto res = detectStructure(std::span<const Scan>{}, bad, {});
    ASSERT_FALSE(res);
    EXPECT_EQ(res.error().code, ErrorCode::InvalidArgument);
}

} // namespace
} // namespace scantag::structure
