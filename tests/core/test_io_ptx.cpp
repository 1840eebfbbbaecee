// PTX reader against real files (PDAL's test data, the E57-derived pump room scan) and hand-made
// broken files whose error position we know.
#include "test_io_common.h"

#include <string_view>
#include <vector>

using namespace scantag;
using namespace scantag::testio;

namespace {

Eigen::Vector3d cellPoint(const Cloud& c, int row, int col) {
    const std::int32_t i = c.grid.pointAt(row, col);
    EXPECT_GE(i, 0) << "cell " << row << "," << col << " has no point";
    return i >= 0 ? c.pointD(std::size_t(i)) : Eigen::Vector3d::Constant(NAN);
}

} // namespace

TEST(PtxReader, PumpRoomFromE57HasTheKnownGridCountAndBounds) {
    const auto file = sharedData("ptx/pumpA-derived/pumpA_from_e57.ptx");
    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "ptx");
    ASSERT_EQ(r->scans.size(), 1u);
    const Scan& s = r->scans[0];
    EXPECT_EQ(s.name, "pumpA_from_e57");
    EXPECT_EQ(s.sourceFile, file);
    const Cloud& c = s.cloud;
    EXPECT_EQ(c.grid.cols, 345);
    EXPECT_EQ(c.grid.rows, 1074);
    EXPECT_EQ(c.size(), 155201u);
    EXPECT_EQ(c.grid.validCount(), 155201u);
    EXPECT_TRUE(c.hasIntensity());
    EXPECT_TRUE(c.hasRgb());
    EXPECT_FALSE(c.hasNormals());
    EXPECT_TRUE(c.origin.isZero()); // room-sized data needs no offset
    EXPECT_TRUE(s.worldFromScan.matrix().isIdentity(0.0));
    EXPECT_TRUE(s.scannerOrigin.isZero());
    // The README gives the E57's bounds to two decimals; these are the file's extremes.
    const auto box = c.bounds();
    EXPECT_NEAR(box.min().x(), -2.903763, 1e-6);
    EXPECT_NEAR(box.max().x(), 1.721603, 1e-6);
    EXPECT_NEAR(box.min().y(), -5.301102, 1e-6);
    EXPECT_NEAR(box.max().y(), -0.792648, 1e-6);
    EXPECT_NEAR(box.min().z(), -1.899704, 1e-6);
    EXPECT_NEAR(box.max().z(), 1.843002, 1e-6);
    // Column-major: the file's line 11 + 170*1074 is row 0 of column 170.
    const std::int32_t i = c.grid.pointAt(0, 170);
    ASSERT_GE(i, 0);
    EXPECT_NEAR(c.pointD(std::size_t(i)).x(), -0.459152, 1e-6);
    EXPECT_NEAR(c.pointD(std::size_t(i)).y(), -1.796219, 1e-6);
    EXPECT_NEAR(c.pointD(std::size_t(i)).z(), -1.851181, 1e-6);
    EXPECT_NEAR(c.intensity[std::size_t(i)], 0.481338f, 1e-6);
    EXPECT_EQ(c.rgb[std::size_t(i)], (Rgb8{44, 53, 38}));
    EXPECT_NEAR(cellPoint(c, 100, 170).z(), -1.681961, 1e-6);
}

TEST(PtxReader, PdalWithColourGridAndGeoreferencedCoordinates) {
    auto r = io::readPtx(sharedData("ptx/pdal/1.2-with-color.ptx"));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 1u);
    const Cloud& c = r->scans[0].cloud;
    EXPECT_EQ(c.grid.cols, 15);
    EXPECT_EQ(c.grid.rows, 71);
    EXPECT_EQ(c.size(), 15u * 71u); // no missing points in this file
    ASSERT_TRUE(c.hasRgb());
    // Coordinates near (637012, 849028) get an origin offset so floats keep sub-mm steps.
    EXPECT_EQ(c.origin, Eigen::Vector3d(637012, 849028, 432));
    const Eigen::Vector3d first = cellPoint(c, 0, 0);
    EXPECT_NEAR(first.x(), 637012.24, 1e-4);
    EXPECT_NEAR(first.y(), 849028.31, 1e-4);
    EXPECT_NEAR(first.z(), 431.66, 1e-4);
    EXPECT_EQ(c.rgb[std::size_t(c.grid.pointAt(0, 0))], (Rgb8{68, 77, 88}));
    const Eigen::Vector3d endOfColumn0 = cellPoint(c, 70, 0); // file line 81
    EXPECT_NEAR(endOfColumn0.x(), 636782.32, 1e-4);
    EXPECT_NEAR(endOfColumn0.z(), 426.41, 1e-4);
    const Eigen::Vector3d last = cellPoint(c, 70, 14); // the file's last line, 4.2 km from the origin
    EXPECT_NEAR(last.x(), 637342.85, 1e-3);
    EXPECT_NEAR(last.y(), 853240.32, 1e-3);
    EXPECT_EQ(c.rgb[std::size_t(c.grid.pointAt(70, 14))], (Rgb8{138, 107, 136}));
}

