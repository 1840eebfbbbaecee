// Bad LAS input never crashes or hangs and always yields an error naming the file (or, where the
// damage misses everything the reader relies on, a valid cloud): truncation at every length of
// small real and synthetic files, and a deterministic byte-flip fuzz loop in memory.
#include "test_io_las_common.h"

#include <chrono>

using namespace scantag;
using namespace scantag::testio;
using namespace scantag::testlas;

namespace {


struct Sample {
    std::string name;
    std::string bytes;
};

std::vector<Sample> samples() {
    std::vector<Sample> out;
    for (const char* rel : {"pdal/hextest.las", "pdal/gps-time-nan.las", "pdal/spec_3.las", "pdal/no-points.las",
                            "pdal/permutations/1.2_3.las", "pdal/permutations/1.0_0.las", "laspy/unregistered_extra_bytes.las"})
        out.push_back({fs::path(rel).filename().string(), readSeed(sharedData(std::string("las/") + rel))});
    LasSpec s14;
    s14.minor = 4;
    s14.format = 8;
    s14.vlrs = 2;
    s14.evlr = true;
    s14.points = rampPoints(6);
    out.push_back({"synthetic14.las", makeLas(s14)});
    LasSpec s13;
    s13.minor = 3;
    s13.format = 5;
    s13.extraBytes = 3;
    s13.points = rampPoints(5);
    out.push_back({"synthetic13.las", makeLas(s13)});
    return out;
}

// An error must name the reader and the file and must not be Internal; a success must be valid.
void checkOne(const std::string& name, std::string_view bytes, const std::string& what) {
    auto r = io::parseLasBytes(bytes, name);
    if (!r.ok()) {
        EXPECT_EQ(r.error().message.rfind("LAS reader: " + name + ": ", 0), 0u) << what << ": " << r.error().message;
        EXPECT_NE(r.error().code, ErrorCode::Internal) << what << ": " << r.error().message;
        return;
    }
    ASSERT_EQ(r->scans.size(), 1u) << what;
    EXPECT_TRUE(r->scans.front().cloud.validate("fuzz").ok()) << what;
    for (const auto& p : r->scans.front().cloud.positions) ASSERT_TRUE(p.allFinite()) << what;
}

} // namespace

TEST(LasRobustness, TruncationAtEveryLength) {
    for (const Sample& s : samples()) {
        SCOPED_TRACE(s.name);
        auto full = io::parseLasBytes(s.bytes, s.name);
        ASSERT_TRUE(full.ok()) << full.error().message;
        std::uint32_t pointOffset;
        std::memcpy(&pointOffset, s.bytes.data() + 96, 4);
        const std::size_t n = full->scans.front().cloud.size();
        for (std::size_t len = 0; len < s.bytes.size(); ++len) {
            const std::string what = "length " + std::to_string(len);
            // Heap copy of exactly `len` bytes, so a read past the end is an ASan/valgrind error.
            std::unique_ptr<char[]> cut(new char[len ? len : 1]);
            std::memcpy(cut.get(), s.bytes.data(), len);
            const std::string_view view(cut.get(), len);
            checkOne(s.name, view, what);
            // Anything cut before the last point record ends must fail; after it, only EVLRs or
            // trailing bytes are lost and the points must all be there.
            auto r = io::parseLasBytes(view, s.name);
            const std::size_t stride = std::uint8_t(s.bytes[105]) | (std::size_t(std::uint8_t(s.bytes[106])) << 8);
            if (len < pointOffset + n * stride) {
                EXPECT_FALSE(r.ok()) << what << " accepted";
            } else if (r.ok()) {
                EXPECT_EQ(r->scans.front().cloud.size(), n) << what;
            }
        }
    }
}

TEST(LasRobustness, DeterministicByteFlips) {
    SplitMix rng{20240611};
    std::size_t accepted = 0, rejected = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Sample& s : samples()) {
        for (int round = 0; round < 600; ++round) {
            std::string b = s.bytes;
            const int flips = 1 + int(rng.next() % 4);
            for (int f = 0; f < flips; ++f) {
                // Bias half the flips into the header, where every byte matters.
                const std::size_t limit = (rng.next() & 1) ? std::min<std::size_t>(b.size(), 380) : b.size();
                const std::size_t at = std::size_t(rng.next() % limit);
                switch (rng.next() % 3) {
                case 0: b[at] = char(rng.next()); break;
                case 1: b[at] = char(b[at] ^ char(1u << (rng.next() % 8))); break;
                default: b[at] = char((rng.next() & 1) ? 0xFF : 0x00); break;
                }
            }
            if (rng.next() % 5 == 0) b.resize(std::size_t(rng.next() % (b.size() + 1)));
            checkOne(s.name, b, s.name + " round " + std::to_string(round));
            (io::parseLasBytes(b, s.name).ok() ? accepted : rejected)++;
        }
    }
    // Both outcomes must occur, or the loop is not exercising the checks.
    EXPECT_GT(accepted, 100u);
    EXPECT_GT(rejected, 100u);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}
