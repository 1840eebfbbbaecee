// Simulated scans checked against the scene's known truth.
#include "test_sim_common.h"

#include "core/sim/PlanGeometry.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stop_token>

using namespace scantag;
using namespace scantag::sim;
using namespace scantag::sim::testing;

namespace {
constexpr double kCoarseDeg = 1.0;
}

TEST(SimScans, GridAndHeaderFollowTheContract) {
    const Scanned& s = scanned(1, RoomLayout::Rectangular, kCoarseDeg, 0.0);
    ASSERT_EQ(s.scans.size(), 3u);
    for (std::size_t k = 0; k < s.scans.size(); ++k) {
        const Scan& scan = s.scans[k].scan;
        EXPECT_EQ(scan.name, "scan_0" + std::to_string(k));
        EXPECT_TRUE(scan.worldFromScan.isApprox(Eigen::Isometry3d::Identity(), 0.0));
        EXPECT_EQ(scan.scannerOrigin, Eigen::Vector3d::Zero());
        EXPECT_EQ(scan.cloud.grid.cols, 360);
        EXPECT_EQ(scan.cloud.grid.rows, 150);
        EXPECT_TRUE(scan.cloud.validate(scan.name).ok());
        ASSERT_TRUE(scan.cloud.hasIntensity());
        ASSERT_TRUE(scan.cloud.hasRgb());
        EXPECT_EQ(s.scans[k].primitiveOfPoint.size(), scan.cloud.size());
        for (float v : scan.cloud.intensity) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
        // Row 0 looks up (hits the ceiling above), the last row looks down at the floor.
        const auto top = scan.cloud.grid.pointAt(0, 10), bottom = scan.cloud.grid.pointAt(149, 10);
        ASSERT_GE(top, 0);
        ASSERT_GE(bottom, 0);
        EXPECT_GT(scan.cloud.positions[std::size_t(top)].z(), 0.5f);
        EXPECT_LT(scan.cloud.positions[std::size_t(bottom)].z(), -1.0f);
        // Column 0 looks along the scanner's x axis (azimuth 0.5 deg), column 90 along y.
        for (int row : {70, 75}) {
            const auto a = scan.cloud.grid.pointAt(row, 0), b = scan.cloud.grid.pointAt(row, 90);
            if (a < 0 || b < 0) continue;
            const auto& pa = scan.cloud.positions[std::size_t(a)];
            const auto& pb = scan.cloud.positions[std::size_t(b)];
            EXPECT_NEAR(std::atan2(pa.y(), pa.x()) * 180 / std::numbers::pi, 0.5, 1e-3);
            EXPECT_NEAR(std::atan2(pb.y(), pb.x()) * 180 / std::numbers::pi, 90.5, 1e-3);
        }
    }
}

TEST(SimScans, BitIdenticalAcrossRunsAndThreadCounts) {
    SceneOptions o;
    o.seed = 11;
    const SceneSpec scene = sceneOrDie(o);
    ScanOptions so;
    so.stepDeg = 2.0;
    so.threads = 1;
    const auto one = simulateScans(scene, so).value();
    so.threads = 3;
    const auto three = simulateScans(scene, so).value();
    ASSERT_EQ(one.size(), three.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
        const Cloud& a = one[k].cloud;
        const Cloud& b = three[k].cloud;
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.size() * sizeof(Eigen::Vector3f)));
        EXPECT_EQ(a.intensity, b.intensity);
        EXPECT_EQ(a.rgb, b.rgb);
        EXPECT_EQ(a.grid.cellToPoint, b.grid.cellToPoint);
    }
    so.noiseSeed = 99;
    const auto other = simulateScans(scene, so).value();
    EXPECT_NE(0, std::memcmp(one[0].cloud.positions.data(), other[0].cloud.positions.data(),
                             std::min(one[0].cloud.size(), other[0].cloud.size()) * sizeof(Eigen::Vector3f)));
}

