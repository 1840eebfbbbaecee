// PCD reader on synthetic files: every type, the three encodings agreeing, the organised grid,
// VIEWPOINT, header errors naming their line, and the LZF decoder on hand-built streams.
#include "test_io_common.h"
#include "test_io_pcd_common.h"

#include "core/io/pcd/Lzf.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

// The largest single allocation while tracking is on, to prove untrusted counts are refused
// before they size anything (with overcommit a 24 GB reserve would otherwise go unnoticed).
static std::atomic<bool> gTrackAllocations{false};
static std::atomic<std::size_t> gLargestAllocation{0};

void* operator new(std::size_t n) {
    if (gTrackAllocations.load(std::memory_order_relaxed) && n > gLargestAllocation.load(std::memory_order_relaxed))
        gLargestAllocation.store(n, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace scantag::testio {
namespace {

using io::parsePcdBytes;

const double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<SynthField> mixedFields() {
    return {{"x", 'F', 8, 1},       {"y", 'I', 4, 1},        {"z", 'U', 2, 1}, {"descriptor", 'F', 4, 3},
            {"intensity", 'U', 1, 1}, {"rgba", 'U', 4, 1}, {"label", 'I', 8, 1}};
}

std::vector<std::vector<double>> mixedValues(std::size_t n) {
    std::vector<std::vector<double>> v;
    for (std::size_t i = 0; i < n; ++i) {
        const double rgba = double((0xFFu << 24) | (std::uint32_t(i * 10 % 256) << 16) | (std::uint32_t(i * 3 % 256) << 8) | std::uint32_t(i % 256));
        v.push_back({0.25 * double(i) - 3.0, -double(i), double(1000 + i), 9.5, 8.5, 7.5, double(i % 200), rgba, -double(i)});
    }
    return v;
}

std::string asciiOf(const std::vector<SynthField>& fields, const std::vector<std::vector<double>>& values, std::size_t w, std::size_t h,
                    const std::string& sep = " ") {
    std::string out = pcdHeader(fields, w, h, "ascii");
    for (const auto& p : values) {
        for (std::size_t e = 0; e < p.size(); ++e) {
            if (e) out += sep;
            if (std::isnan(p[e])) out += "nan";
            else {
                std::ostringstream s;
                s.precision(17);
                s << p[e];
                out += s.str();
            }
        }
        out += "\n";
    }
    return out;
}

void expectMixed(const Cloud& c, std::size_t n) {
    ASSERT_EQ(c.size(), n);
    ASSERT_TRUE(c.hasIntensity());
    ASSERT_TRUE(c.hasRgb());
    EXPECT_FALSE(c.hasNormals());
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p = c.pointD(i);
        EXPECT_DOUBLE_EQ(p.x(), 0.25 * double(i) - 3.0) << i;
        EXPECT_DOUBLE_EQ(p.y(), -double(i)) << i;
        EXPECT_DOUBLE_EQ(p.z(), double(1000 + i)) << i;
        EXPECT_EQ(c.intensity[i], float(i % 200)) << i;
        EXPECT_EQ(c.rgb[i], (Rgb8{std::uint8_t(i * 10 % 256), std::uint8_t(i * 3 % 256), std::uint8_t(i % 256)})) << i;
    }
}

TEST(PcdSynthetic, AllTypesAllEncodingsAgree) {
    const auto fields = mixedFields();
    const auto values = mixedValues(50);
    auto bin = parsePcdBytes(pcdBinary(fields, values, 50, 1), "mixed.pcd");
    ASSERT_TRUE(bin.ok()) << bin.error().describe();
    EXPECT_EQ(bin->format, "pcd-binary");
    expectMixed(bin->scans[0].cloud, 50);

    auto comp = parsePcdBytes(pcdCompressed(fields, values, 50, 1), "mixed.pcd");
    ASSERT_TRUE(comp.ok()) << comp.error().describe();
    EXPECT_EQ(comp->format, "pcd-binary-compressed");
    expectMixed(comp->scans[0].cloud, 50);

    auto asc = parsePcdBytes(asciiOf(fields, values, 50, 1), "mixed.pcd");
    ASSERT_TRUE(asc.ok()) << asc.error().describe();
    EXPECT_EQ(asc->format, "pcd-ascii");
    expectMixed(asc->scans[0].cloud, 50);

    auto commas = parsePcdBytes(asciiOf(fields, values, 50, 1, ","), "mixed.pcd");
    ASSERT_TRUE(commas.ok()) << commas.error().describe();
    expectMixed(commas->scans[0].cloud, 50);
}

TEST(PcdSynthetic, OrganisedGridWithNanCells) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"normal_x", 'F', 4, 1},
                                         {"normal_y", 'F', 4, 1}, {"normal_z", 'F', 4, 1}};
    std::vector<std::vector<double>> v;
    const int rows = 3, cols = 4;
    for (int i = 0; i < rows * cols; ++i) {
        if (i % 5 == 1) v.push_back({kNan, kNan, kNan, kNan, kNan, kNan});
        else v.push_back({double(i), double(i) * 0.5, 1.0, 0, 0, 1});
    }
    for (const std::string& bytes : {pcdBinary(fields, v, cols, rows), pcdCompressed(fields, v, cols, rows), asciiOf(fields, v, cols, rows)}) {
        auto r = parsePcdBytes(bytes, "grid.pcd");
        ASSERT_TRUE(r.ok()) << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.grid.rows, rows);
        ASSERT_EQ(c.grid.cols, cols);
        EXPECT_EQ(c.size(), 9u); // cells 1, 6, 11 are NaN
        EXPECT_TRUE(c.hasNormals());
        for (int i = 0; i < rows * cols; ++i) {
            const int row = i / cols, col = i % cols;
            if (i % 5 == 1) {
                EXPECT_FALSE(c.grid.valid(row, col)) << i;
                continue;
            }
            ASSERT_TRUE(c.grid.valid(row, col)) << i;
            EXPECT_FLOAT_EQ(c.positions[std::size_t(c.grid.pointAt(row, col))].x(), float(i));
        }
    }
}

