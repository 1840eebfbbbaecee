// E57 reader against the real files in shared/data/e57: counts, bounds, attributes, poses, grids.
// Expected values come from each file's XML (cartesianBounds, indexBounds, pose) and from the
// files' own documentation (shared/data/README.md); test_io_e57_oracle.cpp adds an independent decoder.
#include "core/io/E57IO.h"
#include "test_io_common.h"
#include "test_io_e57_rotated.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace scantag::testio {
namespace {

using io::inspectE57;
using io::readE57;

fs::path e57(const std::string& rel) { return sharedData("e57/" + rel); }

io::ReadOutcome mustRead(const std::string& rel, const TaskContext& ctx = {}) {
    auto r = readE57(e57(rel), ctx);
    EXPECT_TRUE(r.ok()) << rel << ": " << (r.ok() ? "" : r.error().describe());
    if (!r.ok()) return {};
    EXPECT_EQ(r->format, "e57");
    for (const Scan& s : r->scans) EXPECT_TRUE(s.cloud.validate(rel).ok()) << rel;
    return std::move(r.value());
}

void expectBounds(const Cloud& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tol) {
    const Eigen::AlignedBox3d b = c.bounds();
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b.min()[k], lo[k], tol) << "axis " << k;
        EXPECT_NEAR(b.max()[k], hi[k], tol) << "axis " << k;
    }
}

