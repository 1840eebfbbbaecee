// Structure detection on scans nobody here made. PCL's room_scan1 and room_scan2 are two sparse
// scans (112 k points each) of one room of about 10.5 x 4.5 m, from two stations and in two frames;
// the near-ceiling band never closes on them, so the room comes from the space the lines of sight
// cleared. pye57's pump room scan sees a quarter of the way round, which bounds no room.
#include "core/io/ScanIO.h"
#include "core/structure/StructureDetector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace scantag::structure {
namespace {

namespace fs = std::filesystem;

fs::path sharedData(const std::string& rel) { return fs::path(SCANTAG_SHARED_DATA) / rel; }

Result<StructureResult> detectFile(const std::string& rel) {
    auto read = io::readScanFile(sharedData(rel));
    if (!read) return read.error();
    return detectStructure(read->scans, StructureParams{}, {});
}

std::vector<double> sortedSides(const StructureResult& r) {
    std::vector<double> len;
    for (const Wall& w : r.walls) len.push_back((w.end - w.start).norm());
    std::sort(len.begin(), len.end());
    return len;
}

TEST(StructureReal, PclRoomScansGiveTheSameFourWalledRoomFromBothStations) {
    std::vector<std::vector<double>> sides;
    for (const char* file : {"clouds/pcl-room-scans/room_scan1.pcd", "clouds/pcl-room-scans/room_scan2.pcd"}) {
        auto r = detectFile(file);
        ASSERT_TRUE(r.ok()) << file << ": " << r.error().describe();
        ASSERT_EQ(r->walls.size(), 4u) << file;
        const auto len = sortedSides(*r);
        // Two short and two long walls, opposite walls alike: a rectangle of about 4.5 x 10.5 m.
        EXPECT_NEAR(len[0], 4.5, 0.3) << file;
        EXPECT_NEAR(len[1], 4.5, 0.3) << file;
        EXPECT_NEAR(len[2], 10.5, 0.3) << file;
        EXPECT_NEAR(len[3], 10.5, 0.3) << file;
        EXPECT_NEAR(len[1] - len[0], 0.0, 0.15) << file;
        EXPECT_NEAR(len[3] - len[2], 0.0, 0.15) << file;
        // Corners near 90 degrees.
        for (std::size_t i = 0; i < 4; ++i) {
            const Wall& a = r->walls[i];
            const Wall& b = r->walls[(i + 1) % 4];
            const double cosA = (a.end - a.start).normalized().dot((b.end - b.start).normalized());
            EXPECT_LT(std::abs(cosA), std::sin(2.0 * M_PI / 180.0)) << file << " corner " << i;
        }
        // Most walls carry points of their own (the one behind the scanner's blind sector may not).
        EXPECT_GE(std::count_if(r->walls.begin(), r->walls.end(), [](const Wall& w) { return w.points >= 50; }), 3) << file;
        // Storey height against outside estimates, not our own earlier output. The floor is not one
        // plane (the rig is 1-1.7 degrees off level and the floor sags), so estimates differ by how
        // they take it: Open3D 0.16 segment_plane (1 cm, 10,000 iterations, seeds 0-3) on the
        // returns below z = -0.9 and above z = 1.3, read on the scanner's axis: 2.951-2.956 m
        // (room_scan1) and 2.961-2.962 m (room_scan2); the median of the floor and ceiling returns
        // within 2 cm of their 5 mm histogram modes, within 1.5-5 m of the scanner: 2.911-2.927 m
        // and 2.927-2.929 m. We must lie in that span, widened by 1 cm a side.
        const double height = r->ceiling.z - r->floor.z;
        EXPECT_GE(height, 2.90) << file;
        EXPECT_LE(height, 2.972) << file;
        // The rays miss much of a sparse, unlevelled scan's walls; that is no floor-to-ceiling
        // opening (two such "doors" the width of their wall came out before).
        for (const Opening& o : r->openings) EXPECT_LT(o.z1 - o.z0, 0.97 * (r->ceiling.z - r->floor.z)) << file << " " << o.id;
        sides.push_back(len);
    }
    // The same room seen from two stations.
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(sides[0][k], sides[1][k], 0.15) << "side " << k;
}

// Each wall sits on the surface most returns near it lie on, not on something in front of it:
// room_scan1's end wall once came out 12 cm in front of its face, on a bulkhead-like band under
// the ceiling that the top view saw first.
TEST(StructureReal, EveryWallLiesOnTheDensestSurfaceNearIt) {
    for (const char* file : {"clouds/pcl-room-scans/room_scan1.pcd", "clouds/pcl-room-scans/room_scan2.pcd"}) {
        auto read = io::readScanFile(sharedData(file));
        ASSERT_TRUE(read.ok()) << read.error().describe();
        auto r = detectStructure(read->scans, StructureParams{}, {});
        ASSERT_TRUE(r.ok()) << file << ": " << r.error().describe();
        for (const Wall& w : r->walls) {
            const Eigen::Vector2d e = (w.end - w.start).normalized();
            const double len = (w.end - w.start).norm();
            constexpr double kSlab = 0.015, kBehind = 0.2, kFront = 0.06;
            std::vector<int> slabs(std::size_t((kBehind + kFront) / kSlab) + 1, 0);
            for (const Scan& sc : read->scans)
                for (std::size_t i = 0; i < sc.cloud.size(); ++i) {
                    const Eigen::Vector3d q = sc.worldFromScan * sc.cloud.pointD(i);
                    const double u = e.dot(q.head<2>() - w.start), d = w.plane.head<2>().dot(q.head<2>()) + w.plane.w();
                    if (u < 0.15 || u > len - 0.15 || d < -kBehind || d >= kFront) continue;
                    if (r->floor.heightAbove(q) < 0.05 || r->ceiling.heightAbove(q) > -0.05) continue;
                    ++slabs[std::size_t((d + kBehind) / kSlab)];
                }
            const auto best = std::size_t(std::max_element(slabs.begin(), slabs.end()) - slabs.begin());
            const double centre = (double(best) + 0.5) * kSlab - kBehind;
            EXPECT_LT(std::abs(centre), 0.02) << file << " " << w.id << ": most returns lie " << centre * 100 << " cm from its plane";
        }
    }
}

TEST(StructureReal, APartialScanIsAClearErrorNotAWedgeShapedRoom) {
    auto r = detectFile("e57/pye57/pumpAVisualReferenceImage.e57");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Degenerate);
    EXPECT_NE(r.error().message.find("partial scan"), std::string::npos) << r.error().describe();
}

} // namespace
} // namespace scantag::structure
