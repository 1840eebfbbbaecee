// The LAS reader on synthetic files with known truth: every point format in every version that
// defines it, strides with extra bytes, colour depth, precision far from the origin, the 1.4
// count rules, each header check, warnings, progress and cancellation.
#include "test_io_las_common.h"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <stop_token>

using namespace scantag;
using namespace scantag::testio;
using namespace scantag::testlas;

namespace {

Result<io::ReadOutcome> parse(const LasSpec& spec, const std::string& name = "synthetic.las", const TaskContext& ctx = {}) {
    return io::parseLasBytes(makeLas(spec), name, ctx);
}

void expectError(const Result<io::ReadOutcome>& r, ErrorCode code, const std::string& needle) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, code) << r.error().message;
    EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
    EXPECT_EQ(r.error().message.rfind("LAS reader: ", 0), 0u) << r.error().message;
}

int firstMinorFor(int format) { return format <= 1 ? 0 : format <= 3 ? 2 : format <= 5 ? 3 : 4; }

} // namespace

TEST(LasSynthetic, EveryPointFormatInEveryVersionDecodesExactly) {
    for (int format = 0; format <= 10; ++format)
        for (int minor = firstMinorFor(format); minor <= 4; ++minor)
            for (int extra : {0, 5}) {
                SCOPED_TRACE("1." + std::to_string(minor) + " pf" + std::to_string(format) + " extra " + std::to_string(extra));
                LasSpec spec;
                spec.minor = minor;
                spec.format = format;
                spec.extraBytes = extra;
                spec.vlrs = 2;
                spec.scale[0] = 0.001, spec.scale[1] = 0.002, spec.scale[2] = 0.0005;
                spec.offset[0] = 10, spec.offset[1] = -20, spec.offset[2] = 5;
                spec.points = rampPoints(50);
                auto r = parse(spec);
                ASSERT_TRUE(r.ok()) << r.error().message;
                EXPECT_EQ(r->format, "las-1." + std::to_string(minor) + "-pf" + std::to_string(format));
                const Cloud& c = r->scans.front().cloud;
                ASSERT_EQ(c.size(), 50u);
                EXPECT_EQ(c.hasRgb(), colourOffset(format) >= 0);
                for (std::size_t i = 0; i < c.size(); ++i) {
                    const RawPoint& p = spec.points[i];
                    const Eigen::Vector3d want(p.x * 0.001 + 10, p.y * 0.002 - 20, p.z * 0.0005 + 5);
                    EXPECT_LT((c.pointD(i) - want).norm(), 1e-5) << "point " << i;
                    EXPECT_FLOAT_EQ(c.intensity[i], float(p.intensity) / 65535.0f) << "point " << i;
                    if (c.hasRgb()) {
                        EXPECT_EQ(c.rgb[i], (Rgb8{std::uint8_t(p.r), std::uint8_t(p.g), std::uint8_t(p.b)})) << "point " << i;
                    }
                }
            }
}

TEST(LasSynthetic, SixteenBitColourTakesTheHighByte) {
    LasSpec spec;
    spec.points = rampPoints(3);
    spec.points[0].r = 65535, spec.points[0].g = 256, spec.points[0].b = 255;
    spec.points[1].r = 0x1234, spec.points[1].g = 0x00FF, spec.points[1].b = 0x8000;
    auto r = parse(spec);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Cloud& c = r->scans.front().cloud;
    EXPECT_EQ(c.rgb[0], (Rgb8{255, 1, 0}));
    EXPECT_EQ(c.rgb[1], (Rgb8{0x12, 0x00, 0x80}));
}

TEST(LasSynthetic, UtmCoordinatesKeepSubMillimetrePrecision) {
    LasSpec spec;
    spec.scale[0] = spec.scale[1] = spec.scale[2] = 0.001;
    spec.offset[0] = 500000, spec.offset[1] = 5400000, spec.offset[2] = 0;
    for (int i = 0; i < 1000; ++i)
        spec.points.push_back({i * 3001 + 1, -i * 1777 + 3, i * 13 + 250000, 0, 0, 0, 0}); // spread over 3 km
    auto r = parse(spec);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Cloud& c = r->scans.front().cloud;
    EXPECT_GT(c.origin.norm(), 1e6);
    for (std::size_t i = 0; i < c.size(); ++i) {
        const RawPoint& p = spec.points[i];
        const Eigen::Vector3d want(p.x * 0.001 + 500000, p.y * 0.001 + 5400000, p.z * 0.001);
        ASSERT_LT((c.pointD(i) - want).cwiseAbs().maxCoeff(), 2e-4) << "point " << i;
    }
}

TEST(LasSynthetic, NegativeScaleFlipsAxisAndBoundsStillAgree) {
    LasSpec spec;
    spec.scale[0] = -0.01;
    spec.points = rampPoints(20);
    LogCapture log;
    auto r = parse(spec, "neg.las", log.ctx());
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_NEAR(r->scans.front().cloud.pointD(5).x(), spec.points[5].x * -0.01, 1e-6);
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
}