TEST(PcdSynthetic, UnorganisedNanPointsDroppedWithWarning) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
    const std::vector<std::vector<double>> v{{1, 2, 3}, {kNan, 0, 0}, {4, 5, 6}, {0, std::numeric_limits<double>::infinity(), 0}};
    LogCapture log;
    auto r = parsePcdBytes(pcdBinary(fields, v, 4, 1), "nan.pcd", log.ctx());
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->scans[0].cloud.size(), 2u);
    EXPECT_FALSE(r->scans[0].cloud.isOrganised());
    EXPECT_TRUE(log.any("2 of 4 points have a non-finite")) << (log.warnings.empty() ? "" : log.warnings[0]);
}

TEST(PcdSynthetic, ViewpointBecomesWorldFromScan) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
    // Unnormalised quaternion (2 * (cos 45deg, 0, 0, sin 45deg)): 90 degrees about z.
    const double c = 2 * std::cos(M_PI / 4), s = 2 * std::sin(M_PI / 4);
    const std::string vp = "1.5 -2 3 " + std::to_string(c) + " 0 0 " + std::to_string(s);
    auto r = parsePcdBytes(pcdBinary(fields, {{1, 0, 0}}, 1, 1, vp), "pose.pcd");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Scan& scan = r->scans[0];
    EXPECT_TRUE(scan.worldFromScan.translation().isApprox(Eigen::Vector3d(1.5, -2, 3)));
    const Eigen::Vector3d w = scan.worldFromScan * scan.cloud.pointD(0);
    EXPECT_NEAR(w.x(), 1.5, 1e-6);
    EXPECT_NEAR(w.y(), -1.0, 1e-6);
    EXPECT_NEAR(w.z(), 3.0, 1e-6);
}

