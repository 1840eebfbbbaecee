// Scene generation: determinism, option checks and the layout's known properties.
#include "test_sim_common.h"

#include <cmath>
#include <set>

using namespace scantag;
using namespace scantag::sim;
using namespace scantag::sim::testing;

TEST(SimScene, SameSeedSameSceneDifferentSeedDifferentScene) {
    SceneOptions o;
    o.seed = 7;
    const SceneSpec a = sceneOrDie(o), b = sceneOrDie(o);
    ScanOptions so;
    EXPECT_EQ(groundTruthJson(a, so), groundTruthJson(b, so));
    EXPECT_EQ(tagsCsv(a), tagsCsv(b));
    EXPECT_EQ(picksCsv(a, 0.002, 3), picksCsv(b, 0.002, 3));
    o.seed = 8;
    const SceneSpec c = sceneOrDie(o);
    EXPECT_NE(groundTruthJson(a, so), groundTruthJson(c, so));
    EXPECT_NE(a.roomPolygon[1], c.roomPolygon[1]);
}

TEST(SimScene, RejectsOptionsOutOfRange) {
    SceneOptions o;
    o.scannerCount = 5;
    auto r = makeScene(o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::InvalidArgument);
    EXPECT_NE(r.error().message.find("scanner count 5"), std::string::npos);
    o.scannerCount = 3;
    o.targetCount = 2;
    EXPECT_FALSE(makeScene(o).ok());
    EXPECT_FALSE(parseLayout("round").ok());
    EXPECT_EQ(parseLayout("L").value(), RoomLayout::LShaped);
}

TEST(SimScene, LayoutsHaveTheirShapeAndFurniture) {
    for (RoomLayout layout : {RoomLayout::Rectangular, RoomLayout::LShaped, RoomLayout::Skewed}) {
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
            SceneOptions o;
            o.seed = seed;
            o.layout = layout;
            o.scannerCount = 2 + int(seed % 3);
            SCOPED_TRACE(std::string(toString(layout)) + " seed " + std::to_string(seed));
            const SceneSpec s = sceneOrDie(o);
            EXPECT_EQ(s.roomPolygon.size(), layout == RoomLayout::LShaped ? 6u : 4u);
            EXPECT_EQ(s.walls.size(), s.roomPolygon.size());
            EXPECT_GE(s.ceilingZ, 2.5);
            EXPECT_LE(s.ceilingZ, 3.2);
            EXPECT_EQ(s.floorZ, 0.0);
            // Right angles everywhere except the skewed room, which has exactly two oblique corners.
            int oblique = 0;
            for (std::size_t i = 0; i < s.walls.size(); ++i) {
                const Eigen::Vector2d a = (s.walls[i].end - s.walls[i].start).normalized();
                const auto& next = s.walls[(i + 1) % s.walls.size()];
                const Eigen::Vector2d b = (next.end - next.start).normalized();
                if (std::abs(a.dot(b)) > 0.05) ++oblique;
            }
            EXPECT_EQ(oblique, layout == RoomLayout::Skewed ? 2 : 0);
            std::multiset<std::string> types;
            for (const auto& f : s.furniture) types.insert(f.type);
            for (const char* t : {"table", "wardrobe", "chair"}) EXPECT_GE(types.count(t), 1u) << t;
            for (const auto& f : s.furniture)
                if (f.type == "table") {
                    EXPECT_GE(f.topHeightM, 0.72);
                    EXPECT_LE(f.topHeightM, 0.76);
                }
            ASSERT_EQ(int(s.scanners.size()), o.scannerCount);
            for (const auto& sc : s.scanners) {
                const Eigen::Vector3d t = sc.worldFromScan.translation();
                EXPECT_GE(t.z(), 1.4);
                EXPECT_LE(t.z(), 1.7);
                EXPECT_NEAR(sc.worldFromScan.linear()(2, 2), 1.0, 1e-12); // levelled: yaw only
            }
            ASSERT_GE(s.targets.size(), 4u);
            double zMin = 1e9, zMax = -1e9;
            for (const auto& t : s.targets) {
                EXPECT_EQ(t.radiusM, 0.0725);
                zMin = std::min(zMin, t.centre.z());
                zMax = std::max(zMax, t.centre.z());
            }
            EXPECT_GT(zMax - zMin, 0.5);
            // The first four are seen by every scanner.
            for (std::size_t t = 0; t < 4; ++t)
                for (std::size_t k = 0; k < s.scanners.size(); ++k) EXPECT_TRUE(targetVisible(s, t, k)) << t << " " << k;
            // Non-collinear: T3 is well off the line T1-T2.
            const Eigen::Vector3d u = (s.targets[1].centre - s.targets[0].centre).normalized();
            const Eigen::Vector3d v = s.targets[2].centre - s.targets[0].centre;
            EXPECT_GT((v - v.dot(u) * u).norm(), 0.9);
        }
    }
}