TEST(SimScans, NoiseFreePointsLieOnTheTrueSurfaces) {
    for (RoomLayout layout : {RoomLayout::Rectangular, RoomLayout::LShaped, RoomLayout::Skewed}) {
        SCOPED_TRACE(std::string(toString(layout)));
        const Scanned& s = scanned(2, layout, kCoarseDeg, 0.0);
        std::size_t wallPts = 0, floorPts = 0, ceilingPts = 0, targetPts = 0, posterPts = 0;
        for (std::size_t k = 0; k < s.scans.size(); ++k) {
            const SimulatedScan& sc = s.scans[k];
            for (std::size_t i = 0; i < sc.scan.cloud.size(); ++i) {
                const Eigen::Vector3d p = worldPoint(s.scene, k, sc, i);
                const Primitive& prim = primitiveOf(s.scene, sc, i);
                switch (sc.roleOfPoint[i]) {
                case SurfaceRole::WallFace: {
                    const WallSpec& w = s.scene.walls[wallIndex(s.scene, prim.element)];
                    ASSERT_NEAR(planeDistance(w.plane, p), 0.0, 1e-4) << w.id;
                    ++wallPts;
                    break;
                }
                case SurfaceRole::Floor: ASSERT_NEAR(p.z(), 0.0, 1e-4); ++floorPts; break;
                case SurfaceRole::Ceiling: ASSERT_NEAR(p.z(), s.scene.ceilingZ, 1e-4); ++ceilingPts; break;
                case SurfaceRole::Target: {
                    ASSERT_NEAR((p - prim.centre).norm(), 0.0725, 1e-4);
                    ++targetPts;
                    break;
                }
                case SurfaceRole::Poster: {
                    for (const auto& d : s.scene.decor)
                        if (d.id == prim.element)
                            ASSERT_NEAR(planeDistance(s.scene.walls[wallIndex(s.scene, d.wall)].plane, p), 0.002, 1e-4);
                    ++posterPts;
                    break;
                }
                default: break;
                }
                // Nothing is seen inside a solid: furniture, walls, columns, spheres.
                for (const Primitive& q : s.scene.primitives) ASSERT_FALSE(q.containsStrictly(p, 1e-4)) << q.element;
            }
        }
        EXPECT_GT(wallPts, 10000u);
        EXPECT_GT(floorPts, 5000u);
        EXPECT_GT(ceilingPts, 5000u);
        EXPECT_GT(targetPts, 0u);
        EXPECT_GT(posterPts, 0u);
    }
}

TEST(SimScans, RangeNoiseHasTheRequestedSigma) {
    const Scanned& s = scanned(1, RoomLayout::Rectangular, kCoarseDeg, 0.003);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < s.scans.size(); ++k) {
        const SimulatedScan& sc = s.scans[k];
        const Eigen::Isometry3d scanFromWorld = s.scene.scanners[k].worldFromScan.inverse();
        for (std::size_t i = 0; i < sc.scan.cloud.size(); ++i) {
            if (sc.roleOfPoint[i] != SurfaceRole::WallFace) continue;
            const WallSpec& w = s.scene.walls[wallIndex(s.scene, primitiveOf(s.scene, sc, i).element)];
            // The wall's plane in the scan frame, and the true range along this point's ray.
            const Eigen::Vector3d nLocal = scanFromWorld.linear() * w.plane.head<3>();
            const double dLocal = w.plane[3] + w.plane.head<3>().dot(s.scene.scanners[k].worldFromScan.translation());
            const Eigen::Vector3d p = sc.scan.cloud.pointD(i);
            const Eigen::Vector3d dir = p.normalized();
            const double trueRange = -dLocal / nLocal.dot(dir);
            const double residual = p.norm() - trueRange;
            sum += residual;
            sum2 += residual * residual;
            ++n;
        }
    }
    ASSERT_GT(n, 10000u);
    const double mean = sum / double(n), sigma = std::sqrt(sum2 / double(n) - mean * mean);
    EXPECT_NEAR(sigma, 0.003, 0.0005);
    EXPECT_NEAR(mean, 0.0, 0.0003);
}

