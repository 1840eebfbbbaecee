// DATA binary_compressed decoded in windows straight into the cloud (PcdReader's decodePlanes and
// Lzf's lzfDecodeStream): files large enough for many windows, with real back-references (a small
// LZF compressor below), planes whose values straddle window ends, NaN points and an organised
// grid, all checked against the same points read from DATA binary.
#include "test_io_pcd_common.h"

#include "core/io/pcd/Lzf.h"

#include <cmath>
#include <limits>
#include <stop_token>

namespace scantag::testio {
namespace {

// Greedy LZF compressor (liblzf's stream format, hash of 3-byte prefixes): enough to produce long,
// overlapping and window-crossing back-references for the decoder to undo.
std::string lzfCompress(const std::string& in) {
    std::string out, lit;
    std::vector<std::int64_t> last(1 << 16, -1);
    auto flushLiterals = [&] {
        for (std::size_t k = 0; k < lit.size(); k += 32) {
            const std::size_t n = std::min<std::size_t>(32, lit.size() - k);
            out.push_back(char(n - 1));
            out.append(lit, k, n);
        }
        lit.clear();
    };
    std::size_t i = 0;
    while (i < in.size()) {
        if (i + 3 <= in.size()) {
            const unsigned h = (unsigned(std::uint8_t(in[i])) * 2654435761u ^ unsigned(std::uint8_t(in[i + 1])) << 8 ^
                                unsigned(std::uint8_t(in[i + 2]))) & 0xffffu;
            const std::int64_t ref = last[h];
            last[h] = std::int64_t(i);
            if (ref >= 0 && i - std::size_t(ref) <= 8192 && in.compare(std::size_t(ref), 3, in, i, 3) == 0) {
                std::size_t len = 3;
                while (i + len < in.size() && len < 264 && in[std::size_t(ref) + len] == in[i + len]) ++len;
                flushLiterals();
                const std::size_t dist = i - std::size_t(ref) - 1, l = len - 2;
                if (l < 7) {
                    out.push_back(char(l << 5 | dist >> 8));
                } else {
                    out.push_back(char(7 << 5 | dist >> 8));
                    out.push_back(char(l - 7));
                }
                out.push_back(char(dist & 255));
                i += len;
                continue;
            }
        }
        lit.push_back(in[i++]);
    }
    flushLiterals();
    return out;
}

std::string pcdCompressedLzf(const std::vector<SynthField>& fields, const std::vector<std::vector<double>>& values, std::size_t width,
                             std::size_t height) {
    return pcdCompressed(fields, values, width, height, lzfCompress);
}

// A 1-byte field first, so every later plane starts at an odd offset and its values straddle the
// decoder's window ends; y in double at UTM-like magnitude, so the per-axis origin must keep it.
const std::vector<SynthField> kFields{{"label", 'U', 1, 1}, {"x", 'F', 4, 1},        {"y", 'F', 8, 1},
                                      {"z", 'F', 4, 1},     {"intensity", 'U', 2, 1}, {"rgb", 'U', 4, 1},
                                      {"normal_x", 'F', 4, 1}, {"normal_y", 'F', 4, 1}, {"normal_z", 'F', 4, 1},
                                      {"curv", 'F', 4, 3}};

std::vector<std::vector<double>> makePoints(std::size_t n, bool withNan) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::vector<double>> pts(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i);
        double x = 0.001 * double(i % 5000), y = 4.2e6 + 0.25 * std::floor(t / 5000), z = 1.5 + 0.0001 * double(i % 777);
        if (withNan && i % 97 == 5) x = nan;
        if (withNan && i % 101 == 7) z = nan;
        const double rgb = double((i * 2654435761u) & 0xffffffu);
        pts[i] = {double(i % 7), x, y, z, double(i % 2048), rgb, 0, 0, 1, 0.5, 0.25, double(i % 3)};
    }
    return pts;
}

void expectSameClouds(const Cloud& a, const Cloud& b) {
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.hasIntensity(), b.hasIntensity());
    ASSERT_EQ(a.hasRgb(), b.hasRgb());
    ASSERT_EQ(a.hasNormals(), b.hasNormals());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < a.size() && bad < 5; ++i) {
        const Eigen::Vector3d d = a.pointD(i) - b.pointD(i);
        if (d.cwiseAbs().maxCoeff() > 1e-6 || a.intensity[i] != b.intensity[i] || a.rgb[i] != b.rgb[i] || a.normals[i] != b.normals[i]) {
            ADD_FAILURE() << "point " << i << " differs";
            ++bad;
        }
    }
    EXPECT_EQ(a.grid.rows, b.grid.rows);
    EXPECT_EQ(a.grid.cellToPoint, b.grid.cellToPoint);
}

TEST(LzfStream, RoundTripsThroughManyWindows) {
    std::string raw;
    for (std::size_t i = 0; i < 3'000'000; ++i) raw.push_back(char((i / 7) % 13 == 0 ? i * 31 % 251 : (i % 300) / 3));
    const std::string packed = lzfCompress(raw);
    ASSERT_LT(packed.size(), raw.size() / 2) << "the compressor should find back-references";
    std::vector<std::uint8_t> out(raw.size());
    std::string problem;
    std::size_t at = 0;
    ASSERT_EQ(io::pcd::lzfDecompress(reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size(), out.data(), out.size(), problem, at),
              std::ptrdiff_t(raw.size()))
        << problem;
    EXPECT_TRUE(std::equal(out.begin(), out.end(), reinterpret_cast<const std::uint8_t*>(raw.data())));
}