TEST(E57Read, PumpScanCountBoundsGridRgbIntensity) {
    const auto out = mustRead("pye57/pumpAVisualReferenceImage.e57");
    ASSERT_EQ(out.scans.size(), 1u);
    const Scan& s = out.scans[0];
    EXPECT_EQ(s.name, "pumpA");
    const Cloud& c = s.cloud;
    EXPECT_EQ(c.size(), 155201u);
    // cartesianBounds from the XML; float positions near 5 m are good to ~0.5 µm.
    expectBounds(c, {-2.903764, -5.301103, -1.899705}, {1.721604, -0.792647, 1.843003}, 2e-6);
    ASSERT_TRUE(c.hasRgb());
    ASSERT_TRUE(c.hasIntensity());
    EXPECT_FALSE(c.hasNormals());
    ASSERT_TRUE(c.isOrganised());
    EXPECT_EQ(c.grid.rows, 1074); // rowIndex 0..1073
    EXPECT_EQ(c.grid.cols, 345);  // columnIndex 0..344
    EXPECT_EQ(c.grid.validCount(), 155201u);
    const auto [lo, hi] = std::minmax_element(c.intensity.begin(), c.intensity.end());
    EXPECT_GE(*lo, 0.0f);
    EXPECT_LE(*hi, 1.0f);
    EXPECT_GT(*hi - *lo, 0.3f); // a real scan spans much of its intensity range
    // First and last record, decoded independently with web-e57 (tests/core/oracles).
    EXPECT_NEAR(c.pointD(0).x(), 1.702286, 1e-6);
    EXPECT_NEAR(c.pointD(0).y(), -3.193588, 1e-6);
    EXPECT_NEAR(c.pointD(0).z(), -1.841843, 1e-6);
    EXPECT_EQ(c.rgb[0], (Rgb8{51, 65, 49}));
    const std::size_t L = c.size() - 1;
    EXPECT_NEAR(c.pointD(L).x(), -1.267624, 1e-6);
    EXPECT_NEAR(c.pointD(L).y(), -0.796402, 1e-6);
    EXPECT_NEAR(c.pointD(L).z(), -1.381729, 1e-6);
    EXPECT_EQ(c.rgb[L], (Rgb8{26, 29, 19}));
    EXPECT_TRUE(s.worldFromScan.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(E57Read, BunnyEncodingsAgree) {
    const auto ref = mustRead("cry-inc/bunnyDouble.e57");
    ASSERT_EQ(ref.scans.size(), 1u);
    const Cloud& r = ref.scans[0].cloud;
    ASSERT_EQ(r.size(), 30571u);
    expectBounds(r, {-0.094689, 0.040011, -0.061873}, {0.061009, 0.187321, 0.058799}, 1e-7);
    struct Variant {
        const char* file;
        double quantum; // the encoding's step, so decoded points may differ by half of it
    };
    for (const Variant v : {Variant{"cry-inc/bunnyFloat.e57", 1e-8}, Variant{"cry-inc/bunnyInt19.e57", 1e-6},
                            Variant{"cry-inc/bunnyInt21.e57", 1e-6}, Variant{"cry-inc/bunnyInt24.e57", 1e-6},
                            Variant{"cry-inc/bunnyInt32.e57", 1e-6}, Variant{"libe57format-testdata/bunnyDouble.e57", 1e-9},
                            Variant{"libe57format-testdata/bunnyInt32.e57", 1e-6}}) {
        SCOPED_TRACE(v.file);
        const auto out = mustRead(v.file);
        ASSERT_EQ(out.scans.size(), 1u);
        const Cloud& c = out.scans[0].cloud;
        ASSERT_EQ(c.size(), r.size());
        expectBounds(c, r.bounds().min(), r.bounds().max(), v.quantum);
        double worst = 0;
        for (std::size_t i = 0; i < c.size(); ++i) worst = std::max(worst, (c.pointD(i) - r.pointD(i)).cwiseAbs().maxCoeff());
        EXPECT_LE(worst, v.quantum) << "point-by-point difference to bunnyDouble";
    }
}

TEST(E57Read, TinyCartesianFloatRgb) {
    const auto out = mustRead("cry-inc/tinyCartesianFloatRgb.e57");
    ASSERT_EQ(out.scans.size(), 1u);
    const Cloud& c = out.scans[0].cloud;
    ASSERT_EQ(c.size(), 2090u);
    ASSERT_TRUE(c.hasRgb());
    expectBounds(c, {-9.779530, 4.513879, 295.524689}, {-6.774238, 7.515461, 298.532166}, 1e-5);
    EXPECT_EQ(c.rgb[0], (Rgb8{219, 218, 222}));
    EXPECT_EQ(c.rgb.back(), (Rgb8{222, 222, 235}));
    EXPECT_NEAR(c.pointD(0).z(), 295.5494689941406, 1e-5);
}

TEST(E57Read, SphericalCoordinatesSkipInvalid) {
    const auto out = mustRead("cry-inc/tiny_spherical.e57");
    ASSERT_EQ(out.scans.size(), 1u);
    const Cloud& c = out.scans[0].cloud;
    // 360 records, half flagged by sphericalInvalidState (the oracle keeps 180 as well).
    EXPECT_EQ(c.size(), 180u);
    EXPECT_NEAR(c.pointD(0).x(), 1.0, 1e-6);
    EXPECT_NEAR(c.pointD(0).y(), 0.0, 1e-6);
    EXPECT_NEAR(c.pointD(0).z(), 0.0, 1e-6);
    expectBounds(c, {6.3e-7, -0.4999986, 0}, {1, 0.4999998, 0.9999997}, 1e-6);
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c.pointD(i).norm(), 1.0, 1e-5) << i; // unit ranges
}

TEST(E57Read, TwoScansWithPosesAndNames) {
    const auto out = mustRead("pdal/A_B.e57");
    ASSERT_EQ(out.scans.size(), 2u);
    std::size_t total = 0;
    for (const Scan& s : out.scans) {
        total += s.cloud.size();
        EXPECT_TRUE(s.worldFromScan.isApprox(Eigen::Isometry3d::Identity())) << s.name;
        EXPECT_EQ(s.sourceFile, e57("pdal/A_B.e57"));
    }
    EXPECT_EQ(total, 6u);
    EXPECT_NE(out.scans[0].name, out.scans[1].name);
}

TEST(E57Read, DifferentFieldsPerScan) {
    const auto out = mustRead("pdal/A_B_different_dims.e57");
    ASSERT_EQ(out.scans.size(), 2u);
    const Scan& a = out.scans[0];
    const Scan& b = out.scans[1];
    EXPECT_EQ(a.name, "no-color");
    EXPECT_EQ(b.name, "with-color");
    ASSERT_EQ(a.cloud.size(), 1u);
    ASSERT_EQ(b.cloud.size(), 1u);
    EXPECT_TRUE(a.cloud.hasIntensity());
    EXPECT_FALSE(a.cloud.hasRgb());
    EXPECT_FALSE(b.cloud.hasIntensity());
    EXPECT_TRUE(b.cloud.hasRgb());
    EXPECT_NEAR(a.cloud.pointD(0).x(), 84.1740264892578125, 1e-5);
    EXPECT_NEAR(a.cloud.pointD(0).y(), 537.2703247070312, 1e-4);
    EXPECT_NEAR(b.cloud.pointD(0).z(), 4.59027576446533203, 1e-6);
    // intensityLimits collapse to one value (0.7596); the value is kept, clamped to 0..1.
    EXPECT_NEAR(a.cloud.intensity[0], 0.759648, 1e-5);
}

TEST(E57Read, MovedVariantsMatchTheirXmlBounds) {
    // A4_moved / A_moved_B move the points (not the pose): compare with each file's cartesianBounds.
    const auto a4 = mustRead("pdal/A4_moved.e57");
    ASSERT_EQ(a4.scans.size(), 1u);
    EXPECT_TRUE(a4.scans[0].worldFromScan.isApprox(Eigen::Isometry3d::Identity()));
    const Eigen::AlignedBox3d b = a4.scans[0].cloud.bounds();
    EXPECT_NEAR(b.min().x(), -44.1194381713867188, 1e-5);
    EXPECT_NEAR(b.max().x(), -43.4673347473144531, 1e-5);
    EXPECT_NEAR(b.min().y(), 0.705303072929382324, 1e-6);
    EXPECT_NEAR(b.max().y(), 1.16860318183898926, 1e-6);
    const auto amb = mustRead("pdal/A_moved_B.e57");
    ASSERT_EQ(amb.scans.size(), 2u);
    const auto ab = mustRead("pdal/A_B.e57");
    ASSERT_EQ(ab.scans.size(), 2u);
    // Scan B is the same in both files, scan A moved by the same offset as A4_moved.
    EXPECT_TRUE(amb.scans[0].cloud.bounds().isApprox(ab.scans[0].cloud.bounds(), 1e-9) !=
                amb.scans[1].cloud.bounds().isApprox(ab.scans[1].cloud.bounds(), 1e-9));
}

TEST(E57Read, PoseFromXml) {
    const auto t = mustRead("pye57/translationWithoutRotation.e57");
    ASSERT_EQ(t.scans.size(), 1u);
    EXPECT_TRUE(t.scans[0].worldFromScan.linear().isApprox(Eigen::Matrix3d::Identity()));
    EXPECT_TRUE(t.scans[0].worldFromScan.translation().isApprox(Eigen::Vector3d(4, 5, 6)));
    // The oracle applies the pose: its world points run from (4,5,6) to (5,6,6).
    const Cloud& c = t.scans[0].cloud;
    ASSERT_EQ(c.size(), 4u);
    Eigen::AlignedBox3d world;
    for (std::size_t i = 0; i < c.size(); ++i) world.extend(t.scans[0].worldFromScan * c.pointD(i));
    EXPECT_TRUE(world.min().isApprox(Eigen::Vector3d(4, 5, 6)));
    EXPECT_TRUE(world.max().isApprox(Eigen::Vector3d(5, 6, 6)));

    // tiny_pc_and_images carries a (non-unit) pose only on its image; the scan itself has none.
    const auto q = mustRead("cry-inc/tiny_pc_and_images.e57");
    ASSERT_EQ(q.scans.size(), 1u);
    EXPECT_TRUE(q.scans[0].worldFromScan.isApprox(Eigen::Isometry3d::Identity()));
}

// The rotation's direction: each of the real file's points must land at R * local + t for the
// quaternion as written (E57 poses map the scan's frame into its parent's), not at R^-1 * local + t.
TEST(E57Read, RotatedPoseTurnsPointsTheWayTheQuaternionSays) {
    const fs::path rotated = rotatedPoseE57();
    ASSERT_FALSE(rotated.empty());
    auto r = readE57(rotated);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 1u);
    const Scan& s = r->scans[0];
    ASSERT_EQ(s.cloud.size(), 4u);
    EXPECT_TRUE(s.worldFromScan.translation().isApprox(Eigen::Vector3d(4, 5, 6)));
    EXPECT_TRUE((s.worldFromScan.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_TRUE((s.worldFromScan.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
    int offAxis = 0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
        const Eigen::Vector3d local = s.cloud.pointD(i);
        offAxis += (local - local.mean() * Eigen::Vector3d::Ones()).norm() > 0.1;
        EXPECT_LT((s.worldFromScan * local - rotatedPoseWorld(local)).norm(), 1e-6) << i << ": local " << local.transpose();
    }
    EXPECT_GE(offAxis, 3); // the points tell the rotation from its inverse
}

TEST(E57Read, IntensityVariants) {
    for (const char* f : {"cry-inc/integer_intensity.e57", "cry-inc/scaled_integer_intensity.e57",
                          "cry-inc/float_intensity_without_min_max.e57"}) {
        SCOPED_TRACE(f);
        const auto out = mustRead(f);
        ASSERT_EQ(out.scans.size(), 1u);
        const Cloud& c = out.scans[0].cloud;
        ASSERT_TRUE(c.hasIntensity());
        ASSERT_GE(c.size(), 1u);
        const auto [lo, hi] = std::minmax_element(c.intensity.begin(), c.intensity.end());
        EXPECT_GE(*lo, 0.0f);
        EXPECT_LE(*hi, 1.0f);
        if (c.size() > 1) EXPECT_GT(*hi, *lo);
    }
    // intensityLimits -66..66: the records hold the two extremes.
    const auto ii = mustRead("cry-inc/integer_intensity.e57");
    ASSERT_EQ(ii.scans[0].cloud.size(), 2u);
    EXPECT_FLOAT_EQ(std::min(ii.scans[0].cloud.intensity[0], ii.scans[0].cloud.intensity[1]), 0.0f);
    EXPECT_FLOAT_EQ(std::max(ii.scans[0].cloud.intensity[0], ii.scans[0].cloud.intensity[1]), 1.0f);
}

TEST(E57Read, NormalsExtensionAndUnknownFields) {
    const auto n = mustRead("pye57/testWithNormals.e57");
    ASSERT_EQ(n.scans.size(), 1u);
    ASSERT_TRUE(n.scans[0].cloud.hasNormals());
    for (const auto& v : n.scans[0].cloud.normals) EXPECT_NEAR(v.norm(), 1.0f, 1e-3f);
    const auto u = mustRead("pye57/testWithUnsupportedField.e57");
    ASSERT_EQ(u.scans.size(), 1u);
    EXPECT_GT(u.scans[0].cloud.size(), 0u);
}

TEST(E57Read, EmptyAndZeroPointFiles) {
    for (const char* f : {"cry-inc/empty.e57", "libe57format-testdata/empty.e57"}) {
        const auto out = mustRead(f);
        EXPECT_TRUE(out.scans.empty()) << f;
    }
    for (const char* f : {"cry-inc/empty_pc.e57", "libe57format-testdata/ZeroPoints.e57", "libe57format-testdata/ZeroPointsInvalid.e57"}) {
        const auto out = mustRead(f);
        ASSERT_EQ(out.scans.size(), 1u) << f;
        EXPECT_TRUE(out.scans[0].cloud.empty()) << f;
    }
}

TEST(E57Read, ErrorsNameFileAndPlace) {
    struct Case {
        const char* file;
        const char* needle;
    };
    for (const Case c : {Case{"cry-inc/corrupt_crc.e57", "CRC mismatch"}, Case{"libe57format-testdata/bad-crc.e57", "CRC mismatch"},
                         Case{"libe57format-testdata/InvalidCVHeader.e57", "section id"}}) {
        SCOPED_TRACE(c.file);
        auto r = readE57(e57(c.file));
        ASSERT_FALSE(r.ok());
        const std::string& m = r.error().message;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_EQ(m.rfind("E57 reader: " + fs::path(c.file).filename().string() + ": ", 0), 0u) << m;
        EXPECT_NE(m.find(c.needle), std::string::npos) << m;
    }
    auto crc = readE57(e57("cry-inc/corrupt_crc.e57"));
    EXPECT_NE(crc.error().message.find(": page "), std::string::npos) << crc.error().message;
    auto missing = readE57(e57("nope.e57"));
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
}

TEST(E57Read, ReadErrorFileHasAnIndexPacketAndBlankedData) {
    // cry-inc names this file after its own reader's failure: the section holds an index packet,
    // which that reader (and web-e57) does not support. The format allows it and we skip it. The
    // point bytes were zeroed (with valid CRCs) when the file was made public, so every record
    // decodes to range 0 and row/column 0: all points at the scanner, one grid cell.
    const auto out = mustRead("cry-inc/read_error.e57");
    ASSERT_EQ(out.scans.size(), 1u);
    const Cloud& c = out.scans[0].cloud;
    EXPECT_EQ(c.size(), 2651u);
    EXPECT_TRUE(c.bounds().min().isZero() && c.bounds().max().isZero());
    ASSERT_TRUE(c.isOrganised());
    EXPECT_EQ(c.grid.rows * c.grid.cols, 1);
    EXPECT_EQ(c.grid.pointAt(0, 0), 0); // the first point keeps the cell
}

TEST(E57Read, AllSharedFilesReadOrFailCleanly) {
    // Every file in the folder either reads into valid scans or fails with a message naming it.
    int read = 0, failed = 0;
    for (const auto& entry : fs::recursive_directory_iterator(sharedData("e57"))) {
        if (entry.path().extension() != ".e57") continue;
        auto r = readE57(entry.path());
        if (r.ok()) {
            ++read;
            for (const Scan& s : r->scans) EXPECT_TRUE(s.cloud.validate(entry.path().string()).ok());
        } else {
            ++failed;
            EXPECT_NE(r.error().message.find(entry.path().filename().string()), std::string::npos) << r.error().message;
        }
        auto info = inspectE57(entry.path());
        if (r.ok()) EXPECT_TRUE(info.ok()) << entry.path();
    }
    EXPECT_GE(read, 40);
    EXPECT_LE(failed, 4);
}

TEST(E57Inspect, PumpSummary) {
    auto r = inspectE57(e57("pye57/pumpAVisualReferenceImage.e57"));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const io::E57Summary& s = r.value();
    EXPECT_EQ(s.versionMajor, 1u);
    EXPECT_EQ(s.guid, "{4F947749-517F-49D1-9AD9-A899110EFFDD}");
    ASSERT_EQ(s.scans.size(), 1u);
    const io::E57ScanSummary& sc = s.scans[0];
    EXPECT_EQ(sc.name, "pumpA");
    EXPECT_EQ(sc.guid, "{116B6772-AC46-41B3-B70C-0C63CC671447}");
    EXPECT_EQ(sc.recordCount, 155201u);
    EXPECT_EQ(sc.gridRows, 1074);
    EXPECT_EQ(sc.gridCols, 345);
    EXPECT_FALSE(sc.spherical);
    const std::vector<std::string> fields = {"cartesianX", "cartesianY", "cartesianZ", "intensity", "colorRed",
                                             "colorGreen", "colorBlue", "rowIndex", "columnIndex", "cartesianInvalidState"};
    EXPECT_EQ(sc.fields, fields);
    ASSERT_EQ(sc.fieldTypes.size(), fields.size());
    EXPECT_EQ(sc.fieldTypes[0].rfind("ScaledInteger(24 bit", 0), 0u) << sc.fieldTypes[0];
    EXPECT_EQ(sc.fieldTypes[4], "Integer(0..255)");
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].name, "pumpVisual");
    EXPECT_EQ(s.images[0].width, 3072);
    EXPECT_EQ(s.images[0].height, 2304);
    EXPECT_EQ(s.images[0].imageFormat, "jpegImage");
    EXPECT_EQ(s.images[0].blobBytes, 1504576u);
}

TEST(E57Inspect, ImagesAndSpherical) {
    auto pin = inspectE57(e57("libe57format-testdata/PinholeImageWithDistortionParameters.e57"));
    ASSERT_TRUE(pin.ok()) << pin.error().describe();
    ASSERT_FALSE(pin->images.empty());
    EXPECT_EQ(pin->images[0].representation, "pinholeRepresentation");
    EXPECT_GT(pin->images[0].width, 0);
    auto sph = inspectE57(e57("cry-inc/tiny_spherical.e57"));
    ASSERT_TRUE(sph.ok());
    ASSERT_EQ(sph->scans.size(), 1u);
    EXPECT_TRUE(sph->scans[0].spherical);
    EXPECT_EQ(sph->scans[0].recordCount, 360u);
}

TEST(E57Read, ProgressAndCancel) {
    std::vector<double> seen;
    TaskContext ctx;
    ctx.progress = [&](double f) { seen.push_back(f); };
    const auto out = mustRead("pye57/pumpAVisualReferenceImage.e57", ctx);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    EXPECT_GE(seen.size(), 3u); // 155k points: at least start, one stride, end

    std::stop_source stop;
    stop.request_stop();
    TaskContext cancelled{stop.get_token(), {}, {}};
    auto r = readE57(e57("pye57/pumpAVisualReferenceImage.e57"), cancelled);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
}

TEST(E57Read, Signature) {
    EXPECT_TRUE(io::looksLikeE57("ASTM-E57\x01"));
    EXPECT_FALSE(io::looksLikeE57("ASTM-E5"));
    EXPECT_FALSE(io::looksLikeE57("ply\nformat"));
    EXPECT_TRUE(io::looksLikeE57(readBytes(e57("pdal/A4.e57")).substr(0, 16)));
}

} // namespace
} // namespace scantag::testio
