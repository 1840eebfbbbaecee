// PCD reader against real files (PCL, Open3D, PDAL test data) and synthetic files covering every
// type, encoding and the organised grid. Expected numbers come from Open3D 0.16 (for the files it
// reads) and a separate Python struct decode (for PDAL's upper-case X Y Z files, which Open3D
// refuses); nothing here is derived from this reader's own output.
#include "test_io_common.h"
#include "test_io_pcd_common.h"

#include "core/io/PcdIO.h"

#include <cmath>
#include <limits>

namespace scantag::testio {
namespace {

using io::readPcd;
using io::parsePcdBytes;

Scan only(const Result<io::ReadOutcome>& r) { // a copy: callers pass temporaries
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.value().scans.at(0);
}


TEST(PcdReal, RoomScansBinaryCompressed) {
    auto r = readPcd(sharedData("clouds/pcl-room-scans/room_scan1.pcd"));
    const Scan& s = only(r);
    EXPECT_EQ(r->format, "pcd-binary-compressed");
    EXPECT_EQ(s.name, "room_scan1");
    const Cloud& c = s.cloud;
    EXPECT_EQ(c.size(), 112586u);
    EXPECT_FALSE(c.isOrganised());
    EXPECT_FALSE(c.hasRgb());
    EXPECT_FALSE(c.hasIntensity());
    expectPoint(c, 0, 0.10718189924955368, 0.0529458187520504, 1.6857659816741943);
    expectPoint(c, c.size() - 1, 0.0016759870341047645, 0.0008218492730520666, -0.10998419672250748);
    const auto b = c.bounds();
    EXPECT_NEAR(b.min().x(), -13.799779891967773, 1e-5);
    EXPECT_NEAR(b.max().x(), 15.447110176086426, 1e-5);
    EXPECT_NEAR(b.min().z(), -1.3517049551010132, 1e-5);
    EXPECT_NEAR(b.max().z(), 1.7090929746627808, 1e-5);
    EXPECT_TRUE(s.worldFromScan.isApprox(Eigen::Isometry3d::Identity()));

    auto r2 = readPcd(sharedData("clouds/pcl-room-scans/room_scan2.pcd"));
    EXPECT_EQ(only(r2).cloud.size(), 112624u);
    expectPoint(only(r2).cloud, 0, 0.10515809804201126, 0.0583319291472435, 1.6957420110702515);
}

TEST(PcdReal, OfficeKinectRgbFloatPackingOrganised) {
    auto r = readPcd(sharedData("clouds/pcl-office-kinect/office1.pcd"));
    const Scan& s = only(r);
    const Cloud& c = s.cloud;
    ASSERT_TRUE(c.isOrganised());
    EXPECT_EQ(c.grid.rows, 480);
    EXPECT_EQ(c.grid.cols, 640);
    EXPECT_EQ(c.size(), 254456u); // Open3D: 307200 points, 254456 finite
    EXPECT_EQ(c.grid.validCount(), 254456u);
    ASSERT_TRUE(c.hasRgb());
    EXPECT_EQ(c.rgb[0], (Rgb8{166, 157, 147}));
    expectPoint(c, 0, -2.2400128841400146, -1.6818710565567017, 3.9070000648498535);
    expectPoint(c, c.size() - 1, -0.9900799989700317, 0.8232532739639282, 1.9040000438690186);
    // Cells map back to file order: the first valid cell holds point 0, the last valid cell the last point.
    std::int32_t firstValid = -1, lastValid = -1;
    for (std::int32_t idx : c.grid.cellToPoint)
        if (idx >= 0) {
            if (firstValid < 0) firstValid = idx;
            lastValid = idx;
        }
    EXPECT_EQ(firstValid, 0);
    EXPECT_EQ(lastValid, std::int32_t(c.size() - 1));
    // VIEWPOINT 0 0 0 0 1 0 0: qw = 0, qx = 1, a half turn about x.
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_TRUE(s.worldFromScan.linear().isApprox(expected, 1e-12));
    EXPECT_TRUE(s.worldFromScan.translation().isZero());
}

TEST(PcdReal, OfficeKinectRgbaUintPacking) {
    const Cloud& c = only(readPcd(sharedData("clouds/pcl-office-kinect/table_scene_mug_stereo_textured.pcd"))).cloud;
    EXPECT_EQ(c.size(), 209280u);
    ASSERT_TRUE(c.hasRgb());
    EXPECT_EQ(c.rgb[0], (Rgb8{67, 67, 62}));
    expectPoint(c, 0, -0.3819099962711334, -0.448199987411499, 2.0257999897003174);

    struct Case { const char* file; std::size_t valid; Rgb8 firstRgb; };
    for (const Case& k : {Case{"five_people.pcd", 239075, {138, 138, 126}},
                          Case{"frame_20121214T142255.814212.pcd", 271575, {80, 82, 88}},
                          Case{"frame_20121214T142256.068683.pcd", 271395, {84, 90, 95}},
                          Case{"frame_20121214T142256.332395.pcd", 271328, {78, 85, 92}}}) {
        const Cloud& f = only(readPcd(sharedData(std::string("clouds/pcl-office-kinect/") + k.file))).cloud;
        EXPECT_EQ(f.size(), k.valid) << k.file;
        EXPECT_EQ(f.grid.rows * f.grid.cols, 307200) << k.file;
        ASSERT_TRUE(f.hasRgb()) << k.file;
        EXPECT_EQ(f.rgb[0], k.firstRgb) << k.file;
    }
}

TEST(PcdReal, KeypointsBinaryWithIntensity) {
    auto r = readPcd(sharedData("clouds/pcl-office-kinect/office1_keypoints.pcd"));
    const Cloud& c = only(r).cloud;
    EXPECT_EQ(r->format, "pcd-binary");
    EXPECT_EQ(c.size(), 1318u);
    EXPECT_TRUE(c.hasIntensity());
    expectPoint(c, 0, 3.6486306190490723, 4.24565315246582, 0.45956555008888245);
    expectPoint(c, 1317, -10.837611198425293, -5.448917865753174, 0.34905552864074707);
    EXPECT_EQ(only(readPcd(sharedData("clouds/pcl-office-kinect/office2_keypoints.pcd"))).cloud.size(), 1123u);
}

TEST(PcdReal, PairwiseKinectCaptures) {
    const std::size_t valid[5] = {249647, 249931, 248494, 244573, 244977};
    for (int i = 0; i < 5; ++i) {
        const std::string name = "clouds/pcl-pairwise-kinect/capture000" + std::to_string(i + 1) + ".pcd";
        const Cloud& c = only(readPcd(sharedData(name))).cloud;
        EXPECT_EQ(c.size(), valid[i]) << name;
        EXPECT_EQ(c.grid.validCount(), valid[i]) << name;
        EXPECT_FALSE(c.hasRgb()) << name;
    }
    const Cloud& c1 = only(readPcd(sharedData("clouds/pcl-pairwise-kinect/capture0001.pcd"))).cloud;
    expectPoint(c1, 0, -1.4948029518127441, -1.1952769756317139, 2.9670000076293945);
    expectPoint(c1, c1.size() - 1, 0.845280110836029, 0.681119978427887, 1.5119999647140503);
}

TEST(PcdReal, FacadeInMillimetres) {
    const Cloud& c = only(readPcd(sharedData("clouds/pcl-facade-openings/region_growing_tutorial.pcd"))).cloud;
    EXPECT_EQ(c.size(), 108104u);
    ASSERT_TRUE(c.hasRgb());
    EXPECT_EQ(c.rgb[0], (Rgb8{90, 16, 141}));
    // Millimetre values up to 14.7 km-like numbers: past 1 km the origin moves to keep float precision.
    expectPoint(c, 0, 1269.0, 4086.10009765625, 14158.2197265625, 1e-3);
    expectPoint(c, c.size() - 1, -2877.199951171875, 11531.98046875, 13890.990234375, 1e-3);
    const auto b = c.bounds();
    EXPECT_NEAR(b.min().x(), -3838.340087890625, 2e-3);
    EXPECT_NEAR(b.max().z(), 14681.1298828125, 2e-3);
}

TEST(PcdReal, Open3dFragmentsNormalsAndCurvatureSkipped) {
    const Cloud& c0 = only(readPcd(sharedData("clouds/open3d-fragments/cloud_bin_0.pcd"))).cloud;
    EXPECT_EQ(c0.size(), 3903u);
    EXPECT_TRUE(c0.hasNormals());
    EXPECT_TRUE(c0.hasRgb());
    expectPoint(c0, 0, 2.848907709121704, 0.031390607357025146, -1.7471659183502197);
    EXPECT_NEAR(c0.normals[0].norm(), 1.0, 1e-3);
    EXPECT_EQ(only(readPcd(sharedData("clouds/open3d-fragments/cloud_bin_1.pcd"))).cloud.size(), 3458u);

    // rgb comes before the normals and curvature follows them: offsets must be honoured.
    const Cloud& f = only(readPcd(sharedData("clouds/open3d-fragments/fragment.pcd"))).cloud;
    EXPECT_EQ(f.size(), 113662u);
    EXPECT_TRUE(f.hasNormals());
    EXPECT_EQ(f.rgb[0], (Rgb8{127, 117, 106}));
    expectPoint(f, 0, 1.16796875, 1.0180327892303467, 0.96484375);
    expectPoint(f, f.size() - 1, 2.19140625, 2.62890625, 1.4578105211257935);
}

TEST(PcdReal, PdalUtmAsciiWithThreeSeparators) {
    for (const char* name : {"utm17_space.pcd", "utm17_tab.pcd", "utm17_comma.pcd"}) {
        auto r = readPcd(sharedData(std::string("clouds/pdal-edgecases/") + name));
        const Cloud& c = only(r).cloud;
        EXPECT_EQ(r->format, "pcd-ascii") << name;
        ASSERT_EQ(c.size(), 10u) << name;
        // Text is parsed as double, so the origin offset keeps the centimetres the file holds.
        expectPoint(c, 0, 289814.15, 4320978.61, 170.76, 1e-4);
        expectPoint(c, 9, 289818.50, 4320980.59, 170.58, 1e-4);
        EXPECT_GT(c.origin.norm(), 1e6) << name;
    }
}

TEST(PcdReal, PdalAutzenBinaryDoublesUtm) {
    const Cloud& c = only(readPcd(sharedData("clouds/pdal-edgecases/autzen-utm.pcd"))).cloud;
    ASSERT_EQ(c.size(), 1065u);
    // Values from a Python struct decode of the 52-byte records.
    expectPoint(c, 0, 494428.61, 4877455.58, 131.57, 1e-4);
    expectPoint(c, 1064, 494490.24, 4878741.67, 129.21, 1e-4);
    ASSERT_TRUE(c.hasIntensity());
    EXPECT_EQ(c.intensity[0], 143.0f);
    EXPECT_EQ(c.intensity[1064], 116.0f);
    const auto b = c.bounds();
    EXPECT_NEAR(b.min().x(), 493994.87, 1e-3);
    EXPECT_NEAR(b.max().y(), 4878817.02, 1e-3);
    EXPECT_NEAR(b.min().z(), 123.93, 1e-3);
}

TEST(PcdReal, MissingHeaderNamesLineOne) {
    auto r = readPcd(sharedData("clouds/pdal-edgecases/missingheader.pcd"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("PCD reader: missingheader.pcd: line 1:"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("no PCD header"), std::string::npos) << r.error().message;
}

TEST(PcdMagic, LooksLikePcd) {
    EXPECT_TRUE(io::looksLikePcd("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"));
    EXPECT_TRUE(io::looksLikePcd("VERSION 0.7\nFIELDS x y z\n"));
    EXPECT_TRUE(io::looksLikePcd("# some comment\r\nFIELDS x y z\r\n"));
    EXPECT_FALSE(io::looksLikePcd("ply\nformat ascii 1.0\n"));
    EXPECT_FALSE(io::looksLikePcd("289814.15 4320978.61 170.76\n"));
    EXPECT_FALSE(io::looksLikePcd(""));
    EXPECT_FALSE(io::looksLikePcd("# only a comment"));
}

TEST(PcdMissing, NotFoundAndDirectory) {
    auto r = readPcd(tmpPath("does-not-exist.pcd"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::NotFound);
    auto d = readPcd(fs::path(SCANTAG_TEST_TMP));
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error().code, ErrorCode::IoError);
}

} // namespace
} // namespace scantag::testio