TEST(LzfStream, ConsumerSeesConsecutivePiecesAndCanStop) {
    std::string raw(2'000'000, 'a');
    for (std::size_t i = 0; i < raw.size(); i += 1000) raw[i] = char('b' + i % 20);
    const std::string packed = lzfCompress(raw);
    std::size_t next = 0, calls = 0;
    std::string problem;
    std::size_t at = 0;
    // Uses all but 3 bytes of each piece: the rest must come back at the start of the next one.
    const io::pcd::LzfChunkFn take = [&](const std::uint8_t* d, std::size_t offset, std::size_t len) -> std::ptrdiff_t {
        EXPECT_EQ(offset, next);
        EXPECT_EQ(std::memcmp(d, raw.data() + offset, len), 0);
        ++calls;
        const std::size_t used = offset + len == raw.size() ? len : len - std::min<std::size_t>(3, len);
        next += used;
        return std::ptrdiff_t(used);
    };
    const auto* in = reinterpret_cast<const std::uint8_t*>(packed.data());
    EXPECT_EQ(io::pcd::lzfDecodeStream(in, packed.size(), raw.size(), take, problem, at), std::ptrdiff_t(raw.size())) << problem;
    EXPECT_EQ(next, raw.size());
    EXPECT_GT(calls, 4u);
    const io::pcd::LzfChunkFn stop = [](const std::uint8_t*, std::size_t, std::size_t) -> std::ptrdiff_t { return -1; };
    EXPECT_EQ(io::pcd::lzfDecodeStream(in, packed.size(), raw.size(), stop, problem, at), io::pcd::kLzfStopped);
}

TEST(PcdWindowed, CompressedMatchesBinaryAcrossManyWindows) {
    const std::size_t n = 150'001;
    const auto pts = makePoints(n, true);
    const std::string bin = pcdBinary(kFields, pts, n, 1);
    const std::string lzf = pcdCompressedLzf(kFields, pts, n, 1);
    const std::string lit = pcdCompressed(kFields, pts, n, 1);
    LogCapture lb, lc;
    auto a = io::parsePcdBytes(bin, "w.pcd", lb.ctx());
    auto b = io::parsePcdBytes(lzf, "w.pcd", lc.ctx());
    auto c = io::parsePcdBytes(lit, "w.pcd");
    ASSERT_TRUE(a.ok()) << a.error().describe();
    ASSERT_TRUE(b.ok()) << b.error().describe();
    ASSERT_TRUE(c.ok()) << c.error().describe();
    EXPECT_LT(lzf.size(), lit.size() / 2);
    const Cloud& ca = a->scans[0].cloud;
    std::size_t expected = 0;
    for (const auto& p : pts) expected += std::isfinite(p[1]) && std::isfinite(p[3]) ? 1 : 0;
    EXPECT_EQ(ca.size(), expected);
    expectSameClouds(ca, b->scans[0].cloud);
    expectSameClouds(ca, c->scans[0].cloud);
    // Colour unpacked from the packed bits; y kept to the double's centimetres at 4.2e6 m.
    EXPECT_NEAR(b->scans[0].cloud.pointD(ca.size() - 1).y(), pts.back()[2], 1e-6);
    EXPECT_TRUE(lc.any("were dropped")) << "the non-finite points are counted in a warning";
}

TEST(PcdWindowed, OrganisedGridCellsPointAtTheirPoints) {
    const std::size_t w = 641, h = 480;
    const auto pts = makePoints(w * h, true);
    auto a = io::parsePcdBytes(pcdBinary(kFields, pts, w, h), "g.pcd");
    auto b = io::parsePcdBytes(pcdCompressedLzf(kFields, pts, w, h), "g.pcd");
    ASSERT_TRUE(a.ok()) << a.error().describe();
    ASSERT_TRUE(b.ok()) << b.error().describe();
    const Cloud& cb = b->scans[0].cloud;
    ASSERT_TRUE(cb.isOrganised());
    EXPECT_EQ(cb.grid.rows, int(h));
    EXPECT_EQ(cb.grid.cols, int(w));
    EXPECT_EQ(cb.grid.cellToPoint[5], -1); // point 5 has x = NaN
    expectSameClouds(a->scans[0].cloud, cb);
}

TEST(PcdWindowed, CancelStopsTheDecodingMidway) {
    const std::size_t n = 200'000;
    const std::string lzf = pcdCompressedLzf(kFields, makePoints(n, false), n, 1);
    std::stop_source source;
    TaskContext ctx;
    ctx.stop = source.get_token();
    int reports = 0;
    ctx.progress = [&](double) {
        if (++reports == 2) source.request_stop();
    };
    auto r = io::parsePcdBytes(lzf, "c.pcd", ctx);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
}

TEST(PcdWindowed, ShortOrCorruptStreamIsAnErrorNamingTheByte) {
    const std::size_t n = 50'000;
    std::string lzf = pcdCompressedLzf(kFields, makePoints(n, false), n, 1);
    const std::size_t dataAt = lzf.find("binary_compressed\n") + 18;
    // Declare fewer compressed bytes than there are: the stream ends early.
    std::string shortStream = lzf;
    std::uint32_t packed = 0;
    std::memcpy(&packed, shortStream.data() + dataAt, 4);
    packed /= 2;
    std::memcpy(shortStream.data() + dataAt, &packed, 4);
    auto r = io::parsePcdBytes(shortStream, "s.pcd");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("s.pcd: byte "), std::string::npos) << r.error().message;
    // A back-reference aimed before the start of the stream, deep inside it.
    std::string corrupt = lzf;
    corrupt[dataAt + 8] = char(0xE0 | 31); // first control: a long back-reference 8 KiB back
    auto c = io::parsePcdBytes(corrupt, "c.pcd");
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("LZF data is corrupt"), std::string::npos) << c.error().message;
}

} // namespace
} // namespace scantag::testio
