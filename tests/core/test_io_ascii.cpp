// ASCII point reader against PDAL's text and PTS test files (values read off the files by eye and
// with a Python split) and synthetic tables for separators, headers, bad lines and the two-thread
// split.
#include "test_io_common.h"
#include "test_io_pcd_common.h"

#include "core/io/AsciiIO.h"

#include <cmath>

namespace scantag::testio {
namespace {

using io::parseAsciiPointsBytes;
using io::readAsciiPoints;

Cloud cloudOf(const Result<io::ReadOutcome>& r) { // a copy: callers pass temporaries
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.value().scans.at(0).cloud;
}


std::string edge(const std::string& name) { return sharedData("clouds/pdal-edgecases/" + name).string(); }

TEST(AsciiReal, CrlfHeaderWithIntensityUtm) {
    auto r = readAsciiPoints(edge("crlf_test.txt"));
    const Cloud& c = cloudOf(r);
    EXPECT_EQ(r->format, "txt");
    EXPECT_EQ(r->scans[0].name, "crlf_test");
    ASSERT_EQ(c.size(), 10u);
    expectPoint(c, 0, 289814.15, 4320978.61, 170.76, 1e-4);
    expectPoint(c, 9, 289818.50, 4320980.59, 170.58, 1e-4);
    ASSERT_TRUE(c.hasIntensity());
    // Intensity 0..9 is beyond 0..1, so it is taken as 8-bit: divided by 255.
    EXPECT_FLOAT_EQ(c.intensity[0], 0.0f);
    EXPECT_FLOAT_EQ(c.intensity[9], 9.0f / 255.0f);
}

TEST(AsciiReal, QuotedHeader) {
    const Cloud& c = cloudOf(readAsciiPoints(edge("quoted.txt")));
    ASSERT_EQ(c.size(), 9u);
    expectPoint(c, 0, 0, 1, 2);
    expectPoint(c, 8, 29, 22, 2);
    EXPECT_FALSE(c.hasIntensity());
}

TEST(AsciiReal, QuotedHeaderWithExtraColumns) {
    const Cloud& c = cloudOf(readAsciiPoints(edge("largescan.txt")));
    ASSERT_EQ(c.size(), 6u);
    expectPoint(c, 0, 377445.342, 986746.942, 7.062, 1e-4);
    // 500 km from the first point (the origin): float positions there step by 1/32 m.
    expectPoint(c, 5, 656883.274, 964617.060, 33.903, 0.04);
    EXPECT_FALSE(c.hasIntensity()); // OffsetTime and ScanAngleRank are not attributes we keep
}

TEST(AsciiReal, UtmWithoutIntensity) {
    const Cloud& c = cloudOf(readAsciiPoints(edge("utm17_1.txt")));
    ASSERT_EQ(c.size(), 10u);
    expectPoint(c, 4, 289816.08, 4320979.50, 170.68, 1e-4);
    EXPECT_GT(c.origin.norm(), 1e6);
}

TEST(AsciiReal, MissingHeaderFourColumnsAreXyzIntensity) {
    const Cloud& c = cloudOf(readAsciiPoints(edge("missingheader.txt")));
    ASSERT_EQ(c.size(), 5u);
    expectPoint(c, 2, 3, 3, 3);
    ASSERT_TRUE(c.hasIntensity());
    EXPECT_FLOAT_EQ(c.intensity[0], 25.0f / 255.0f);
    EXPECT_FLOAT_EQ(c.intensity[4], 45.0f / 255.0f);
}

TEST(AsciiReal, BadHeaderNamesXTwice) {
    auto r = readAsciiPoints(edge("badheader.txt"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("ASCII point reader: badheader.txt: line 1: header names 'x' twice (columns 1 and 3)"), std::string::npos)
        << r.error().message;
}

TEST(AsciiReal, LeicaPtsWithIntensityAndColour) {
    auto r = readAsciiPoints(edge("autzen.pts"));
    const Cloud& c = cloudOf(r);
    EXPECT_EQ(r->format, "pts");
    ASSERT_EQ(c.size(), 10u);
    expectPoint(c, 0, 636110.300003, 849345.050003, 512.139999, 1e-4);
    expectPoint(c, 9, 636125.879990, 848971.060013, 428.050003, 1e-4);
    ASSERT_TRUE(c.hasIntensity());
    ASSERT_TRUE(c.hasRgb());
    EXPECT_NEAR(c.intensity[0], (-1613.0 + 2048.0) / 4095.0, 1e-6);
    EXPECT_NEAR(c.intensity[2], (602.0 + 2048.0) / 4095.0, 1e-6);
    EXPECT_EQ(c.rgb[0], (Rgb8{52, 70, 64}));
    EXPECT_EQ(c.rgb[9], (Rgb8{114, 127, 100}));

    const Cloud& t = cloudOf(readAsciiPoints(edge("test.pts")));
    ASSERT_EQ(t.size(), 19u);
    expectPoint(t, 0, 3.980972, -2.006119, -0.010086);
    expectPoint(t, 18, -19.501053, -24.533554, -1.533951);
    EXPECT_EQ(t.rgb[18], (Rgb8{17, 13, 12}));
}

TEST(AsciiReal, PtsXyzOnlyWithoutFinalNewline) {
    LogCapture log;
    const Cloud& c = cloudOf(readAsciiPoints(edge("bunny_8.pts"), log.ctx()));
    // The count line says 8, the file holds 9 point lines (the last without '\n'): all are read.
    ASSERT_EQ(c.size(), 9u);
    expectPoint(c, 0, -0.037829, 0.12794, 0.004474);
    expectPoint(c, 8, -0.025508, 0.112568, 0.036676);
    EXPECT_FALSE(c.hasIntensity());
    EXPECT_TRUE(log.any("bunny_8.pts: line 1: the PTS count line says 8 points, the file holds 9"));
}

TEST(AsciiReal, PolarLidarCsvIsNotPoints) {
    auto r = readAsciiPoints(sharedData("lidar2d/single-scan-csv/lidar01.csv"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("lidar01.csv: line 1: 2 numbers per line"), std::string::npos) << r.error().message;
}

TEST(AsciiSynthetic, SeparatorsAndBlanks) {
    for (const std::string& text : {std::string("1 2 3\n4 5 6\n"), std::string("1\t2\t3\r\n\r\n4\t5\t6\r\n"), std::string("1,2,3\n4, 5, 6"),
                                    std::string("1;2;3\n\n\n4 ; 5 ; 6\n"), std::string("  +1  2 3  \n 4 5 6e0\n\n")}) {
        auto r = parseAsciiPointsBytes(text, "s.xyz");
        const Cloud& c = cloudOf(r);
        ASSERT_EQ(c.size(), 2u) << text;
        EXPECT_EQ(r->format, "xyz");
        expectPoint(c, 0, 1, 2, 3);
        expectPoint(c, 1, 4, 5, 6);
    }
}

TEST(AsciiSynthetic, HeaderNamesPickColumns) {
    const std::string text = "//Red;Green;Blue;Z;Y;X;Intensity;Nx;Ny;Nz\n10;20;30;3;2;1;0.5;0;0;1\n40;50;60;6;5;4;0.25;0;1;0\n";
    auto r = parseAsciiPointsBytes(text, "named.csv");
    const Cloud& c = cloudOf(r);
    EXPECT_EQ(r->format, "csv");
    ASSERT_EQ(c.size(), 2u);
    expectPoint(c, 0, 1, 2, 3);
    EXPECT_EQ(c.rgb[1], (Rgb8{40, 50, 60}));
    EXPECT_FLOAT_EQ(c.intensity[0], 0.5f); // already 0..1: kept as is
    ASSERT_TRUE(c.hasNormals());
    EXPECT_EQ(c.normals[1], Eigen::Vector3f(0, 1, 0));
}

TEST(AsciiSynthetic, ColumnCountRule) {
    const Cloud& six = cloudOf(parseAsciiPointsBytes("1 2 3 255 128 0\n", "six.xyz"));
    EXPECT_FALSE(six.hasIntensity());
    EXPECT_EQ(six.rgb.at(0), (Rgb8{255, 128, 0}));
    const Cloud& seven = cloudOf(parseAsciiPointsBytes("1 2 3 4000 1 2 300\n1 2 3 0 1 2 3\n", "seven.xyz"));
    EXPECT_EQ(seven.rgb.at(0), (Rgb8{1, 2, 255}));
    EXPECT_FLOAT_EQ(seven.intensity.at(0), 4000.0f / 4095.0f); // 12-bit range
    const Cloud& wide = cloudOf(parseAsciiPointsBytes("1 2 3 -5 7\n1 2 3 5 7\n", "five.xyz"));
    EXPECT_FALSE(wide.hasIntensity());
    EXPECT_FALSE(wide.hasRgb());
    const Cloud& neg = cloudOf(parseAsciiPointsBytes("0 0 0 -10\n0 0 0 30\n", "neg.xyz"));
    EXPECT_FLOAT_EQ(neg.intensity.at(0), 0.0f); // negative: min..max onto 0..1
    EXPECT_FLOAT_EQ(neg.intensity.at(1), 1.0f);
}

TEST(AsciiSynthetic, BadLinesSkippedWithWarning) {
    std::string text = "x y z\n";
    for (int i = 0; i < 10; ++i) text += std::to_string(i) + " 0 0\n";
    text += "oops 1 2\n";   // line 12
    text += "1 2\n";        // line 13
    text += "7 7 7 7\n";    // line 14
    LogCapture log;
    const Cloud& c = cloudOf(parseAsciiPointsBytes(text, "bad.xyz", log.ctx()));
    EXPECT_EQ(c.size(), 10u);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("skipped 3 malformed lines, the first at line 12 ('oops' is not a number)"), std::string::npos)
        << log.warnings[0];
}

TEST(AsciiSynthetic, MostlyBadIsMalformed) {
    auto r = parseAsciiPointsBytes("1 2 3\n4 5\n6 7\n8 nine 10\n", "worse.xyz");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("line 2: expected 3 numbers, got 2; 3 of 4 point lines are malformed"), std::string::npos)
        << r.error().message;
}

TEST(AsciiSynthetic, EmptyAndHeaderOnly) {
    for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
             {"", "file is empty"}, {"\n \r\n\t\n", "only blank lines"}, {"x,y,z\n", "line 1: no point lines follow"},
             {"x,y,intensity\n1,2,3\n", "line 1: header has no z column"}, {"x,y,z\n1,2,3,4\n", "header names 3 columns, but line 2 has 4"},
             {"hello world\nfoo bar baz\n", "'foo' is not a number"}}) {
        auto r = parseAsciiPointsBytes(text, "e.txt");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << "want '" << needle << "' in " << r.error().message;
    }
}

