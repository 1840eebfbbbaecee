// Moldings on simulated furnished rooms against their ground truth: every skirting, crown and
// architrave with its profile and depth; none in the same rooms built without moldings, whose
// walls still carry posters, wardrobes and a curtain; and the molding tags.
#include "test_structure_common.h"

#include "core/structure/Stages.h"

#include <cmath>
#include <set>

namespace scantag::structure {
namespace {

using sim::RoomLayout;
using testing::detected;
using testing::room;

struct Case { RoomLayout layout; std::uint64_t seed; };

// The case's name, for the test name and for gtest's printout of the parameter (without it gtest
// prints the struct's bytes, padding included, and CTest names changed from build to build).
std::string nameOf(const Case& c) { return std::string(sim::toString(c.layout)) + "_seed" + std::to_string(c.seed); }
void PrintTo(const Case& c, std::ostream* os) { *os << nameOf(c); }

class MoldingsOnRoom : public ::testing::TestWithParam<Case> {
protected:
    const sim::SceneSpec& truth() const { return room(GetParam().layout, GetParam().seed, 0.2, true).scene; }
    const StructureResult& found(bool withTags) const { return detected(GetParam().layout, GetParam().seed, true, withTags); }
};

MoldingKind kindOf(const std::string& k) { return parseMoldingKind(k).value(); }

// The detected molding of the same kind on the wall matched to the true one: for an architrave
// the one framing the opening matched to the true opening, for a run the one overlapping it most.
const Molding* matchMolding(const StructureResult& r, const sim::SceneSpec& scene, const sim::MoldingSpec& t) {
    const sim::WallSpec* tw = nullptr;
    for (const auto& w : scene.walls) if (w.id == t.wall) tw = &w;
    const Wall* w = tw ? testing::matchWall(r, *tw) : nullptr;
    if (!w) return nullptr;
    std::string opening;
    if (!t.opening.empty())
        for (const auto& to : scene.openings)
            if (to.id == t.opening)
                if (const Opening* o = testing::matchOpening(r, to)) opening = o->id;
    const Molding* best = nullptr;
    double bestOverlap = 0;
    for (const Molding& m : r.moldings) {
        if (m.wall != w->id || m.kind != kindOf(t.kind)) continue;
        if (m.kind == MoldingKind::Architrave) {
            if (!opening.empty() && m.opening == opening) return &m;
            continue;
        }
        const double overlap = std::min(m.u1, t.u1) - std::max(m.u0, t.u0);
        if (overlap > bestOverlap) { bestOverlap = overlap; best = &m; }
    }
    return best;
}

TEST_P(MoldingsOnRoom, EveryMoldingWithItsProfileAndDepthNoFalseOnes) {
    const auto& scene = truth();
    const auto& r = found(false);
    std::set<std::string> matched;
    for (const auto& t : scene.moldings) {
        const Molding* m = matchMolding(r, scene, t);
        ASSERT_NE(m, nullptr) << t.id << " " << t.kind << " on " << t.wall << " " << t.opening;
        EXPECT_TRUE(matched.insert(m->id).second) << m->id << " matched twice";
        EXPECT_NEAR(m->profileM, t.profileM, 0.01) << t.id << " " << t.kind;
        EXPECT_NEAR(m->depthM, t.depthM, 0.003) << t.id << " " << t.kind;
        if (m->kind == MoldingKind::Architrave) {
            // A side behind the curtain is placed from the opening's edge there, which is soft
            // (only a bound); the other sides are measured.
            const Opening* o = nullptr;
            for (const Opening& x : r.openings)
                if (x.id == m->opening) o = &x;
            ASSERT_NE(o, nullptr) << t.id;
            if (o->firmLeft) EXPECT_NEAR(m->u0, t.u0, 0.01) << t.id;
            if (o->firmRight) EXPECT_NEAR(m->u1, t.u1, 0.01) << t.id;
            if (o->firmTop) EXPECT_NEAR(m->z1, t.z1, 0.01) << t.id;
            if (o->firmBottom) EXPECT_NEAR(m->z0, t.z0, 0.01) << t.id;
        } else {
            // A run's ends may be hidden behind furniture: then the true length lies within
            // [length - hidden, length], give or take a run bin at each end.
            EXPECT_GE(t.lengthM, m->lengthM - m->hiddenM - 0.05) << t.id << " " << t.kind;
            EXPECT_LE(t.lengthM, m->lengthM + 0.05) << t.id << " " << t.kind;
            EXPECT_NEAR(m->z1 - m->z0, t.z1 - t.z0, 0.01) << t.id;
        }
    }
    EXPECT_EQ(r.moldings.size(), matched.size());
}

TEST_P(MoldingsOnRoom, NoneInTheSameRoomWithoutMoldings) {
    const auto& r = detected(GetParam().layout, GetParam().seed, false, false);
    for (const Molding& m : r.moldings)
        ADD_FAILURE() << m.id << " " << toString(m.kind) << " on " << m.wall << " u " << m.u0 << ".." << m.u1 << " z " << m.z0
                      << ".." << m.z1 << " depth " << m.depthM;
    EXPECT_TRUE(r.moldings.empty());
}

TEST_P(MoldingsOnRoom, TagsGiveEpcProfileAndDepth) {
    const auto& scene = truth();
    const auto& r = found(true);
    for (const auto& t : scene.moldings) {
        const Molding* m = matchMolding(r, scene, t);
        ASSERT_NE(m, nullptr) << t.id;
        EXPECT_EQ(m->tag, t.tag) << t.id << " " << t.kind << " on " << t.wall;
        EXPECT_NEAR(m->profileM, t.profileM, 0.001) << t.id;
        EXPECT_NEAR(m->depthM, t.depthM, 0.001) << t.id;
    }
    for (const auto& o : r.tags)
        if (o.element == "molding") EXPECT_EQ(o.status, "matched") << o.epc << " " << o.change;
}

INSTANTIATE_TEST_SUITE_P(Rooms, MoldingsOnRoom,
                         ::testing::Values(Case{RoomLayout::Rectangular, 1}, Case{RoomLayout::LShaped, 2},
                                           Case{RoomLayout::Skewed, 3}),
                         [](const auto& info) { return nameOf(info.param); });

// One 4 m wall (y = 0, room towards +y) sampled every 5 mm without noise, with a 10 cm skirting
// 15 mm proud along its whole length, seen from a scanner 2 m in front of it; a few non-finite
// points mixed in. Known truth, no simulator.
struct HandMadeWall {
    StructureResult r;
    Scan scan;
    HandMadeWall() {
        r.floor.z = 0;
        r.ceiling.z = 2.5;
        r.ceiling.centroidXY = r.floor.centroidXY = {2, 1};
        Wall w;
        w.id = "W1";
        w.start = {0, 0};
        w.end = {4, 0};
        w.plane = {0, 1, 0, 0};
        w.heightM = 2.5;
        r.walls.push_back(w);
        scan.scannerOrigin = {2, 2, 1.5};
        for (double u = 0.0025; u < 4; u += 0.005)
            for (double v = 0.0025; v < 2.5; v += 0.005)
                scan.cloud.positions.emplace_back(float(u), v < 0.1 ? 0.015f : 0.0f, float(v));
        for (int k = 0; k < 5; ++k) scan.cloud.positions.emplace_back(std::nanf(""), 0.f, 1.f);
    }
};

TEST(MoldingDetector, ASkirtingOnAHandMadeWall) {
    HandMadeWall h;
    ASSERT_TRUE(detail::detectMoldings(std::span<const Scan>(&h.scan, 1), StructureParams{}, h.r, TaskContext{}));
    ASSERT_EQ(h.r.moldings.size(), 1u);
    const Molding& m = h.r.moldings[0];
    EXPECT_EQ(m.kind, MoldingKind::Skirting);
    EXPECT_EQ(m.wall, "W1");
    EXPECT_NEAR(m.z1, 0.1, 0.003);
    EXPECT_NEAR(m.profileM, 0.1, 0.003);
    EXPECT_NEAR(m.depthM, 0.015, 0.001);
    EXPECT_NEAR(m.u0, 0.0, 1e-9);
    EXPECT_NEAR(m.u1, 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(m.hiddenM, 0.0);
}

TEST(MoldingDetector, DegenerateInputGivesNoMoldingAndNoError) {
    HandMadeWall h;
    // No scans, a wall with a handful of points, a wall seen only edge-on: nothing, and no error.
    EXPECT_TRUE(detail::detectMoldings({}, StructureParams{}, h.r, TaskContext{}));
    EXPECT_TRUE(h.r.moldings.empty());
    Scan few = h.scan;
    few.cloud.positions.resize(10);
    EXPECT_TRUE(detail::detectMoldings(std::span<const Scan>(&few, 1), StructureParams{}, h.r, TaskContext{}));
    EXPECT_TRUE(h.r.moldings.empty());
    Scan grazing = h.scan;
    grazing.scannerOrigin = {-30, 0.5, 1.5};
    EXPECT_TRUE(detail::detectMoldings(std::span<const Scan>(&grazing, 1), StructureParams{}, h.r, TaskContext{}));
    EXPECT_TRUE(h.r.moldings.empty());
    // A flat wall: no skirting.
    Scan flat = h.scan;
    for (auto& q : flat.cloud.positions) q.y() = 0;
    EXPECT_TRUE(detail::detectMoldings(std::span<const Scan>(&flat, 1), StructureParams{}, h.r, TaskContext{}));
    EXPECT_TRUE(h.r.moldings.empty());
    // A flat wall meeting a horizontal surface that the floor fit does not follow (PCL's real
    // room_scan2 showed one under its ceiling): its returns in front of the wall are spread over
    // the whole band, with a median that looks like a depth. Not a molding.
    Scan ledge = flat;
    for (double u = 0.0025; u < 4; u += 0.005)
        for (double o = 0.001; o < 0.03; o += 0.001)
            for (double v = 0.021; v < 0.07; v += 0.005) ledge.cloud.positions.emplace_back(float(u), float(o), float(v));
    EXPECT_TRUE(detail::detectMoldings(std::span<const Scan>(&ledge, 1), StructureParams{}, h.r, TaskContext{}));
    EXPECT_TRUE(h.r.moldings.empty()) << toString(h.r.moldings.front().kind) << " depth " << h.r.moldings.front().depthM;
}

TEST(Moldings, OffByParameterFindsNone) {
    const auto& r = room(RoomLayout::Rectangular, 1, 0.2, true);
    StructureParams p;
    p.detectMoldings = false;
    auto res = detectStructure(r.scans, p, {});
    ASSERT_TRUE(res) << res.error().describe();
    EXPECT_TRUE(res->moldings.empty());
    EXPECT_FALSE(detected(RoomLayout::Rectangular, 1, true, false).moldings.empty());
}

} // namespace
} // namespace scantag::structure
