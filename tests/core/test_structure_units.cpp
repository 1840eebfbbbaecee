// Unit tests of the structure stages that need no simulated room: the voxel grid, the outlier
// filter and the model.json "structure" section.
#include "core/model/Model.h"
#include "core/structure/Preprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace scantag::structure {
namespace {

TEST(VoxelMerge, CentroidsPerVoxelAcrossScansWithPoses) {
    Scan a, b;
    a.cloud.positions = {{0.001f, 0.001f, 0.001f}, {0.009f, 0.009f, 0.009f}, {0.5f, 0.5f, 0.5f}};
    // b's local frame is shifted by +1 m in x: its point lands in a's first voxel.
    b.worldFromScan.translation() = Eigen::Vector3d(1, 0, 0);
    b.cloud.positions = {{-0.995f, 0.005f, 0.005f}};
    std::vector<Scan> scans{a, b};
    auto m = voxelMerge(scans, 0.02, 2, {});
    ASSERT_TRUE(m) << m.error().describe();
    ASSERT_EQ(m->cloud.size(), 2u);
    EXPECT_EQ(m->inputPoints, 4u);
    bool sawShared = false;
    for (std::size_t i = 0; i < m->cloud.size(); ++i) {
        const Eigen::Vector3d p = m->cloud.pointD(i);
        if (p.x() < 0.1) {
            sawShared = true;
            EXPECT_NEAR(p.x(), (0.001 + 0.009 + 0.005) / 3, 1e-6);
            EXPECT_NEAR(p.z(), (0.001 + 0.009 + 0.005) / 3, 1e-6);
            EXPECT_EQ(m->scanMask[i], 3u);
        } else {
            EXPECT_EQ(m->scanMask[i], 1u);
        }
    }
    EXPECT_TRUE(sawShared);
}

TEST(VoxelMerge, SameResultForAnyThreadCountAndDropsNonFinite) {
    Scan s;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-3, 3);
    for (int i = 0; i < 200000; ++i) s.cloud.positions.emplace_back(u(rng), u(rng), u(rng) * 0.1f);
    s.cloud.positions.emplace_back(std::nanf(""), 0.f, 0.f);
    std::vector<Scan> scans{s};
    auto one = voxelMerge(scans, 0.05, 1, {});
    auto two = voxelMerge(scans, 0.05, 2, {});
    ASSERT_TRUE(one && two);
    EXPECT_EQ(one->droppedNonFinite, 1u);
    ASSERT_EQ(one->cloud.size(), two->cloud.size());
    // Order may differ by thread count; the sets of centroids must not.
    auto sorted = [](const Cloud& c) {
        std::vector<std::array<float, 3>> v;
        for (const auto& p : c.positions) v.push_back({p.x(), p.y(), p.z()});
        std::sort(v.begin(), v.end());
        return v;
    };
    const auto a = sorted(one->cloud), b = sorted(two->cloud);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(a[i][std::size_t(k)], b[i][std::size_t(k)], 1e-6f);
    // 6 x 6 x 0.6 m at 5 cm: at most 120 * 120 * 12 voxels, nearly all hit by 200k points.
    EXPECT_LE(one->cloud.size(), 120u * 120u * 12u);
    EXPECT_GT(one->cloud.size(), 100000u);
}

TEST(VoxelMerge, RejectsBadArguments) {
    std::vector<Scan> scans(33);
    for (auto& s : scans) s.cloud.positions = {{0, 0, 0}};
    auto many = voxelMerge(scans, 0.02, 2, {});
    ASSERT_FALSE(many);
    EXPECT_EQ(many.error().code, ErrorCode::InvalidArgument);
    scans.resize(1);
    auto zero = voxelMerge(scans, 0.0, 2, {});
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.error().code, ErrorCode::InvalidArgument);
}

TEST(StatisticalOutliers, DropsIsolatedPointsKeepsThePlane) {
    Cloud c;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 100; ++j) c.positions.emplace_back(i * 0.02f, j * 0.02f, 0.f);
    c.positions.emplace_back(1.f, 1.f, 1.f);
    c.positions.emplace_back(-3.f, 0.f, 0.f);
    auto keep = statisticalInliers(c, 8, 3.0, 2, {});
    ASSERT_TRUE(keep);
    EXPECT_EQ((*keep)[c.size() - 1], 0);
    EXPECT_EQ((*keep)[c.size() - 2], 0);
    std::size_t kept = 0;
    for (std::size_t i = 0; i + 2 < c.size(); ++i) kept += (*keep)[i];
    EXPECT_GT(kept, 9900u);
}