TEST(PcdSynthetic, AsciiRgbAsBitsOrAsFloatText) {
    // PCL >= 1.8 writes the float rgb field's bits as an unsigned integer; older writers printed the float.
    const std::uint32_t bits = (10u << 16) | (20u << 8) | 30u;
    float asFloat;
    std::memcpy(&asFloat, &bits, 4);
    std::ostringstream f;
    f.precision(9);
    f << asFloat;
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"rgb", 'F', 4, 1}};
    for (const std::string& tok : {std::to_string(bits), f.str()}) {
        const std::string bytes = pcdHeader(fields, 1, 1, "ascii") + "1 2 3 " + tok + "\n";
        auto r = parsePcdBytes(bytes, "rgb.pcd");
        ASSERT_TRUE(r.ok()) << tok << ": " << r.error().describe();
        EXPECT_EQ(r->scans[0].cloud.rgb.at(0), (Rgb8{10, 20, 30})) << tok;
    }
}

// Colour as three fields (uchar each, as Open3D-era and hand-written files carry it, or 16-bit
// as LAS-derived ones), in every encoding; a packed rgba field wins over stray channels.
TEST(PcdSynthetic, SeparateColourChannels) {
    const std::size_t n = 40;
    std::vector<std::vector<double>> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back({double(i), 0.5 * double(i), 2.0, double(i * 6 % 256), double(255 - i), double(i * 11 % 256)});
    auto expectColours = [&](const Cloud& c, const char* what) {
        ASSERT_EQ(c.size(), n) << what;
        ASSERT_TRUE(c.hasRgb()) << what;
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_EQ(c.rgb[i], (Rgb8{std::uint8_t(i * 6 % 256), std::uint8_t(255 - i), std::uint8_t(i * 11 % 256)})) << what << " point " << i;
        expectPoint(c, 7, 7.0, 3.5, 2.0);
    };
    for (const char* names : {"rgb", "red"}) {
        const bool shortNames = std::string(names) == "rgb";
        const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1},
                                             {shortNames ? "r" : "Red", 'U', 1, 1}, {shortNames ? "g" : "Green", 'U', 1, 1},
                                             {shortNames ? "b" : "Blue", 'U', 1, 1}};
        for (const auto& [what, bytes] : {std::pair<const char*, std::string>{"binary", pcdBinary(fields, v, n, 1)},
                                          {"compressed", pcdCompressed(fields, v, n, 1)}, {"ascii", asciiOf(fields, v, n, 1)}}) {
            auto r = parsePcdBytes(bytes, "channels.pcd");
            ASSERT_TRUE(r.ok()) << what << ": " << r.error().describe();
            expectColours(r->scans[0].cloud, what);
        }
    }
    // 16-bit channels: 257 * c reads back as c.
    std::vector<std::vector<double>> wide = v;
    for (auto& p : wide)
        for (int k = 3; k < 6; ++k) p[std::size_t(k)] *= 257.0;
    const std::vector<SynthField> f16{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"r", 'U', 2, 1}, {"g", 'U', 2, 1}, {"b", 'U', 2, 1}};
    auto r16 = parsePcdBytes(pcdBinary(f16, wide, n, 1), "channels16.pcd");
    ASSERT_TRUE(r16.ok()) << r16.error().describe();
    expectColours(r16->scans[0].cloud, "16-bit");

    // Two of three channels are no colour.
    const std::vector<SynthField> two{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"r", 'U', 1, 1}, {"g", 'U', 1, 1}};
    std::vector<std::vector<double>> v2;
    for (const auto& p : v) v2.push_back({p[0], p[1], p[2], p[3], p[4]});
    auto r2 = parsePcdBytes(pcdBinary(two, v2, n, 1), "two.pcd");
    ASSERT_TRUE(r2.ok()) << r2.error().describe();
    EXPECT_FALSE(r2->scans[0].cloud.hasRgb());

    // Packed rgba beside channels: the packed field is the colour.
    const std::vector<SynthField> both{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"r", 'U', 1, 1},
                                       {"g", 'U', 1, 1}, {"b", 'U', 1, 1}, {"rgba", 'U', 4, 1}};
    std::vector<std::vector<double>> vb;
    for (const auto& p : v) vb.push_back({p[0], p[1], p[2], 1, 2, 3, double(0xFF102030u)});
    auto rb = parsePcdBytes(pcdBinary(both, vb, n, 1), "both.pcd");
    ASSERT_TRUE(rb.ok()) << rb.error().describe();
    EXPECT_EQ(rb->scans[0].cloud.rgb[5], (Rgb8{0x10, 0x20, 0x30}));
}

