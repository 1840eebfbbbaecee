// ICP on real scans nobody here made, against an outside reference. PCL's room_scan1 and
// room_scan2 (shared/data/clouds/pcl-room-scans) are two stations in one room; PCL's NDT tutorial
// registers room_scan2 onto room_scan1 from the initial guess Rz(0.6931 rad), t = (1.79387,
// 0.720047, 0). The reference pose is Open3D 0.16's point-to-plane registration_icp from that same
// guess (both clouds voxel_down_sample(0.02), normals from 20 neighbours, 0.1 m correspondences,
// 100 iterations):
//   R = [0.756205 -0.653987 0.021305; 0.653850 0.756498 0.013846; -0.025173 0.003460 0.999677]
//   t = (1.973064, 0.058528, 0.019025), fitness 0.7225, inlier RMSE 45.8 mm.
// Open3D's own answer moves with its settings (0.05 m voxels, 0.2 m correspondences): by up to
// 2.7 mm in x and y, 8.8 mm in z and 0.035 degrees; the scans are sparse (112 k points over a
// 10 x 4.5 m room) and only floor and ceiling fix z. The guess itself is 0.69 m and 1.1 degrees
// from the reference, so a run that stops early is caught.
#include "test_registration_common.h"

#include "core/io/ScanIO.h"
#include "core/registration/Icp.h"

#include <filesystem>

using namespace scantag;
using namespace scantag::registration;
using namespace scantag::registration::testing;

namespace {

namespace fs = std::filesystem;

Scan readOne(const std::string& rel) {
    auto r = io::readScanFile(fs::path(SCANTAG_SHARED_DATA) / rel);
    if (!r) throw std::runtime_error(r.error().describe());
    if (r->scans.size() != 1) throw std::runtime_error(rel + ": expected one scan");
    return std::move(r->scans.front());
}

Eigen::Isometry3d tutorialGuess() {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.linear() = Eigen::AngleAxisd(0.6931, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    g.translation() = Eigen::Vector3d(1.79387, 0.720047, 0);
    return g;
}

Eigen::Isometry3d open3dReference() {
    Eigen::Matrix3d r;
    r << 0.756205, -0.653987, 0.021305, 0.653850, 0.756498, 0.013846, -0.025173, 0.003460, 0.999677;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix(); // six printed digits
    p.translation() = Eigen::Vector3d(1.973064, 0.058528, 0.019025);
    return p;
}

} // namespace

TEST(IcpReal, PclRoomScansFromTheTutorialsGuessAgreeWithOpen3d) {
    const Scan target = readOne("clouds/pcl-room-scans/room_scan1.pcd");
    const Scan source = readOne("clouds/pcl-room-scans/room_scan2.pcd");
    const Eigen::Isometry3d guess = tutorialGuess(), ref = open3dReference();
    ASSERT_GT((guess.translation() - ref.translation()).norm(), 0.5);
    IcpOptions o;
    o.voxelM = 0.02;
    o.maxCorrespondenceM = 0.1;
    o.tukeyM = 0.1;
    o.maxIterations = 100;
    auto res = refineScan(source, guess, {{&target, Eigen::Isometry3d::Identity()}}, o);
    ASSERT_TRUE(res.ok()) << res.error().describe();
    const Eigen::Vector3d dt = res->worldFromSource.translation() - ref.translation();
    const double dR = deg(angleRad(res->worldFromSource, ref));
    std::cout << "room_scan2 -> room_scan1: against Open3D " << dt.transpose() * 1000 << " mm, " << dR * 1000 << " mdeg; fitness "
              << res->fitness << ", inlier RMSE " << res->inlierRmseM * 1000 << " mm, " << res->iterations << " iterations\n";
    // About 3x the spread of Open3D's own answers across its settings.
    EXPECT_LT(dt.head<2>().norm(), 0.008);
    EXPECT_LT(std::abs(dt.z()), 0.025);
    EXPECT_LT(dR, 0.1);
    EXPECT_GT(res->fitness, 0.6);
}