TEST(LasSynthetic, Las14CountRules) {
    LasSpec spec;
    spec.minor = 4;
    spec.format = 6;
    spec.points = rampPoints(7);
    {
        LogCapture log; // legacy 0 (required for PF6+), 64-bit 7
        auto r = parse(spec, "a.las", log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->scans.front().cloud.size(), 7u);
        EXPECT_TRUE(log.warnings.empty());
    }
    {
        LogCapture log; // a writer that filled only the legacy count
        spec.legacyCount = 7;
        spec.wideCount = 0;
        auto r = parse(spec, "b.las", log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->scans.front().cloud.size(), 7u);
        EXPECT_TRUE(log.any("b.las: header: the 64-bit point count is 0 but the legacy count is 7"));
    }
    {
        LogCapture log; // disagreeing counts: the 64-bit one rules
        spec.legacyCount = 3;
        spec.wideCount = 7;
        auto r = parse(spec, "c.las", log.ctx());
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->scans.front().cloud.size(), 7u);
        EXPECT_TRUE(log.any("legacy point count 3 differs from the 64-bit count 7"));
    }
    {
        spec.legacyCount = 0; // 64-bit count beyond the data, although the legacy count is 0
        spec.wideCount = 8;
        expectError(parse(spec), ErrorCode::MalformedFile, "point record 8 of 8");
    }
}

TEST(LasSynthetic, EvlrsAreSkippedAndCheckedWithWarnings) {
    LasSpec spec;
    spec.minor = 4;
    spec.format = 7;
    spec.evlr = true;
    spec.points = rampPoints(9);
    LogCapture log;
    std::string bytes = makeLas(spec);
    auto ok = io::parseLasBytes(bytes, "evlr.las", log.ctx());
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->scans.front().cloud.size(), 9u);
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
    // The EVLR cut short: the points are intact, so a warning, not an error.
    LogCapture cut;
    auto shortR = io::parseLasBytes(bytes.substr(0, bytes.size() - 5), "evlr.las", cut.ctx());
    ASSERT_TRUE(shortR.ok()) << shortR.error().message;
    EXPECT_EQ(shortR->scans.front().cloud.size(), 9u);
    EXPECT_TRUE(cut.any("evlr.las: EVLR 1 of 1 (byte")) << (cut.warnings.empty() ? "none" : cut.warnings.front());
    // An EVLR start inside the point data.
    put<std::uint64_t>(bytes, 235, 400);
    LogCapture inside;
    ASSERT_TRUE(io::parseLasBytes(bytes, "evlr.las", inside.ctx()).ok());
    EXPECT_TRUE(inside.any("inside the point data"));
}

TEST(LasSynthetic, WrongHeaderBoundsWarnButAreNotUsed) {
    LasSpec spec;
    spec.points = rampPoints(30);
    spec.wrongBounds = true;
    LogCapture log;
    auto r = parse(spec, "bounds.las", log.ctx());
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("bounds.las: header: stated bounds"), std::string::npos) << log.warnings[0];
    spec.wrongBounds = false;
    auto truth = parse(spec);
    ASSERT_TRUE(truth.ok());
    EXPECT_EQ(r->scans.front().cloud.positions, truth->scans.front().cloud.positions);
}

TEST(LasSynthetic, TruncatedPointDataNamesTheFirstMissingRecord) {
    LasSpec spec;
    spec.format = 1;
    spec.points = rampPoints(10);
    const std::string full = makeLas(spec);
    // Cut in the middle of record 10 (28-byte records).
    auto r = io::parseLasBytes(full.substr(0, full.size() - 14), "cut.las");
    expectError(r, ErrorCode::MalformedFile, "cut.las: point record 10 of 10 (byte ");
    EXPECT_NE(r.error().message.find("only 9 are present"), std::string::npos) << r.error().message;
}