// A normal component without the other two is no normal: it used to be written into the absent
// normals array of a binary_compressed cloud (a crash found by the byte-flip test).
TEST(PcdSynthetic, ALoneNormalComponentIsSkippedInEveryEncoding) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}, {"normal_x", 'F', 4, 1}};
    std::vector<std::vector<double>> v;
    for (int i = 0; i < 20000; ++i) v.push_back({double(i), 1, 2, 0.5});
    for (const auto& [what, bytes] : {std::pair<const char*, std::string>{"binary", pcdBinary(fields, v, v.size(), 1)},
                                      {"compressed", pcdCompressed(fields, v, v.size(), 1)},
                                      {"ascii", asciiOf(fields, v, v.size(), 1)}}) {
        auto r = parsePcdBytes(bytes, "lone.pcd");
        ASSERT_TRUE(r.ok()) << what << ": " << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        EXPECT_EQ(c.size(), v.size()) << what;
        EXPECT_FALSE(c.hasNormals()) << what;
        expectPoint(c, 19999, 19999, 1, 2);
    }
}

// Enough points for several ASCII blocks and binary chunks, so both threads work: the points come
// out in file order, far coordinates keep their origin, and an error in a late block names its line.
TEST(PcdSynthetic, LargeFilesKeepFileOrderAndNameTheBadLine) {
    const std::vector<SynthField> fields{{"x", 'F', 8, 1}, {"y", 'F', 8, 1}, {"z", 'F', 4, 1}, {"intensity", 'F', 4, 1}, {"rgb", 'U', 4, 1}};
    const std::size_t n = 150000;
    std::vector<std::vector<double>> v;
    for (std::size_t i = 0; i < n; ++i)
        v.push_back({500000.0 + double(i) * 0.001, 4100000.0 - double(i % 977), double(i % 13), double(i % 100) / 100.0, double(i % 0xFFFFFF)});
    const std::string ascii = asciiOf(fields, v, n, 1);
    ASSERT_GT(ascii.size(), std::size_t(4) << 20);
    for (const auto& [what, bytes] : {std::pair<const char*, std::string>{"binary", pcdBinary(fields, v, n, 1)}, {"ascii", ascii},
                                      {"ascii with a trailing line", ascii + "junk after the last point\n"}}) {
        auto r = parsePcdBytes(bytes, "large.pcd");
        ASSERT_TRUE(r.ok()) << what << ": " << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.size(), n) << what;
        EXPECT_EQ(c.origin, Eigen::Vector3d(500000, 4100000, 0)) << what;
        for (std::size_t i = 0; i < n; i += 997) {
            const Eigen::Vector3d p = c.pointD(i);
            ASSERT_NEAR(p.x(), v[i][0], 2e-5) << what << " point " << i;
            ASSERT_NEAR(p.y(), v[i][1], 1e-4) << what << " point " << i;
            ASSERT_EQ(p.z(), v[i][2]) << what << " point " << i;
            ASSERT_NEAR(c.intensity[i], v[i][3], 1e-6) << what << " point " << i;
            const auto bits = std::uint32_t(v[i][4]);
            ASSERT_EQ(c.rgb[i], (Rgb8{std::uint8_t(bits >> 16), std::uint8_t(bits >> 8), std::uint8_t(bits)})) << what << " point " << i;
        }
    }
    // Point 120000 is on line 12 + 120000 (11 header lines).
    const std::size_t lineStart = [&] {
        std::size_t at = ascii.find("DATA ascii\n") + 11;
        for (std::size_t i = 0; i < 120000; ++i) at = ascii.find('\n', at) + 1;
        return at;
    }();
    std::string bad = ascii;
    bad.replace(lineStart, 1, "q");
    auto r = parsePcdBytes(bad, "bad.pcd");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("line 120012"), std::string::npos) << r.error().describe();
    EXPECT_NE(r.error().message.find("is not a number"), std::string::npos) << r.error().describe();
    auto shortFile = parsePcdBytes(ascii.substr(0, lineStart), "short.pcd");
    ASSERT_FALSE(shortFile.ok());
    EXPECT_NE(shortFile.error().message.find("file ends after 120000 of the 150000 points"), std::string::npos) << shortFile.error().describe();
}