TEST(AsciiSynthetic, PtsCountMismatchWarns) {
    LogCapture log;
    const Cloud& c = cloudOf(parseAsciiPointsBytes("5\n1 2 3 0 1 2 3\n4 5 6 100 4 5 6\n", "few.pts", log.ctx()));
    EXPECT_EQ(c.size(), 2u);
    EXPECT_NEAR(c.intensity[0], 2048.0 / 4095.0, 1e-6);
    EXPECT_TRUE(log.any("line 1: the PTS count line says 5 points, the file holds 2"));
}

TEST(AsciiSynthetic, NonFiniteCoordinatesDropped) {
    LogCapture log;
    const Cloud& c = cloudOf(parseAsciiPointsBytes("1 2 3\nnan 2 3\n4 inf 6\n7 8 9\n", "nf.xyz", log.ctx()));
    EXPECT_EQ(c.size(), 2u);
    EXPECT_TRUE(log.any("dropped 2 points"));
}

// Big enough for the two-thread path; values encode the line so order and content are checkable
// across the split, and bad lines on both sides check line numbering of the second half.
TEST(AsciiSynthetic, TwoThreadSplitKeepsOrderAndLineNumbers) {
    std::string text = "X,Y,Z,Intensity,R,G,B\n";
    const int n = 120000;
    for (int i = 0; i < n; ++i) {
        text += std::to_string(500000 + i % 1000) + "." + std::to_string(i % 100) + "," + std::to_string(i % 977) + ",-" + std::to_string(i % 13) +
                "," + std::to_string(i % 256) + "," + std::to_string(i % 256) + ",1,2\r\n";
        if (i == 100000) text += "broken line\r\n"; // file line 100003
    }
    ASSERT_GT(text.size(), std::size_t(1) << 21);
    LogCapture log;
    auto r = parseAsciiPointsBytes(text, "split.csv", log.ctx());
    const Cloud& c = cloudOf(r);
    ASSERT_EQ(c.size(), std::size_t(n));
    for (int i : {0, 1, 59999, 60000, 60001, 100000, 100001, n - 1}) {
        const Eigen::Vector3d p = c.pointD(std::size_t(i));
        EXPECT_NEAR(p.x(), 500000 + i % 1000 + (i % 100) / (i % 100 < 10 ? 10.0 : 100.0), 1e-4) << i;
        EXPECT_EQ(p.y(), double(i % 977)) << i;
        EXPECT_EQ(p.z(), -double(i % 13)) << i;
        EXPECT_FLOAT_EQ(c.intensity[std::size_t(i)], float(i % 256) / 255.0f) << i;
        EXPECT_EQ(c.rgb[std::size_t(i)], (Rgb8{std::uint8_t(i % 256), 1, 2})) << i;
    }
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("skipped 1 malformed line, the first at line 100003"), std::string::npos) << log.warnings[0];
}

TEST(AsciiSynthetic, CancelledLargeInput) {
    std::string text;
    for (int i = 0; i < 200000; ++i) text += "1 2 3\n";
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    auto r = parseAsciiPointsBytes(text, "c.xyz", ctx);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
}

} // namespace
} // namespace scantag::testio