TEST(SimScene, WallPlanesFaceIntoTheRoom) {
    const SceneSpec s = sceneOrDie(SceneOptions{});
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& v : s.roomPolygon) c += v;
    c /= double(s.roomPolygon.size());
    for (const auto& w : s.walls) {
        EXPECT_NEAR(w.plane.head<3>().norm(), 1.0, 1e-12);
        EXPECT_NEAR(planeDistance(w.plane, {w.start.x(), w.start.y(), 1}), 0.0, 1e-12);
        EXPECT_NEAR(planeDistance(w.plane, {w.end.x(), w.end.y(), 1}), 0.0, 1e-12);
        EXPECT_GT(planeDistance(w.plane, {c.x(), c.y(), 1}), 0.5) << w.id;
    }
}

TEST(SimScene, EmptyRoomHasNoFurniture) {
    SceneOptions o;
    o.furnished = false;
    const SceneSpec s = sceneOrDie(o);
    EXPECT_TRUE(s.furniture.empty());
    EXPECT_TRUE(s.decor.empty());
    EXPECT_GE(s.targets.size(), 4u);
    EXPECT_FALSE(s.openings.empty());
}

TEST(SimScene, MoldingsAddOnlyMoldingsAndTheirTags) {
    for (RoomLayout layout : {RoomLayout::Rectangular, RoomLayout::LShaped, RoomLayout::Skewed}) {
        SceneOptions o;
        o.seed = 11;
        o.layout = layout;
        const SceneSpec plain = sceneOrDie(o);
        o.moldings = true;
        const SceneSpec framed = sceneOrDie(o);
        // Everything else is the same scene: walls, openings, furniture, targets, scanners, and the
        // tags of the other elements with their serials.
        ASSERT_EQ(plain.walls.size(), framed.walls.size());
        ASSERT_EQ(plain.openings.size(), framed.openings.size());
        ASSERT_EQ(plain.furniture.size(), framed.furniture.size());
        for (std::size_t i = 0; i < plain.furniture.size(); ++i)
            EXPECT_EQ(plain.furniture[i].centre, framed.furniture[i].centre) << plain.furniture[i].id;
        for (std::size_t i = 0; i < plain.scanners.size(); ++i)
            EXPECT_TRUE(plain.scanners[i].worldFromScan.isApprox(framed.scanners[i].worldFromScan));
        ASSERT_EQ(framed.tags.size(), plain.tags.size() + framed.moldings.size());
        for (std::size_t i = 0; i < plain.tags.size(); ++i) EXPECT_EQ(plain.tags[i].epc, framed.tags[i].epc);
        EXPECT_TRUE(plain.moldings.empty());
        // Every wall has skirting, every door an architrave that the skirting stops at.
        std::set<std::string> skirted, framedOpenings;
        for (const auto& m : framed.moldings) {
            EXPECT_GT(m.depthM, 0.01) << m.id;
            EXPECT_LT(m.depthM, 0.025) << m.id;
            EXPECT_GT(m.u1, m.u0) << m.id;
            EXPECT_GT(m.z1, m.z0) << m.id;
            EXPECT_FALSE(m.tag.empty()) << m.id;
            if (m.kind == "skirting") skirted.insert(m.wall);
            if (m.kind == "architrave") framedOpenings.insert(m.opening);
        }
        EXPECT_EQ(skirted.size(), framed.walls.size());
        for (const auto& op : framed.openings) {
            if (op.type != OpeningType::Door) continue;
            EXPECT_TRUE(framedOpenings.count(op.id)) << op.id;
            for (const auto& m : framed.moldings)
                if (m.kind == "skirting" && m.wall == op.wall)
                    EXPECT_TRUE(m.u1 <= op.offsetM - 0.5 * op.widthM - 0.05 || m.u0 >= op.offsetM + 0.5 * op.widthM + 0.05)
                        << m.id << " runs into door " << op.id;
        }
        const std::string csv = tagsCsv(framed);
        EXPECT_NE(csv.find(",molding,wall,"), std::string::npos);
        EXPECT_NE(csv.find(",molding,door,"), std::string::npos);
        EXPECT_NE(groundTruthJson(framed, ScanOptions{}).find("\"moldings\""), std::string::npos);
    }
}