TEST(PcdSynthetic, Version06HeaderWithoutCountViewpointPoints) {
    const std::string bytes = "VERSION .6\r\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE F F F\r\nWIDTH 2\r\nHEIGHT 1\r\nDATA ascii\r\n0 1 2\r\n3 4 5\r\n";
    auto r = parsePcdBytes(bytes, "old.pcd");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans[0].cloud.size(), 2u);
    EXPECT_FLOAT_EQ(r->scans[0].cloud.positions[1].z(), 5.0f);
}

struct HeaderCase {
    std::string text;
    ErrorCode code;
    std::string needle;
};

TEST(PcdSynthetic, HeaderErrorsNameTheLine) {
    const std::string ok3 = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
    const std::vector<HeaderCase> cases{
        {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 3: SIZE has 2 entries"},
        {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F D\nWIDTH 1\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 4: TYPE entry 'D'"},
        {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 3: SIZE entry '3'"},
        {"FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA binary\n12345678901", ErrorCode::UnsupportedFormat, "line 3: field 'z' is a 2-byte float"},
        {ok3 + "WIDTH 2\nPOINTS 3\nDATA ascii\n", ErrorCode::MalformedFile, "line 5: POINTS 3 differs"},
        {ok3 + "WIDTH 1\nBOGUS 1\nDATA ascii\n", ErrorCode::MalformedFile, "line 5: 'BOGUS' is not a PCD header keyword"},
        {ok3 + "WIDTH 1\n", ErrorCode::MalformedFile, "before the header's DATA line"},
        {ok3 + "WIDTH 1\nDATA zip\n", ErrorCode::MalformedFile, "line 5: DATA 'zip'"},
        {"FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n", ErrorCode::MalformedFile, "line 1: FIELDS has no usable 'z'"},
        {ok3 + "WIDTH 1\nVIEWPOINT 0 0 0 0 0 0 0\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 5: VIEWPOINT quaternion is zero"},
        {ok3 + "WIDTH 1\nVIEWPOINT 0 0 0 1 0 0\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 5: VIEWPOINT takes 7 numbers"},
        {ok3 + "WIDTH -4\nDATA ascii\n", ErrorCode::MalformedFile, "line 4: WIDTH '-4'"},
        {"SIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "line 4: header has no FIELDS"},
        {ok3 + "WIDTH 2\nDATA ascii\n1 2 3\n", ErrorCode::MalformedFile, "cannot fit"},
        {ok3 + "WIDTH 2\nDATA ascii\n1 2 3\n4 5 6 7 8 9 10\n", ErrorCode::MalformedFile, "line 7: expected 3 numbers"},
        {ok3 + "WIDTH 2\nDATA ascii\n1 2 3\n4 five 6 7 8 9 10 11 12\n", ErrorCode::MalformedFile, "line 7: 'five' is not a number"},
        {ok3 + "WIDTH 2\nDATA binary\n" + std::string(20, '\0'), ErrorCode::MalformedFile, "byte 55: DATA binary needs 2 records of 12 bytes"},
        {"", ErrorCode::MalformedFile, "file is empty"},
    };
    for (const auto& k : cases) {
        auto r = parsePcdBytes(k.text, "h.pcd");
        ASSERT_FALSE(r.ok()) << k.text;
        EXPECT_EQ(r.error().code, k.code) << r.error().message;
        EXPECT_NE(r.error().message.find("PCD reader: h.pcd: "), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find(k.needle), std::string::npos) << "want '" << k.needle << "' in: " << r.error().message;
    }
}

TEST(PcdSynthetic, AbsurdCountsRefusedBeforeAllocating) {
    const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
    const auto start = std::chrono::steady_clock::now();
    gLargestAllocation = 0;
    gTrackAllocations = true;
    for (const std::string& enc : {"binary", "ascii", "binary_compressed"}) {
        auto r = parsePcdBytes(head + "WIDTH 2000000000\nHEIGHT 1\nDATA " + enc + "\n" + std::string(64, '\1'), "huge.pcd");
        ASSERT_FALSE(r.ok()) << enc;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile) << r.error().message;
    }
    auto over = parsePcdBytes(head + "WIDTH 100000\nHEIGHT 100000\nDATA binary\n", "huge.pcd");
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.error().message.find("more than 2^31-1 points"), std::string::npos) << over.error().message;
    // A compressed block whose raw size matches POINTS but could never come out of 16 bytes of LZF.
    std::string comp = head + "WIDTH 10000000\nDATA binary_compressed\n";
    const std::uint32_t sizes[2] = {16, 120000000};
    comp.append(reinterpret_cast<const char*>(sizes), 8).append(16, '\0');
    auto c = parsePcdBytes(comp, "huge.pcd");
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("impossible for 16 bytes"), std::string::npos) << c.error().message;
    gTrackAllocations = false;
    EXPECT_LT(gLargestAllocation.load(), std::size_t(1) << 20) << "an untrusted count sized an allocation";
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(PcdSynthetic, CancelledBeforeStart) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
    std::vector<std::vector<double>> v(100000, std::vector<double>{1, 2, 3});
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    for (const std::string& bytes : {pcdBinary(fields, v, v.size(), 1), asciiOf(fields, v, v.size(), 1)}) {
        auto r = parsePcdBytes(bytes, "c.pcd", ctx);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::Cancelled) << r.error().describe();
    }
}

