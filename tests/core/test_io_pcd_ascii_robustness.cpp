// Damaged input never crashes, hangs or over-allocates: every prefix-truncation and a
// deterministic byte-flip loop over real and synthetic files, each result either a clean error
// naming the reader or a cloud that passes validate(). Run under ASan/UBSan to make "no crash"
// mean "no memory error" as well.
#include "test_io_common.h"
#include "test_io_pcd_common.h"

#include <cstdint>

namespace scantag::testio {
namespace {

using Parser = Result<io::ReadOutcome> (*)(std::string_view, const fs::path&, const TaskContext&);

void checkOutcome(const Result<io::ReadOutcome>& r, std::string_view reader, const std::string& what) {
    if (r.ok()) {
        ASSERT_EQ(r->scans.size(), 1u) << what;
        const Cloud& c = r->scans[0].cloud;
        ASSERT_TRUE(c.validate("fuzz").ok()) << what;
        for (const auto& p : c.positions) ASSERT_TRUE(p.allFinite()) << what;
        return;
    }
    ASSERT_FALSE(r.error().message.empty()) << what;
    ASSERT_EQ(r.error().message.rfind(reader, 0), 0u) << what << ": " << r.error().message;
    ASSERT_NE(r.error().code, ErrorCode::Internal) << what << ": " << r.error().message;
}

struct Seed {
    std::string name;
    std::string bytes;
};

std::vector<Seed> pcdSeeds() {
    std::vector<Seed> s;
    for (const char* f : {"clouds/pcl-office-kinect/office1_keypoints.pcd", "clouds/pdal-edgecases/utm17_comma.pcd",
                          "clouds/pdal-edgecases/autzen-utm.pcd", "clouds/open3d-fragments/cloud_bin_1.pcd"})
        s.push_back({fs::path(f).filename().string(), readSeed(sharedData(f))});
    // A small binary_compressed file with real back-references: the head of a PCL room scan would
    // be large, so cut one of our own with COUNT>1 and mixed types, plus a real compressed file.
    const std::vector<SynthField> fields{{"x", 'F', 4, 1}, {"y", 'F', 8, 1}, {"z", 'I', 2, 1}, {"hist", 'U', 1, 5}, {"rgb", 'F', 4, 1}};
    std::vector<std::vector<double>> v;
    for (int i = 0; i < 40; ++i) v.push_back({double(i), -double(i), double(i % 7), 1, 2, 3, 4, 5, 1e-39});
    s.push_back({"synthetic_compressed.pcd", pcdCompressed(fields, v, 8, 5)});
    s.push_back({"room_scan1.pcd", readSeed(sharedData("clouds/pcl-room-scans/room_scan1.pcd"))});
    return s;
}

std::vector<Seed> asciiSeeds() {
    std::vector<Seed> s;
    for (const char* f : {"clouds/pdal-edgecases/crlf_test.txt", "clouds/pdal-edgecases/autzen.pts", "clouds/pdal-edgecases/quoted.txt",
                          "clouds/pdal-edgecases/largescan.txt", "clouds/pdal-edgecases/bunny_8.pts"})
        s.push_back({fs::path(f).filename().string(), readSeed(sharedData(f))});
    s.push_back({"named.csv", "//X;Y;Z;R;G;B;Nx;Ny;Nz\n1;2;3;4;5;6;0;0;1\n7;8;9;10;11;12;1;0;0\n"});
    return s;
}

// Cut points: every prefix of small files; 300 spread cuts plus the whole header region of large ones.
std::vector<std::size_t> cuts(std::size_t size) {
    std::vector<std::size_t> out;
    if (size <= 2048) {
        for (std::size_t i = 0; i < size; ++i) out.push_back(i);
        return out;
    }
    for (std::size_t i = 0; i < 600; ++i) out.push_back(i);
    for (std::size_t k = 0; k < 300; ++k) out.push_back(600 + (size - 600) * k / 300);
    out.push_back(size - 1);
    return out;
}

void truncations(const std::vector<Seed>& seeds, Parser parse, std::string_view reader) {
    for (const auto& s : seeds)
        for (std::size_t n : cuts(s.bytes.size())) {
            // A fresh copy of exactly n bytes, so a read past the end is caught by ASan.
            const std::string cut = s.bytes.substr(0, n);
            auto r = parse(cut, s.name, {});
            checkOutcome(r, reader, s.name + " cut at " + std::to_string(n));
        }
}

void flips(const std::vector<Seed>& seeds, Parser parse, std::string_view reader, int rounds) {
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    };
    for (const auto& s : seeds) {
        const int n = s.bytes.size() > 100000 ? rounds / 8 : rounds;
        for (int round = 0; round < n; ++round) {
            std::string b = s.bytes;
            const int count = 1 + int(next() % 4);
            for (int k = 0; k < count; ++k) {
                // Half the flips go to the first 512 bytes, where the header and sizes live.
                const std::size_t range = (next() & 1) ? std::min<std::size_t>(512, b.size()) : b.size();
                const std::size_t at = next() % range;
                const std::uint64_t kind = next() % 4;
                b[at] = kind == 0 ? char(next()) : kind == 1 ? char(b[at] ^ (1 << (next() % 8))) : kind == 2 ? '9' : '\n';
            }
            auto r = parse(b, s.name, {});
            checkOutcome(r, reader, s.name + " flip round " + std::to_string(round));
        }
    }
}

Result<io::ReadOutcome> pcd(std::string_view b, const fs::path& f, const TaskContext& c) { return io::parsePcdBytes(b, f, c); }
Result<io::ReadOutcome> ascii(std::string_view b, const fs::path& f, const TaskContext& c) { return io::parseAsciiPointsBytes(b, f, c); }

TEST(PcdRobustness, EveryTruncation) { truncations(pcdSeeds(), &pcd, "PCD reader: "); }
TEST(PcdRobustness, ByteFlips) { flips(pcdSeeds(), &pcd, "PCD reader: ", 600); }
TEST(AsciiRobustness, EveryTruncation) { truncations(asciiSeeds(), &ascii, "ASCII point reader: "); }
TEST(AsciiRobustness, ByteFlips) { flips(asciiSeeds(), &ascii, "ASCII point reader: ", 1500); }

TEST(PcdRobustness, CompressedTruncationIsReportedAtItsByte) {
    const std::string full = readSeed(sharedData("clouds/pcl-room-scans/room_scan1.pcd"));
    // PCL wrote ~3.9 kB of padding after the LZF block; cut into the block itself.
    auto r = io::parsePcdBytes(full.substr(0, full.size() - 5000), "room_scan1.pcd");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("PCD reader: room_scan1.pcd: byte "), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("compressed size"), std::string::npos) << r.error().message;
}

TEST(PcdRobustness, CorruptLzfIsReportedAtItsByte) {
    std::string full = readSeed(sharedData("clouds/pcl-room-scans/room_scan1.pcd"));
    const std::size_t data = full.find("DATA binary_compressed\n") + 23;
    // The first control byte of the stream must be a literal run; a back-reference there reaches
    // before the start of the output.
    full[data + 8] = char(0x20);
    auto r = io::parsePcdBytes(full, "room_scan1.pcd");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("byte " + std::to_string(data + 8) + ": LZF data is corrupt: back-reference"), std::string::npos)
        << r.error().message;
}

} // namespace
} // namespace scantag::testio