// A scanner's returns thin out with range and incidence: a wall 70 degrees off the line of sight
// 5 m away gets a column of returns every 8 cm. PCL's global test drops all of them (they are
// sparse compared with the dense floor); the relative test keeps them, and still drops a stray
// return whose neighbours are dense.
TEST(StatisticalOutliers, ASparseSurfaceStaysStrayReturnsGo) {
    Cloud c;
    for (int i = 0; i < 150; ++i)
        for (int j = 0; j < 150; ++j) c.positions.emplace_back(i * 0.02f, j * 0.02f, 0.f);
    const std::size_t dense = c.size();
    for (int i = 0; i < 40; ++i)
        for (int k = 0; k < 8; ++k) c.positions.emplace_back(i * 0.08f, 5.f, 2.f + k * 0.02f);
    const std::size_t sparse = c.size();
    c.positions.emplace_back(1.5f, 1.5f, 0.1f); // strays 10-15 cm above the floor
    c.positions.emplace_back(1.0f, 2.0f, 0.15f);
    auto count = [&](const std::vector<std::uint8_t>& keep, std::size_t from, std::size_t to) {
        std::size_t n = 0;
        for (std::size_t i = from; i < to; ++i) n += keep[i] != 0;
        return n;
    };
    auto pcl = statisticalInliers(c, 8, 3.0, 2, {});
    ASSERT_TRUE(pcl);
    EXPECT_LT(count(*pcl, dense, sparse), (sparse - dense) / 4); // the bug: most of the wall goes
    auto rel = statisticalInliers(c, 8, 3.0, 2, {}, nullptr, 2.0);
    ASSERT_TRUE(rel);
    EXPECT_EQ(count(*rel, dense, sparse), sparse - dense);
    EXPECT_GT(count(*rel, 0, dense), dense - 10);
    EXPECT_EQ((*rel)[sparse], 0);
    EXPECT_EQ((*rel)[sparse + 1], 0);
    for (std::size_t i = dense; i < sparse; ++i)
        if ((*pcl)[i] == 0) EXPECT_EQ((*rel)[i], 2) << i; // kept by the relative test alone: marked so
    // compact() carries the mark into MergedCloud::sparse.
    MergedCloud m;
    m.cloud = c;
    m.scanMask.assign(c.size(), 1u);
    compact(m, *rel);
    ASSERT_EQ(m.sparse.size(), m.cloud.size());
    EXPECT_EQ(std::size_t(std::count(m.sparse.begin(), m.sparse.end(), 1)), count(*rel, 0, c.size()) - count(*pcl, 0, c.size()));
}

// The normals the top view filters on: up on a floor, horizontal on a wall (here the plane x = 0.3,
// its normal along x), from the same neighbour searches as the outlier decision.
TEST(StatisticalOutliers, NormalsOfAFloorAndAWall) {
    Cloud c;
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 60; ++j) c.positions.emplace_back(i * 0.02f, j * 0.02f, 0.f);
    const std::size_t floorPoints = c.size();
    for (int j = 0; j < 60; ++j)
        for (int k = 0; k < 60; ++k) c.positions.emplace_back(0.3f, j * 0.02f, 0.5f + k * 0.02f);
    std::vector<Eigen::Vector3f> normals;
    auto keep = statisticalInliers(c, 8, 3.0, 2, {}, &normals);
    ASSERT_TRUE(keep);
    ASSERT_EQ(normals.size(), c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (i < floorPoints) EXPECT_GT(normals[i].z(), 0.99f) << i;
        else EXPECT_GT(std::abs(normals[i].x()), 0.99f) << i;
        if (HasFailure()) return;
    }
    // Off, it gives none.
    auto off = statisticalInliers(c, 0, 3.0, 2, {}, &normals);
    ASSERT_TRUE(off);
    EXPECT_TRUE(normals.empty());
}

