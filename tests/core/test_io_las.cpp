// The LAS reader against every file in shared/data/las: real files from PDAL and laspy, each with
// its point count, format, first and last point, bounds, intensity and colour. The expected values
// were decoded independently (a Python struct decode of the records, cross-checked against
// @loaders.gl/las for the formats it reads; see test_io_las_oracle.cpp for the live comparison).
#include "test_io_las_common.h"

#include <algorithm>
#include <array>
#include <set>

using namespace scantag;
using namespace scantag::testio;
using namespace scantag::testlas;

namespace {

struct Expected {
    const char* file;
    std::size_t count;
    const char* format;
    std::array<double, 3> first, last, min, max;
    int firstIntensity, lastIntensity; // raw uint16
    std::array<int, 3> firstRgb, lastRgb; // -1: the format has no colour
};

// clang-format off
const Expected kReadable[] = {
    {"pdal/1.2-empty-geotiff-vlrs.las", 43, "las-1.2-pf1", {-19.928999999999995, -14.840250000000001, -12.148999999999994}, {211.08525, 81.46075, -8.505749999999999}, {-25.79175, -15.9695, -13.112500000000004}, {211.08525, 81.46075, 3.2832500000000024}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/1.2-with-color.las", 1065, "las-1.2-pf3", {637012.24, 849028.31, 431.66}, {637342.85, 853240.3200000001, 423.92}, {635619.85, 848899.7000000001, 406.59000000000003}, {638982.55, 853535.43, 586.38}, 143, 116, {68, 77, 88}, {138, 107, 136}},
    {"pdal/100-points.las", 100, "las-1.2-pf3", {636782.3200000001, 849043.18, 426.41}, {637738.91, 853334.88, 421.06}, {635717.85, 848953.74, 409.19}, {638944.9500000001, 853483.3, 530.61}, 157, 105, {140, 104, 132}, {99, 103, 116}},
    {"pdal/4_6_crop.las", 23875, "las-1.2-pf3", {1639798.46, 1454500.25, 7091.26}, {1639603.23, 1454699.71, 7094.3}, {1639600.0, 1454500.02, 7077.92}, {1639799.98, 1454700.0, 7139.7}, 2, 1, {0, 0, 0}, {0, 0, 0}},
    {"pdal/autzen-point-format-3.las", 106, "las-1.2-pf3", {636083.3, 849398.65, 407.35}, {637857.41, 853213.98, 424.87}, {635616.31, 848977.79, 407.35}, {638864.6, 853362.37, 536.84}, 65, 186, {0, 0, 0}, {0, 0, 0}},
    {"pdal/autzen_trim.las", 110000, "las-1.2-pf3", {637177.98, 849393.9500000001, 411.19}, {636037.88, 849336.9400000001, 423.2}, {636001.76, 848935.2000000001, 406.26}, {637179.22, 849497.9, 520.51}, 4, 100, {84, 102, 93}, {64, 74, 70}},
    {"pdal/extrabytes.las", 1065, "las-1.4-pf3", {637012.24, 849028.31, 431.66}, {637342.85, 853240.3200000001, 423.92}, {635619.85, 848899.7000000001, 406.59000000000003}, {638982.55, 853535.43, 586.38}, 143, 116, {68, 77, 88}, {138, 107, 136}},
    {"pdal/gps-time-nan.las", 1, "las-1.2-pf1", {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/hextest.las", 8, "las-1.2-pf0", {0.0, 0.0, 0.0}, {2.0, 1.6500000000000001, 0.0}, {0.0, 0.0, 0.0}, {2.0, 2.31, 0.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/interesting.las", 1065, "las-1.2-pf3", {637012.24, 849028.31, 431.66}, {637342.85, 853240.3200000001, 423.92}, {635619.85, 848899.7000000001, 406.59000000000003}, {638982.55, 853535.43, 586.38}, 143, 116, {68, 77, 88}, {138, 107, 136}},
    {"pdal/lots_of_vlr.las", 1, "las-1.1-pf1", {715001.346, 839349.171, 17.275000000000002}, {715001.346, 839349.171, 17.275000000000002}, {715001.346, 839349.171, 17.275000000000002}, {715001.346, 839349.171, 17.275000000000002}, 105, 105, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/mvk-thin.las", 6280, "las-1.2-pf1", {2045008.1700000002, 1272222.6400000001, 106.61}, {2049988.1400000001, 1267517.93, 108.12}, {2045001.76, 1267501.19, 95.79}, {2049993.9200000002, 1272499.79, 228.73000000000002}, 71, 87, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/prec3.las", 110, "las-1.2-pf3", {637177.98, 849393.9500000001, 411.19}, {636034.83, 849387.53, 458.83}, {636034.83, 848941.72, 407.32}, {637177.98, 849442.38, 496.19}, 4, 16, {84, 102, 93}, {80, 84, 74}},
    {"pdal/sample_c.las", 14408, "las-1.2-pf3", {674522.0000134277, 1206771.7500170898, 627.590029296875}, {674602.9700134278, 1206783.63001709, 653.180029296875}, {674521.9200134277, 1206740.0800170898, 627.530029296875}, {674605.3200134278, 1206814.9600170897, 656.230029296875}, 1931, 2376, {191, 202, 193}, {172, 186, 180}},
    {"pdal/sample_nc.las", 14408, "las-1.2-pf3", {674522.0000134277, 1206771.7500170898, 627.590029296875}, {674602.9700134278, 1206783.63001709, 653.180029296875}, {674521.9200134277, 1206740.0800170898, 627.530029296875}, {674605.3200134278, 1206814.9600170897, 656.230029296875}, 1931, 2376, {191, 202, 193}, {172, 186, 180}},
    {"pdal/simple.las", 1065, "las-1.2-pf3", {637012.24, 849028.31, 431.66}, {637342.85, 853240.3200000001, 423.92}, {635619.85, 848899.7000000001, 406.59000000000003}, {638982.55, 853535.43, 586.38}, 143, 116, {68, 77, 88}, {138, 107, 136}},
    {"pdal/spec_3.las", 10, "las-1.2-pf3", {289814.15, 4320978.61, 170.76}, {289818.5, 4320980.59, 170.58}, {289814.15, 4320978.61, 170.58}, {289818.5, 4320980.59, 170.76}, 260, 260, {0, 0, 0}, {0, 0, 0}},
    {"pdal/test1_4.las", 1000, "las-1.4-pf6", {1694510.3869346841, 1816497.966263977, 5598.3596128149675}, {1694291.6363326558, 1816493.0662305846, 5597.089652537912}, {1694038.4456374517, 1816492.7062700584, 5592.7499174683535}, {1694539.677014474, 1816497.9762624602, 5599.069686751426}, 41, 36, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/warsaw_small.las", 3000, "las-1.2-pf3", {639944.97, 485154.44, 84.82000000000001}, {639930.4, 485170.88, 102.86}, {639913.26, 485143.14, 84.7}, {639946.75, 485175.91, 104.55}, 633, 3132, {126, 121, 103}, {121, 107, 83}},
    {"pdal/permutations/1.0_0.las", 1, "las-1.0-pf0", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.0_1.las", 1, "las-1.0-pf1", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.1_0.las", 1, "las-1.1-pf0", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.1_1.las", 1, "las-1.1-pf1", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.2_0.las", 1, "las-1.2-pf0", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.2_1.las", 1, "las-1.2-pf1", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"pdal/permutations/1.2_2.las", 1, "las-1.2-pf2", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {255, 12, 234}, {255, 12, 234}},
    {"pdal/permutations/1.2_3.las", 1, "las-1.2-pf3", {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, {470692.44, 4602888.9, 16.0}, 0, 0, {255, 12, 234}, {255, 12, 234}},
    {"laspy/1_4_w_evlr.las", 1000, "las-1.4-pf6", {1694510.3869346841, 1816497.966263977, 5598.3596128149675}, {1694291.6363326558, 1816493.0662305846, 5597.089652537912}, {1694038.4456374517, 1816492.7062700584, 5592.7499174683535}, {1694539.677014474, 1816497.9762624602, 5599.069686751426}, 41, 36, {-1, -1, -1}, {-1, -1, -1}},
    {"laspy/file_with_both_wkt_and_geotiff_vlrs.las", 25408, "las-1.4-pf6", {2445180.75, 604324.04, 1354.22}, {2445180.74, 604301.55, 1365.01}, {2445180.0, 604300.0, 1352.7}, {2445239.99, 604339.98, 1403.96}, 42399, 42562, {-1, -1, -1}, {-1, -1, -1}},
    {"laspy/simple1_1.las", 1065, "las-1.1-pf1", {637012.24, 849028.31, 431.66}, {637342.85, 853240.3200000001, 423.92}, {635619.85, 848899.7000000001, 406.59000000000003}, {638982.55, 853535.43, 586.38}, 143, 116, {-1, -1, -1}, {-1, -1, -1}},
    {"laspy/simple1_3.las", 999, "las-1.3-pf4", {-234935.84100000001, 5800843.145, 265.094}, {-235433.76, 5800946.08, 273.729}, {-235434.519, 5800843.145, 265.094}, {-234935.84100000001, 5800946.249, 273.811}, 1, 79, {-1, -1, -1}, {-1, -1, -1}},
    {"laspy/simple1_4.las", 22600, "las-1.4-pf7", {1.0, 1.0, 100.0}, {226.00000000000003, 100.00000000000003, 185.0}, {1.0, 1.0, 44.0}, {226.00000000000003, 100.00000000000003, 254.0}, 0, 0, {100, 104, 105}, {185, 175, 166}},
    {"laspy/unregistered_extra_bytes.las", 4, "las-1.4-pf6", {1.0, 1.0, 1.0}, {4.0, 4.0, 4.0}, {1.0, 1.0, 1.0}, {4.0, 4.0, 4.0}, 0, 0, {-1, -1, -1}, {-1, -1, -1}},
    {"laspy/vegetation_1_3.las", 10683, "las-1.3-pf1", {-98449.688, -55970.553, -81458.594}, {-98447.745, -55974.739, -81456.955}, {-98451.205, -55975.417, -81460.091}, {-98447.447, -55969.405, -81455.203}, 3341, 8738, {-1, -1, -1}, {-1, -1, -1}},
};
// clang-format on

// Files whose header legitimately declares no points.
const char* const kEmpty[] = {"pdal/no-points.las"};

struct Broken {
    const char* file;
    ErrorCode code;
    const char* position; // must appear in the message
};

const Broken kBroken[] = {
    // Header claims 1,065 points, the file ends right after the header.
    {"pdal/permutations/1.2-no-points.las", ErrorCode::MalformedFile, "point record 1 of 1065 (byte 229)"},
    // Three VLRs declared, two fit before the point data.
    {"pdal/bad_vlr_count.las", ErrorCode::MalformedFile, "VLR 3 of 3 (byte 429)"},
    // A garbage VLR count and point data right after the header.
    {"pdal/garbage_nVariableLength.las", ErrorCode::MalformedFile, "VLR 1 of 1069128089 (byte 227)"},
    {"pdal/autzen_trim.laz", ErrorCode::UnsupportedFormat, ""},
    {"pdal/simple.laz", ErrorCode::UnsupportedFormat, ""},
    {"laspy/plane.laz", ErrorCode::UnsupportedFormat, ""},
};

void expectNear(const Eigen::Vector3d& got, const std::array<double, 3>& want, double tol, const std::string& what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[std::size_t(k)], tol) << what << " axis " << k;
}

void expectRgb(const Cloud& c, std::size_t i, const std::array<int, 3>& want, const std::string& what) {
    if (want[0] < 0) {
        EXPECT_FALSE(c.hasRgb()) << what;
        return;
    }
    ASSERT_TRUE(c.hasRgb()) << what;
    EXPECT_EQ((std::array<int, 3>{c.rgb[i][0], c.rgb[i][1], c.rgb[i][2]}), want) << what;
}

Scan readOk(const std::string& rel, LogCapture* log = nullptr) {
    LogCapture local;
    LogCapture& l = log ? *log : local;
    auto r = io::readLas(sharedData("las/" + rel), l.ctx());
    if (!r.ok()) {
        ADD_FAILURE() << rel << ": " << r.error().message;
        return {};
    }
    EXPECT_EQ(r->scans.size(), 1u) << rel;
    return r->scans.empty() ? Scan{} : std::move(r->scans.front());
}

} // namespace

// float positions relative to the rounded first point: at the 5 km extents of these files the
// float step is 0.5 mm, so 1 mm is the honest tolerance for absolute coordinates.
constexpr double kTolM = 1e-3;

TEST(LasRealFiles, EveryReadableFileMatchesTheIndependentDecode) {
    for (const Expected& e : kReadable) {
        SCOPED_TRACE(e.file);
        LogCapture log;
        auto r = io::readLas(sharedData(std::string("las/") + e.file), log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->format, e.format);
        ASSERT_EQ(r->scans.size(), 1u);
        const Scan& s = r->scans.front();
        EXPECT_EQ(s.name, fs::path(e.file).stem().string());
        EXPECT_EQ(s.sourceFile, sharedData(std::string("las/") + e.file));
        const Cloud& c = s.cloud;
        ASSERT_EQ(c.size(), e.count);
        ASSERT_TRUE(c.validate("test").ok());
        ASSERT_TRUE(c.hasIntensity());
        expectNear(c.pointD(0), e.first, kTolM, "first point");
        expectNear(c.pointD(c.size() - 1), e.last, kTolM, "last point");
        const Eigen::AlignedBox3d b = c.bounds();
        expectNear(b.min(), e.min, kTolM, "bounds min");
        expectNear(b.max(), e.max, kTolM, "bounds max");
        EXPECT_FLOAT_EQ(c.intensity.front(), float(e.firstIntensity) / 65535.0f);
        EXPECT_FLOAT_EQ(c.intensity.back(), float(e.lastIntensity) / 65535.0f);
        expectRgb(c, 0, e.firstRgb, "first rgb");
        expectRgb(c, c.size() - 1, e.lastRgb, "last rgb");
        // Positions stay small, whatever the georeferencing: the origin carries the magnitude.
        float maxAbs = 0;
        for (const auto& p : c.positions) maxAbs = std::max(maxAbs, p.cwiseAbs().maxCoeff());
        EXPECT_LT(maxAbs, 20000.0f);
        // Only simple1_3.las states header bounds that are not the points' (see below).
        if (std::string(e.file) != "laspy/simple1_3.las") {
            EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
        }
    }
}

TEST(LasRealFiles, HeaderBoundsAgreeWithTheDecodedPointsOrAWarningSaysSo) {
    // Read the stated bounds straight from the header bytes (offset 179, max/min pairs).
    for (const Expected& e : kReadable) {
        SCOPED_TRACE(e.file);
        const std::string bytes = readBytes(sharedData(std::string("las/") + e.file));
        LogCapture log;
        auto r = io::parseLasBytes(bytes, e.file, log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        const auto b = r->scans.front().cloud.bounds();
        bool agree = true;
        for (int k = 0; k < 3; ++k) {
            double hi, lo;
            std::memcpy(&hi, bytes.data() + 179 + 16 * k, 8);
            std::memcpy(&lo, bytes.data() + 187 + 16 * k, 8);
            agree = agree && std::abs(hi - b.max()[k]) < 0.02 && std::abs(lo - b.min()[k]) < 0.02;
        }
        EXPECT_EQ(agree, !log.any("stated bounds")) << (log.warnings.empty() ? "" : log.warnings.front());
    }
    // simple1_3.las stores its bounds unscaled (-235434519 for x = -235434.519).
    LogCapture log;
    (void)readOk("laspy/simple1_3.las", &log);
    ASSERT_TRUE(log.any("header: stated bounds x -235434519..-234935841")) << (log.warnings.empty() ? "none" : log.warnings.front());
}

TEST(LasRealFiles, AutzenTrimHas110000PointsWithColour) {
    const Scan s = readOk("pdal/autzen_trim.las");
    EXPECT_EQ(s.cloud.size(), 110000u);
    EXPECT_TRUE(s.cloud.hasRgb());
    // UTM-sized coordinates: the origin is the first point rounded to metres.
    EXPECT_EQ(s.cloud.origin, Eigen::Vector3d(637178, 849394, 411));
}

TEST(LasRealFiles, FilesWithTheSamePointsDecodeIdentically) {
    // extrabytes.las (1.4, 61-byte records with extra bytes), interesting.las (VLRs) and
    // simple1_1.las (1.1, PF1) carry simple.las's 1,065 points; 1_4_w_evlr.las (legacy count 0,
    // an EVLR) carries test1_4.las's.
    const std::pair<const char*, const char*> pairs[] = {{"pdal/simple.las", "pdal/extrabytes.las"},
                                                         {"pdal/simple.las", "pdal/interesting.las"},
                                                         {"pdal/simple.las", "laspy/simple1_1.las"},
                                                         {"pdal/test1_4.las", "laspy/1_4_w_evlr.las"}};
    for (const auto& [a, b] : pairs) {
        SCOPED_TRACE(b);
        const Scan sa = readOk(a), sb = readOk(b);
        ASSERT_EQ(sa.cloud.size(), sb.cloud.size());
        ASSERT_GT(sa.cloud.size(), 0u);
        EXPECT_EQ(sa.cloud.origin, sb.cloud.origin);
        EXPECT_EQ(sa.cloud.positions, sb.cloud.positions);
        EXPECT_EQ(sa.cloud.intensity, sb.cloud.intensity);
        if (sb.cloud.hasRgb()) {
            EXPECT_EQ(sa.cloud.rgb, sb.cloud.rgb);
        }
    }
}

TEST(LasRealFiles, SixteenBitColourIsScaledEightBitColourIsKept) {
    // simple1_4.las (PF7) stores colour as value * 256; simple.las stores 8-bit values.
    const Scan s14 = readOk("laspy/simple1_4.las");
    ASSERT_TRUE(s14.cloud.hasRgb());
    EXPECT_EQ(s14.cloud.rgb.front(), (Rgb8{100, 104, 105}));
    const Scan s = readOk("pdal/simple.las");
    EXPECT_EQ(s.cloud.rgb.front(), (Rgb8{68, 77, 88}));
}

TEST(LasRealFiles, EmptyFileGivesOneEmptyScan) {
    for (const char* f : kEmpty) {
        LogCapture log;
        auto r = io::readLas(sharedData(std::string("las/") + f), log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->format, "las-1.2-pf3");
        ASSERT_EQ(r->scans.size(), 1u);
        EXPECT_TRUE(r->scans.front().cloud.empty());
        EXPECT_TRUE(log.warnings.empty());
    }
}

TEST(LasRealFiles, BrokenAndCompressedFilesGiveClearErrors) {
    for (const Broken& b : kBroken) {
        SCOPED_TRACE(b.file);
        auto r = io::readLas(sharedData(std::string("las/") + b.file));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, b.code) << r.error().message;
        const std::string name = fs::path(b.file).filename().string();
        EXPECT_EQ(r.error().message.rfind("LAS reader: " + name + ": ", 0), 0u) << r.error().message;
        EXPECT_NE(r.error().message.find(b.position), std::string::npos) << r.error().message;
        if (b.code == ErrorCode::UnsupportedFormat) {
            EXPECT_NE(r.error().message.find("compressed LAS (LAZ) is not supported"), std::string::npos) << r.error().message;
        }
    }
}

TEST(LasRealFiles, LazIsRecognisedByItsFormatBitAndByItsVlrNotOnlyByName) {
    std::string bytes = readBytes(sharedData("las/pdal/simple.laz"));
    auto byBit = io::parseLasBytes(bytes, "renamed.las");
    ASSERT_FALSE(byBit.ok());
    EXPECT_EQ(byBit.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(byBit.error().message.find("0x83"), std::string::npos) << byBit.error().message;
    bytes[104] = char(3); // clear the compression bit: the laszip VLR still gives it away
    auto byVlr = io::parseLasBytes(bytes, "renamed.las");
    ASSERT_FALSE(byVlr.ok());
    EXPECT_EQ(byVlr.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(byVlr.error().message.find("laszip VLR"), std::string::npos) << byVlr.error().message;
}

TEST(LasRealFiles, EveryFileInTheFolderIsCovered) {
    std::set<std::string> known;
    for (const Expected& e : kReadable) known.insert(e.file);
    for (const char* f : kEmpty) known.insert(f);
    for (const Broken& b : kBroken) known.insert(b.file);
    std::size_t seen = 0;
    const fs::path root = sharedData("las");
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".las" && ext != ".laz") continue;
        ++seen;
        EXPECT_TRUE(known.count(fs::relative(entry.path(), root).generic_string())) << entry.path() << " has no expectation";
    }
    EXPECT_EQ(seen, known.size());
}

TEST(LasRealFiles, SpecialCases) {
    EXPECT_EQ(readOk("pdal/lots_of_vlr.las").cloud.size(), 1u); // behind 390 VLRs
    const Scan nan = readOk("pdal/gps-time-nan.las");           // a NaN GPS time is not our business
    ASSERT_EQ(nan.cloud.size(), 1u);
    EXPECT_EQ(nan.cloud.pointD(0), Eigen::Vector3d::Zero());
    // 1.4 with legacy count 0 and the 64-bit count 1,000.
    EXPECT_EQ(readOk("laspy/1_4_w_evlr.las").cloud.size(), 1000u);
    EXPECT_EQ(readOk("laspy/file_with_both_wkt_and_geotiff_vlrs.las").cloud.size(), 25408u);
    // 1.3 PF4: waveform fields in each record; the waveform data after the points is ignored.
    EXPECT_EQ(readOk("laspy/simple1_3.las").cloud.size(), 999u);
    // 1.4 PF6 with 4 unregistered extra bytes per record (34-byte stride).
    const Scan extra = readOk("laspy/unregistered_extra_bytes.las");
    ASSERT_EQ(extra.cloud.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(extra.cloud.pointD(i), Eigen::Vector3d::Constant(double(i + 1)));
}