TEST(SimScans, ScannerSeesThroughOpeningsAndNotThroughOccluders) {
    const Scanned& s = scanned(1, RoomLayout::Rectangular, kCoarseDeg, 0.0);
    ASSERT_FALSE(s.scene.corridorWall.empty());
    const double t = s.scene.wallThicknessM;
    std::size_t outside = 0, outdoor = 0, corridor = 0, curtain = 0, wardrobe = 0;
    const FurnitureSpec* wr = nullptr;
    for (const auto& f : s.scene.furniture)
        if (f.type == "wardrobe") wr = &f;
    ASSERT_NE(wr, nullptr);
    const DecorSpec* cu = nullptr;
    for (const auto& d : s.scene.decor)
        if (d.type == "curtain") cu = &d;
    ASSERT_NE(cu, nullptr);
    const std::size_t curtainWall = wallIndex(s.scene, cu->wall);
    const WallSpec& cw = s.scene.walls[curtainWall];
    const Eigen::Vector3d cuDir = Eigen::Vector3d((cw.end - cw.start).x(), (cw.end - cw.start).y(), 0).normalized();
    const Eigen::Vector3d cuNormal = cw.plane.head<3>();
    // The wall the wardrobe stands against: its back face is 1 mm off that wall's plane.
    const Eigen::Vector3d wrX(std::cos(wr->yawDeg * std::numbers::pi / 180), std::sin(wr->yawDeg * std::numbers::pi / 180), 0);
    const WallSpec* backWall = nullptr;
    for (const auto& w : s.scene.walls)
        if (std::abs(planeDistance(w.plane, wr->centre) - (0.001 + 0.5 * wr->dimsM.y())) < 1e-9 &&
            std::abs(w.plane.head<3>().dot(wrX)) < 1e-9)
            backWall = &w;
    ASSERT_NE(backWall, nullptr);
    for (std::size_t k = 0; k < s.scans.size(); ++k) {
        const SimulatedScan& sc = s.scans[k];
        const Eigen::Vector3d origin = s.scene.scanners[k].worldFromScan.translation();
        for (std::size_t i = 0; i < sc.scan.cloud.size(); ++i) {
            const Eigen::Vector3d p = worldPoint(s.scene, k, sc, i);
            const Primitive& prim = primitiveOf(s.scene, sc, i);
            if (!plan::contains(plan::offsetOutward(s.scene.roomPolygon, t + 0.05), p.head<2>())) ++outside;
            if (sc.roleOfPoint[i] == SurfaceRole::Outdoor) ++outdoor;
            if (sc.roleOfPoint[i] == SurfaceRole::Corridor) ++corridor;
            if (sc.roleOfPoint[i] == SurfaceRole::Curtain) ++curtain;
            if (prim.element == wr->id) ++wardrobe;
            // Wall cells behind the wardrobe are never hit.
            if (sc.roleOfPoint[i] == SurfaceRole::WallFace && prim.element == backWall->id) {
                const double u = (p - wr->centre).dot(wrX);
                EXPECT_FALSE(std::abs(u) < 0.5 * wr->dimsM.x() - 0.05 && p.z() < wr->dimsM.z() - 0.05)
                    << "wall point behind the wardrobe at u=" << u << " z=" << p.z();
            }
            // Nothing beyond the curtain's wall was reached through the curtain.
            if (planeDistance(cw.plane, p) < -t) {
                const Eigen::Vector3d dir = (p - origin).normalized();
                const double denom = cuNormal.dot(dir);
                const double along = (planeDistance(cw.plane, origin) - cu->standoffM) / -denom;
                const Eigen::Vector3d q = origin + along * dir - cu->centre;
                EXPECT_FALSE(std::abs(q.dot(cuDir)) < 0.5 * cu->widthM - 0.15 && std::abs(q.z()) < 0.5 * cu->heightM - 0.15)
                    << "point seen through the curtain";
            }
        }
    }
    EXPECT_GT(outside, 100u);
    EXPECT_GT(outdoor, 50u);
    EXPECT_GT(corridor, 50u);
    EXPECT_GT(curtain, 20u);
    EXPECT_GT(wardrobe, 100u);
}

TEST(SimScans, CancelledAndBadOptionsAreErrors) {
    const SceneSpec scene = sceneOrDie(SceneOptions{});
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    ScanOptions so;
    so.stepDeg = 2;
    auto r = simulateScans(scene, so, ctx);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
    so.stepDeg = 0;
    auto bad = simulateScans(scene, so);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().code, ErrorCode::InvalidArgument);
    double last = -1;
    bool monotone = true;
    TaskContext progress;
    progress.progress = [&](double f) { monotone = monotone && f >= last; last = f; };
    so.stepDeg = 3;
    ASSERT_TRUE(simulateScans(scene, so, progress).ok());
    EXPECT_TRUE(monotone);
    EXPECT_DOUBLE_EQ(last, 1.0);
}