TEST(ModelJsonStructure, RoundTripsAndToleratesBadEntries) {
    model::Model m;
    m.scans.push_back({"s0", "s0.ply", 10, Eigen::Isometry3d::Identity()});
    model::StructureSection s;
    s.floor.z = 0.001;
    s.ceiling.z = 2.7;
    s.ceiling.tag = "30340000000000000000000a";
    s.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    Wall w;
    w.id = "W1";
    w.start = {0, 0};
    w.end = {4, 0};
    w.plane = {0, 1, 0, 0};
    w.heightM = 2.7;
    w.tag = "303400000000000000000001";
    w.points = 18499;
    w.rmsM = 0.0021;
    s.walls.push_back(w);
    s.labelImages["W1"] = "structure/W1.png";
    Opening o;
    o.id = "O1";
    o.wall = "W1";
    o.kind = OpeningKind::Window;
    o.u0 = 1;
    o.u1 = 2.2;
    o.z0 = 0.9;
    o.z1 = 2.1;
    o.firmLeft = false;
    o.centre = {1.6, 0, 1.5};
    s.openings.push_back(o);
    Molding a;
    a.id = "M1";
    a.kind = MoldingKind::Architrave;
    a.wall = "W1";
    a.opening = "O1";
    a.u0 = 0.93;
    a.u1 = 2.27;
    a.z0 = 0.83;
    a.z1 = 2.17;
    a.profileM = 0.07;
    a.depthM = 0.015;
    a.lengthM = 5.36;
    a.tag = "303400000000000000000002";
    s.moldings.push_back(a);
    Molding k = a;
    k.id = "M2";
    k.kind = MoldingKind::Skirting;
    k.opening.clear();
    k.tag.clear();
    k.hiddenM = 0.4;
    s.moldings.push_back(k);
    Column c;
    c.id = "C1";
    c.kind = ColumnKind::Square;
    c.centre = {2, 1.5};
    c.sizeM = 0.35;
    s.columns.push_back(c);
    s.tags.push_back({"303400000000000000000001", "wall", "W1", "matched", "length 4.001 -> 4.000 m"});
    m.structure = s;
    auto back = model::fromJson(model::toJson(m), "mem");
    ASSERT_TRUE(back) << back.error().describe();
    ASSERT_TRUE(back->structure);
    const auto& r = *back->structure;
    EXPECT_TRUE(back->problems.empty());
    EXPECT_DOUBLE_EQ(r.floor.z, 0.001);
    EXPECT_EQ(r.ceiling.tag, s.ceiling.tag);
    ASSERT_EQ(r.walls.size(), 1u);
    EXPECT_EQ(r.walls[0].tag, w.tag);
    EXPECT_EQ(r.walls[0].points, 18499u); // was dropped on reading, so a project lost it
    EXPECT_DOUBLE_EQ(r.walls[0].rmsM, 0.0021);
    EXPECT_EQ(r.labelImages.at("W1"), "structure/W1.png");
    ASSERT_EQ(r.openings.size(), 1u);
    EXPECT_EQ(r.openings[0].kind, OpeningKind::Window);
    EXPECT_DOUBLE_EQ(r.openings[0].u0, 1);
    EXPECT_DOUBLE_EQ(r.openings[0].z1, 2.1);
    EXPECT_FALSE(r.openings[0].firmLeft);
    EXPECT_TRUE(r.openings[0].tag.empty());
    ASSERT_EQ(r.moldings.size(), 2u);
    EXPECT_EQ(r.moldings[0].kind, MoldingKind::Architrave);
    EXPECT_EQ(r.moldings[0].opening, "O1");
    EXPECT_EQ(r.moldings[0].tag, a.tag);
    EXPECT_DOUBLE_EQ(r.moldings[0].u0, 0.93);
    EXPECT_DOUBLE_EQ(r.moldings[0].z1, 2.17);
    EXPECT_DOUBLE_EQ(r.moldings[0].profileM, 0.07);
    EXPECT_DOUBLE_EQ(r.moldings[0].depthM, 0.015);
    EXPECT_DOUBLE_EQ(r.moldings[0].lengthM, 5.36);
    EXPECT_EQ(r.moldings[1].kind, MoldingKind::Skirting);
    EXPECT_TRUE(r.moldings[1].opening.empty());
    EXPECT_TRUE(r.moldings[1].tag.empty());
    EXPECT_DOUBLE_EQ(r.moldings[1].hiddenM, 0.4);
    ASSERT_EQ(r.columns.size(), 1u);
    EXPECT_EQ(r.columns[0].kind, ColumnKind::Square);
    ASSERT_EQ(r.tags.size(), 1u);
    EXPECT_EQ(r.tags[0].change, "length 4.001 -> 4.000 m");

    // A broken opening and a broken column are skipped and reported; the rest survives.
    std::string text = model::toJson(m);
    const auto at = text.find("\"window\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 8, "\"skylight\"");
    auto tolerant = model::fromJson(text, "mem");
    ASSERT_TRUE(tolerant);
    ASSERT_TRUE(tolerant->structure);
    EXPECT_TRUE(tolerant->structure->openings.empty());
    EXPECT_EQ(tolerant->structure->walls.size(), 1u);
    ASSERT_EQ(tolerant->problems.size(), 1u);
    EXPECT_NE(tolerant->problems[0].message.find("structure.openings[0]"), std::string::npos) << tolerant->problems[0].message;
    EXPECT_NE(tolerant->problems[0].message.find("skylight"), std::string::npos);

    // So is a molding whose rectangle does not rise, or whose kind is unknown.
    std::string moldingText = model::toJson(m);
    const auto skirting = moldingText.find("\"skirting\"");
    ASSERT_NE(skirting, std::string::npos);
    moldingText.replace(skirting, 10, "\"dado\"");
    auto badKind = model::fromJson(moldingText, "mem");
    ASSERT_TRUE(badKind && badKind->structure);
    ASSERT_EQ(badKind->structure->moldings.size(), 1u);
    ASSERT_EQ(badKind->problems.size(), 1u);
    EXPECT_NE(badKind->problems[0].message.find("structure.moldings[1]"), std::string::npos) << badKind->problems[0].message;
    EXPECT_NE(badKind->problems[0].message.find("dado"), std::string::npos);
    model::Model flat = m;
    flat.structure->moldings[0].z1 = flat.structure->moldings[0].z0;
    auto badRect = model::fromJson(model::toJson(flat), "mem");
    ASSERT_TRUE(badRect && badRect->structure);
    EXPECT_EQ(badRect->structure->moldings.size(), 1u);
    ASSERT_EQ(badRect->problems.size(), 1u);
    EXPECT_NE(badRect->problems[0].message.find("structure.moldings[0]"), std::string::npos) << badRect->problems[0].message;
}

} // namespace
} // namespace scantag::structure