TEST(PtxReader, PdalNoColourHasIntensityOnly) {
    auto r = io::readPtx(sharedData("ptx/pdal/no-color.ptx"));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    EXPECT_EQ(c.grid.cols, 15);
    EXPECT_EQ(c.grid.rows, 1);
    EXPECT_EQ(c.size(), 15u);
    EXPECT_FALSE(c.hasRgb());
    ASSERT_TRUE(c.hasIntensity());
    const std::size_t i = std::size_t(c.grid.pointAt(0, 14));
    EXPECT_NEAR(c.pointD(i).x(), 635795.24, 1e-4);
    EXPECT_NEAR(c.pointD(i).z(), 426.61, 1e-4);
    EXPECT_NEAR(c.intensity[i], 0.035645f, 1e-7);
}

TEST(PtxReader, MultipleScansWithNonRigidTransformAgreeInWorld) {
    std::vector<std::string> warnings;
    TaskContext ctx;
    ctx.log = [&](LogLevel level, std::string_view m) {
        if (level == LogLevel::Warning) warnings.emplace_back(m);
    };
    auto r = io::readScanFile(sharedData("ptx/pdal/multiple-and-transform.ptx"), ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 2u);
    const Scan& a = r->scans[0];
    const Scan& b = r->scans[1];
    EXPECT_EQ(a.name, "multiple-and-transform_1");
    EXPECT_EQ(b.name, "multiple-and-transform_2");
    EXPECT_EQ(a.cloud.grid.cols, 2);
    EXPECT_EQ(a.cloud.grid.rows, 2);
    EXPECT_EQ(b.cloud.grid.cols, 4);
    EXPECT_EQ(b.cloud.grid.rows, 1);

    // Header of scan 1: translation (600000, 800000, 400) on the last transform line, and a z
    // scale of 2, which is not a pose: it goes into the points and is reported.
    EXPECT_TRUE(a.worldFromScan.linear().isIdentity(1e-12));
    EXPECT_EQ(a.worldFromScan.translation(), Eigen::Vector3d(600000, 800000, 400));
    EXPECT_NEAR(a.scannerOrigin.norm(), 0.0, 1e-9); // header position = translation
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("not rigid"), std::string::npos) << warnings[0];
    const Eigen::Vector3d local = cellPoint(a.cloud, 0, 0);
    EXPECT_NEAR(local.x(), 37012.24, 1e-3);
    EXPECT_NEAR(local.z(), 2 * 15.83, 1e-4);

    EXPECT_TRUE(b.worldFromScan.matrix().isIdentity(0.0));
    // Scan 2 stores the same four points already in world coordinates.
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d wa = a.worldFromScan * cellPoint(a.cloud, k % 2, k / 2);
        const Eigen::Vector3d wb = b.worldFromScan * cellPoint(b.cloud, 0, k);
        EXPECT_NEAR((wa - wb).norm(), 0.0, 2e-3) << "point " << k;
        EXPECT_NEAR(a.cloud.intensity[std::size_t(a.cloud.grid.pointAt(k % 2, k / 2))],
                    b.cloud.intensity[std::size_t(b.cloud.grid.pointAt(0, k))], 1e-7);
    }
}