TEST(PcdSynthetic, ProgressReachesOne) {
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
    std::vector<std::vector<double>> v(200000, std::vector<double>{1, 2, 3});
    std::vector<double> seen;
    TaskContext ctx;
    ctx.progress = [&](double f) { seen.push_back(f); };
    auto r = parsePcdBytes(pcdCompressed(fields, v, v.size(), 1), "p.pcd", ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_GE(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), 1.0);
}

TEST(Lzf, LiteralsAndOverlappingBackReference) {
    // "abc" literal, then a back-reference of length 9 at distance 3 (overlapping): "abcabcabcabc".
    const std::uint8_t in[] = {2, 'a', 'b', 'c', std::uint8_t((7 - 0) << 5 | 0), 0, 2};
    // ctrl >> 5 == 7 takes an extra length byte: length 7 + 0 + 2 = 9; distance (0 << 8) + 2 + 1 = 3.
    std::uint8_t out[12];
    std::string problem;
    std::size_t at = 0;
    ASSERT_EQ(io::pcd::lzfDecompress(in, sizeof in, out, sizeof out, problem, at), 12) << problem;
    EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 12), "abcabcabcabc");
}

TEST(Lzf, CorruptStreamsAreErrorsNotOverruns) {
    std::uint8_t out[8];
    std::string problem;
    std::size_t at = 0;
    const std::uint8_t tooLongLiteral[] = {5, 'a', 'b'};
    EXPECT_EQ(io::pcd::lzfDecompress(tooLongLiteral, sizeof tooLongLiteral, out, sizeof out, problem, at), -1);
    EXPECT_NE(problem.find("literal run"), std::string::npos);
    const std::uint8_t refBeforeStart[] = {0, 'a', 0x20, 5};
    EXPECT_EQ(io::pcd::lzfDecompress(refBeforeStart, sizeof refBeforeStart, out, sizeof out, problem, at), -1);
    EXPECT_EQ(at, 2u);
    const std::uint8_t overflow[] = {0, 'a', 0xE0, 200, 0};
    EXPECT_EQ(io::pcd::lzfDecompress(overflow, sizeof overflow, out, sizeof out, problem, at), -1);
    EXPECT_NE(problem.find("larger than the declared size"), std::string::npos);
    const std::uint8_t cut[] = {0, 'a', 0xE0};
    EXPECT_EQ(io::pcd::lzfDecompress(cut, sizeof cut, out, sizeof out, problem, at), -1);
}

} // namespace
} // namespace scantag::testio