TEST(LasSynthetic, AbsurdCountIsRefusedBeforeAllocating) {
    LasSpec spec;
    spec.points = rampPoints(2);
    spec.legacyCount = 0xFFFFFFFFu;
    const auto t0 = std::chrono::steady_clock::now();
    expectError(parse(spec, "huge.las"), ErrorCode::MalformedFile, "point record 3 of 4294967295");
    spec.minor = 4;
    spec.format = 6;
    spec.legacyCount = 0;
    spec.wideCount = ~std::uint64_t(0);
    expectError(parse(spec, "huge14.las"), ErrorCode::MalformedFile, "point record 3 of 18446744073709551615");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST(LasSynthetic, HeaderChecks) {
    LasSpec spec;
    spec.points = rampPoints(4);
    spec.vlrs = 1;
    const std::string good = makeLas(spec);
    auto mutate = [&](std::size_t at, auto value) {
        std::string b = good;
        put(b, at, value);
        return io::parseLasBytes(b, "h.las");
    };
    expectError(io::parseLasBytes("LASX" + good.substr(4), "h.las"), ErrorCode::MalformedFile, "h.las: not a LAS file");
    expectError(io::parseLasBytes(good.substr(0, 100), "h.las"), ErrorCode::MalformedFile, "header: the file ends at byte 100");
    expectError(mutate(24, std::uint8_t(2)), ErrorCode::UnsupportedFormat, "LAS version 2.2 is not supported");
    expectError(mutate(25, std::uint8_t(5)), ErrorCode::UnsupportedFormat, "LAS version 1.5 is not supported");
    expectError(mutate(104, std::uint8_t(11)), ErrorCode::UnsupportedFormat, "point format 11 is not defined");
    expectError(mutate(104, std::uint8_t(0x43)), ErrorCode::UnsupportedFormat, "compressed LAS (LAZ) is not supported");
    expectError(mutate(94, std::uint16_t(200)), ErrorCode::MalformedFile, "header size 200 is smaller than the 227 bytes");
    expectError(mutate(25, std::uint8_t(4)), ErrorCode::MalformedFile, "header size 227 is smaller than the 375 bytes of a LAS 1.4");
    expectError(mutate(94, std::uint16_t(60000)), ErrorCode::MalformedFile, "header size 60000 is larger than the file");
    expectError(mutate(105, std::uint16_t(33)), ErrorCode::MalformedFile, "point record length 33 is shorter than the 34 bytes");
    expectError(mutate(96, std::uint32_t(100)), ErrorCode::MalformedFile, "point data offset 100 is inside the header (227 bytes)");
    expectError(mutate(96, std::uint32_t(1u << 30)), ErrorCode::MalformedFile, "point data offset 1073741824 is past the end");
    expectError(mutate(131, 0.0), ErrorCode::MalformedFile, "header: x scale factor 0");
    expectError(mutate(147, std::nan("")), ErrorCode::MalformedFile, "header: z scale factor");
    expectError(mutate(163, 1.0 / 0.0), ErrorCode::MalformedFile, "header: y offset is not a finite number");
    expectError(mutate(139, 1e38), ErrorCode::MalformedFile, "beyond the range a point cloud can hold");
    expectError(mutate(100, std::uint32_t(2)), ErrorCode::MalformedFile, "VLR 2 of 2 (byte 291)");
    expectError(mutate(227 + 20, std::uint16_t(500)), ErrorCode::MalformedFile, "VLR 1 of 1 (byte 227): its 500 bytes of data run past");
    // The LAZ name alone is enough: we must not misread compressed records as plain ones.
    expectError(io::parseLasBytes(good, "h.LAZ"), ErrorCode::UnsupportedFormat, "h.LAZ: compressed LAS (LAZ) is not supported");
    ASSERT_TRUE(io::parseLasBytes(good, "h.las").ok());
}

TEST(LasSynthetic, LooksLikeLas) {
    EXPECT_TRUE(io::looksLikeLas("LASF"));
    EXPECT_TRUE(io::looksLikeLas(makeLas({})));
    EXPECT_FALSE(io::looksLikeLas("LAS"));
    EXPECT_FALSE(io::looksLikeLas("ply\nformat"));
    EXPECT_FALSE(io::looksLikeLas(""));
}

TEST(LasSynthetic, FileSystemErrors) {
    auto missing = io::readLas(tmpPath("does-not-exist.las"));
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_NE(missing.error().message.find("LAS reader: does-not-exist.las"), std::string::npos);
    auto dir = io::readLas(tmpPath("."));
    ASSERT_FALSE(dir.ok());
    EXPECT_EQ(dir.error().code, ErrorCode::IoError);
    // And a real file on disk reads like the same bytes in memory.
    LasSpec spec;
    spec.points = rampPoints(11);
    const auto file = tmpPath("disk.las");
    writeBytes(file, makeLas(spec));
    auto r = io::readLas(file);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->scans.front().name, "disk");
    EXPECT_EQ(r->scans.front().sourceFile, file);
    EXPECT_EQ(r->scans.front().cloud.size(), 11u);
}

TEST(LasSynthetic, ProgressIsMonotonicAndCancelStopsTheRead) {
    LasSpec spec;
    spec.format = 0;
    spec.points = rampPoints(300000);
    const std::string bytes = makeLas(spec);
    std::vector<double> seen;
    TaskContext ctx;
    ctx.progress = [&](double f) { seen.push_back(f); };
    ASSERT_TRUE(io::parseLasBytes(bytes, "p.las", ctx).ok());
    ASSERT_GE(seen.size(), 5u); // 0, four block starts, 1
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), 1.0);

    std::stop_source stop;
    TaskContext cancel{stop.get_token(), {}, {}};
    cancel.progress = [&](double f) {
        if (f > 0) stop.request_stop(); // cancel once the first block is done
    };
    auto r = io::parseLasBytes(bytes, "p.las", cancel);
    expectError(r, ErrorCode::Cancelled, "p.las: point record 131073 of 300000: cancelled");
}