TEST(PtxReader, ComplexTransformIsTheLastLineTranslationAndTransposedRotation) {
    std::vector<std::string> warnings;
    TaskContext ctx;
    ctx.log = [&](LogLevel, std::string_view m) { warnings.emplace_back(m); };
    auto r = io::readPtx(sharedData("ptx/pdal/complex-transform.ptx"), ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 1u);
    const Scan& s = r->scans[0];
    EXPECT_TRUE(warnings.empty()) << warnings[0]; // 6-decimal rotation: rounding, not a stretch
    EXPECT_EQ(s.cloud.grid.cols, 2);
    EXPECT_EQ(s.cloud.grid.rows, 6);
    EXPECT_EQ(s.cloud.size(), 4u);
    EXPECT_TRUE(s.cloud.hasRgb());
    const Eigen::Vector3d t = s.worldFromScan.translation();
    EXPECT_NEAR(t.x(), -3.028748, 1e-12);
    EXPECT_NEAR(t.y(), -3.819741, 1e-12);
    EXPECT_NEAR(t.z(), -1.384333, 1e-12);
    // File line 1 of the transform, "0.999979 -0.003604 -0.005365 0", is the image of the x axis.
    const Eigen::Matrix3d rot = s.worldFromScan.linear();
    EXPECT_NEAR(rot(0, 0), 0.999979, 2e-6);
    EXPECT_NEAR(rot(1, 0), -0.003604, 2e-6);
    EXPECT_NEAR(rot(2, 0), -0.005365, 2e-6);
    EXPECT_NEAR(rot(0, 1), 0.003613, 2e-6);
    EXPECT_NEAR(rot(0, 2), 0.005359, 2e-6);
    EXPECT_NEAR(rot(1, 2), -0.001650, 2e-6);
    EXPECT_NEAR((rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.scannerOrigin.norm(), 0.0, 1e-9);
    // Lines 5..8 of the data are the valid ones: rows 4, 5 of column 0, rows 0, 1 of column 1.
    EXPECT_LT(s.cloud.grid.pointAt(3, 0), 0);
    const Eigen::Vector3d p = cellPoint(s.cloud, 4, 0);
    EXPECT_NEAR(p.x(), -0.005630, 1e-6);
    EXPECT_NEAR(p.y(), 0.645218, 1e-6);
    EXPECT_NEAR(p.z(), -0.440506, 1e-6);
    EXPECT_EQ(s.cloud.rgb[std::size_t(s.cloud.grid.pointAt(4, 0))], (Rgb8{33, 38, 24}));
    EXPECT_NEAR(cellPoint(s.cloud, 1, 1).y(), 0.647598, 1e-6);
    EXPECT_LT(s.cloud.grid.pointAt(2, 1), 0);
}

namespace {

const std::string kHeader2x2 = "2\r\n2\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n1 0 0 0\r\n0 1 0 0\r\n0 0 1 0\r\n0 0 0 1\r\n";

Error ptxError(const std::string& name, const std::string& text) {
    const auto file = tmpPath(name);
    writeBytes(file, text);
    auto r = io::readScanFile(file);
    EXPECT_FALSE(r.ok()) << name << " was accepted";
    if (r.ok()) return makeError(ErrorCode::Ok, "");
    EXPECT_NE(r.error().message.find(name), std::string::npos) << r.error().message;
    return r.error();
}

} // namespace

TEST(PtxReader, CrlfFileWithShortMissingLinesReads) {
    const auto file = tmpPath("crlf.ptx");
    writeBytes(file, kHeader2x2 + "1 2 3 0.5\r\n0 0 0\r\n\r\n4 5 6 0.25\r\n7 8 9 1\r\n");
    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    EXPECT_EQ(c.size(), 3u);
    EXPECT_EQ(cellPoint(c, 0, 0), Eigen::Vector3d(1, 2, 3));
    EXPECT_LT(c.grid.pointAt(1, 0), 0);
    EXPECT_EQ(cellPoint(c, 0, 1), Eigen::Vector3d(4, 5, 6));
    EXPECT_EQ(cellPoint(c, 1, 1), Eigen::Vector3d(7, 8, 9));
    EXPECT_FLOAT_EQ(c.intensity[std::size_t(c.grid.pointAt(0, 1))], 0.25f);
}

TEST(PtxReader, ErrorsNameTheLineAndTheProblem) {
    const std::string pts = "1 2 3 0.5\n1 2 3 0.5\n1 2 3 0.5\n";
    Error e = ptxError("fields.ptx", kHeader2x2 + pts + "1 2\n");
    EXPECT_EQ(e.code, ErrorCode::MalformedFile);
    EXPECT_NE(e.message.find("line 14: expected 4 or 7 numbers"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("got 2"), std::string::npos) << e.message;

    e = ptxError("mixed.ptx", kHeader2x2 + pts + "1 2 3 0.5 1 2 3\n");
    EXPECT_NE(e.message.find("line 14: expected 4 numbers like the scan's first point"), std::string::npos) << e.message;

    e = ptxError("nan-text.ptx", kHeader2x2 + "1 2 abc 0.5\n" + pts);
    EXPECT_NE(e.message.find("line 11: 'abc' is not a number"), std::string::npos) << e.message;

    e = ptxError("short.ptx", kHeader2x2 + "1 2 3 0.5\n1 2 3 0.5\n1 2 3 0.5\n1 2 3 0.5\n2\n2\n0 0 0\n");
    EXPECT_NE(e.message.find("grid needs at least"), std::string::npos) << e.message;

    e = ptxError("few-lines.ptx", "3\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n" + pts + pts);
    EXPECT_NE(e.message.find("file ends after 6 of the 9 point lines"), std::string::npos) << e.message;

    e = ptxError("negative.ptx", "-2\n2\n" + kHeader2x2.substr(6) + pts + pts);
    EXPECT_NE(e.message.find("line 1: scan 1 column count must be a positive integer"), std::string::npos) << e.message;

    e = ptxError("huge.ptx", "1000000\n1000000\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 2 3 0.5\n");
    EXPECT_NE(e.message.find("line 1: 1000000 x 1000000 grid has more than 2^31-1 cells"), std::string::npos) << e.message;

    e = ptxError("big-enough.ptx", "40000\n40000\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 2 3 0.5\n");
    EXPECT_NE(e.message.find("bytes of points, only"), std::string::npos) << e.message;

    e = ptxError("affine.ptx", "2\n2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n" + pts + pts);
    EXPECT_NE(e.message.find("line 7: transform line must end in 0"), std::string::npos) << e.message;

    e = ptxError("header-short.ptx", "2\n2\n0 0\n" + pts + pts);
    EXPECT_NE(e.message.find("line 3: expected 3 numbers (scanner position), got 2"), std::string::npos) << e.message;

    e = ptxError("blank.ptx", " \n\n");
    EXPECT_NE(e.message.find("no scan header"), std::string::npos) << e.message;
}
