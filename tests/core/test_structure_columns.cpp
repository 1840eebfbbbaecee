// Free-standing columns with known truth: an unfurnished simulated room gets one cylindrical and
// one square (rotated) column at places clear of the walls, scanners and targets; detection must
// find both with the right kind, centre, size and (square) rotation, and nothing else.
#include "test_structure_common.h"

#include "core/sim/Primitive.h"
#include "core/structure/Stages.h"

#include <cmath>
#include <sstream>

namespace scantag::structure {
namespace {

struct ColumnTruth { std::string kind; Eigen::Vector2d centre; double sizeM; double yawDeg; };

struct ColumnRoom {
    sim::SceneSpec scene;
    std::vector<ColumnTruth> truth;
    StructureResult result;
};

// A spot at least `clear` from every wall, scanner, target and already chosen spot.
std::optional<Eigen::Vector2d> freeSpot(const sim::SceneSpec& s, const std::vector<Eigen::Vector2d>& taken, double clear) {
    Eigen::AlignedBox2d box;
    for (const auto& p : s.roomPolygon) box.extend(p);
    for (double y = box.min().y() + clear; y < box.max().y() - clear; y += 0.1)
        for (double x = box.min().x() + clear; x < box.max().x() - clear; x += 0.1) {
            const Eigen::Vector2d q(x, y);
            if (detail::signedDistanceInside(s.roomPolygon, q) < clear) continue;
            bool ok = true;
            for (const auto& sc : s.scanners) ok = ok && (sc.worldFromScan.translation().head<2>() - q).norm() > 1.0;
            for (const auto& t : s.targets) ok = ok && (t.centre.head<2>() - q).norm() > 0.6;
            for (const auto& t : taken) ok = ok && (t - q).norm() > 1.2;
            if (ok) return q;
        }
    return std::nullopt;
}

const ColumnRoom& columnRoom() {
    static const ColumnRoom room = [] {
        ColumnRoom r;
        sim::SceneOptions o;
        o.seed = 4;
        o.furnished = false;
        auto scene = sim::makeScene(o);
        if (!scene) throw std::runtime_error(scene.error().describe());
        r.scene = std::move(*scene);
        const sim::Material m{0.7, {225, 225, 220}, false};
        std::vector<Eigen::Vector2d> taken;
        for (const ColumnTruth& c : {ColumnTruth{"cylinder", {}, 0.36, 0}, ColumnTruth{"square", {}, 0.34, 20}}) {
            auto at = freeSpot(r.scene, taken, 0.7);
            if (!at) throw std::runtime_error("column test: no free spot in the room");
            taken.push_back(*at);
            ColumnTruth t = c;
            t.centre = *at;
            const double h = r.scene.ceilingZ;
            if (t.kind == "cylinder")
                r.scene.primitives.push_back(sim::makeCylinder(t.centre, -0.05, h + 0.05, 0.5 * t.sizeM, m, sim::SurfaceRole::Column, "K1"));
            else
                r.scene.primitives.push_back(sim::makeBox({t.centre.x(), t.centre.y(), 0.5 * h}, {t.sizeM, t.sizeM, h + 0.1},
                                                          t.yawDeg * M_PI / 180, m, sim::SurfaceRole::Column, "K2"));
            r.truth.push_back(t);
        }
        r.result = testing::detectedWithDefaults(testing::scansAtTruePoses(r.scene));
        return r;
    }();
    return room;
}

TEST(StructureColumns, CylinderAndSquareFoundWithCentreSizeAndKind) {
    const ColumnRoom& r = columnRoom();
    std::ostringstream found;
    for (const Column& c : r.result.columns)
        found << c.id << ' ' << toString(c.kind) << " at " << c.centre.transpose() << " size " << c.sizeM << " rms " << c.rmsM << "; ";
    ASSERT_EQ(r.result.columns.size(), r.truth.size()) << found.str();
    for (const ColumnTruth& t : r.truth) {
        const Column* best = nullptr;
        for (const Column& c : r.result.columns)
            if ((c.centre - t.centre).norm() < 0.15) best = &c;
        ASSERT_NE(best, nullptr) << t.kind << " at " << t.centre.transpose();
        EXPECT_EQ(std::string(toString(best->kind)), t.kind);
        EXPECT_LT((best->centre - t.centre).norm(), 0.02) << t.kind;
        EXPECT_NEAR(best->sizeM, t.sizeM, 0.02) << t.kind;
        if (t.kind == "square") {
            const double d = std::fmod(std::abs(best->yawDeg - t.yawDeg), 90.0);
            EXPECT_LT(std::min(d, 90.0 - d), 2.0) << best->yawDeg;
        }
        EXPECT_LT(best->rmsM, 0.01) << t.kind;
    }
}

TEST(StructureColumns, ColumnsDoNotDisturbTheWalls) {
    const ColumnRoom& r = columnRoom();
    ASSERT_EQ(r.result.walls.size(), r.scene.walls.size());
    for (const auto& tw : r.scene.walls) {
        const Wall* w = testing::matchWall(r.result, tw);
        ASSERT_NE(w, nullptr) << tw.id;
        EXPECT_LT((w->start - tw.start).norm(), 0.03) << tw.id;
        EXPECT_LT((w->end - tw.end).norm(), 0.03) << tw.id;
    }
    std::size_t columnPoints = 0;
    for (PointUse u : r.result.use) columnPoints += u == PointUse::Column;
    EXPECT_GT(columnPoints, 500u);
}

} // namespace
} // namespace scantag::structure
