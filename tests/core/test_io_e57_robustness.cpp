// E57 reader on bytes we control: a synthetic file whose bytestreams are cut into packets at odd
// places (records straddling packets and bytes, 41- and 64-bit fields, an index packet), lying
// counts, broken XML, and deterministic truncation and mutation loops over the real small files.
#include "core/io/E57IO.h"
#include "test_io_common.h"
#include "tests/support/SynthE57.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

namespace scantag::testio {
namespace {

using namespace e57synth;

constexpr int kRows = 25, kCols = 40, kN = kRows * kCols;

struct Truth {
    double x, y, z;
    float intensity;
    int row, col;
    bool valid;
};

std::vector<Truth> truth() {
    std::vector<Truth> t;
    for (int i = 0; i < kN; ++i) {
        const std::int64_t xr = (i * 37) % 10001 - 5000; // ScaledInteger raw in -5000..5000
        t.push_back({xr * 0.001 + 10.0, double(i % 7 - 3), std::sin(i) * 1e3, float((i * 13) % 1001) / 1000.0f, i / kCols, i % kCols,
                     i % 97 != 5});
    }
    return t;
}

const char* kPrototype =
    "<prototype type=\"Structure\">"
    "<cartesianX type=\"ScaledInteger\" minimum=\"-5000\" maximum=\"5000\" scale=\"0.001\" offset=\"10\"/>"
    "<cartesianY type=\"Integer\" minimum=\"-1099511627776\" maximum=\"1099511627776\"/>"
    "<cartesianZ type=\"Float\"/>"
    "<intensity type=\"Integer\" minimum=\"0\" maximum=\"1000\"/>"
    "<rowIndex type=\"Integer\" minimum=\"0\" maximum=\"24\"/>"
    "<columnIndex type=\"Integer\" minimum=\"0\" maximum=\"39\"/>"
    "<someVendorField type=\"Float\" precision=\"single\"/>"
    "<cartesianInvalidState type=\"Integer\" minimum=\"-9223372036854775808\" maximum=\"9223372036854775807\"/>"
    "</prototype><codecs type=\"Vector\" allowHeterogeneousChildren=\"1\"/>";

// The full bytestream of each field, LSB-first packed for the integer ones.
std::vector<std::string> streams(const std::vector<Truth>& t) {
    BitWriter x, y, intensity, row, col, state;
    std::string z, vendor;
    for (int i = 0; i < kN; ++i) {
        const Truth& r = t[std::size_t(i)];
        x.write(std::uint64_t(std::llround((r.x - 10.0) / 0.001) + 5000), 14);
        y.write(std::uint64_t(std::int64_t(r.y) + 1099511627776LL), 42);
        put<double>(z, r.z);
        intensity.write(std::uint64_t((i * 13) % 1001), 10);
        row.write(std::uint64_t(r.row), 5);
        col.write(std::uint64_t(r.col), 6);
        put<float>(vendor, float(i));
        // state value 0 is raw 2^63 above the int64 minimum, 2 is 2^63 + 2: a full 64-bit field
        state.write((std::uint64_t(1) << 63) + (r.valid ? 0 : 2), 64);
    }
    return {x.bytes, y.bytes, z, intensity.bytes, row.bytes, col.bytes, vendor, state.bytes};
}

// Cuts each stream into `parts` pieces at byte positions that differ per stream, so no packet
// boundary coincides with a record boundary for all fields at once.
std::vector<std::string> packets(const std::vector<std::string>& s, int parts) {
    std::vector<std::string> out;
    for (int p = 0; p < parts; ++p) {
        Packet pk;
        for (std::size_t k = 0; k < s.size(); ++k) {
            auto cut = [&](int q) {
                if (q <= 0) return std::size_t(0);
                if (q >= parts) return s[k].size();
                const double f = double(q) / parts + 0.07 * std::sin(double(q * 7 + k * 3));
                return std::min(s[k].size(), std::size_t(std::max(0.0, f) * double(s[k].size())));
            };
            const std::size_t a = cut(p), b = std::max(a, cut(p + 1));
            pk.buffers.push_back(s[k].substr(a, b - a));
        }
        out.push_back(dataPacket(pk));
    }
    return out;
}

std::string scanXml(std::uint64_t offset, std::uint64_t records, const std::string& extra = {}, const char* proto = kPrototype) {
    return "<vectorChild type=\"Structure\"><guid type=\"String\">g1</guid><name type=\"String\">synthetic</name>" + extra +
           "<points type=\"CompressedVector\" fileOffset=\"" + std::to_string(offset) + "\" recordCount=\"" + std::to_string(records) +
           "\">" + proto + "</points></vectorChild>";
}

std::string syntheticFile(int parts, bool indexPacket, std::uint64_t recordCount = kN, const std::string& extra = {}) {
    const auto t = truth();
    return buildFile({packets(streams(t), parts)}, [&](const std::vector<std::uint64_t>& off) {
        return xmlRoot(scanXml(off[0], recordCount, extra));
    }, indexPacket);
}

Result<io::ReadOutcome> parse(const std::string& bytes, const char* name = "synthetic.e57") {
    return io::parseE57Bytes(bytes, name, {});
}

TEST(E57Synthetic, DecodesStraddlingRecordsExactly) {
    const auto t = truth();
    for (int parts : {1, 3, 17}) {
        for (bool index : {false, true}) {
            SCOPED_TRACE("parts " + std::to_string(parts) + (index ? " with index packet" : ""));
            auto r = parse(syntheticFile(parts, index));
            ASSERT_TRUE(r.ok()) << r.error().describe();
            ASSERT_EQ(r->scans.size(), 1u);
            const Cloud& c = r->scans[0].cloud;
            std::size_t expectValid = 0;
            for (const Truth& x : t) expectValid += x.valid;
            ASSERT_EQ(c.size(), expectValid);
            ASSERT_TRUE(c.isOrganised());
            EXPECT_EQ(c.grid.rows, kRows);
            EXPECT_EQ(c.grid.cols, kCols);
            std::size_t j = 0;
            for (int i = 0; i < kN; ++i) {
                const Truth& x = t[std::size_t(i)];
                const std::int32_t cell = c.grid.pointAt(x.row, x.col);
                if (!x.valid) {
                    EXPECT_EQ(cell, -1);
                    continue;
                }
                ASSERT_EQ(cell, std::int32_t(j)) << "record " << i;
                const Eigen::Vector3d p = c.pointD(j);
                EXPECT_NEAR(p.x(), x.x, 1e-5) << i;
                EXPECT_EQ(p.y(), x.y) << i;
                EXPECT_NEAR(p.z(), x.z, 1e-4) << i;
                EXPECT_NEAR(c.intensity[j], x.intensity, 1e-6) << i; // 0..1000 declared range -> 0..1
                ++j;
            }
        }
    }
}

TEST(E57Synthetic, LargeCoordinatesUseTheOrigin) {
    Packet p;
    std::string x, y, z;
    for (int i = 0; i < 10; ++i) {
        put<double>(x, 500000.123456 + i * 0.001);
        put<double>(y, 5400000.654321 - i * 0.001);
        put<double>(z, 250.5);
    }
    p.buffers = {x, y, z};
    const char* proto = "<prototype type=\"Structure\"><cartesianX type=\"Float\"/><cartesianY type=\"Float\"/><cartesianZ type=\"Float\"/>"
                        "</prototype><codecs type=\"Vector\"/>";
    const std::string f = buildFile({{dataPacket(p)}}, [&](const auto& off) { return xmlRoot(scanXml(off[0], 10, {}, proto)); });
    auto r = parse(f);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    ASSERT_EQ(c.size(), 10u);
    EXPECT_GT(c.origin.norm(), 1e5);
    EXPECT_NEAR(c.pointD(9).x(), 500000.132456, 1e-6);
    EXPECT_NEAR(c.pointD(9).y(), 5400000.645321, 1e-6);
}

TEST(E57Synthetic, AbsurdRecordCountRefusedBeforeAllocating) {
    const auto start = std::chrono::steady_clock::now();
    auto r = parse(syntheticFile(3, false, 4'000'000'000'000ULL));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("recordCount 4000000000000"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("synthetic.e57"), std::string::npos);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(E57Synthetic, SectionEndingBeforeRecordCountIsAnError) {
    // kN + 2 still passes the size bound (the packets' padding leaves room), so the data runs dry.
    auto r = parse(syntheticFile(3, false, kN + 2));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("section ends after"), std::string::npos) << r.error().message;
}

TEST(E57Synthetic, PoseQuaternionIsNormalised) {
    // w=0.5, x=1 is not a unit quaternion; its direction is a rotation about x by 2*atan2(1, 0.5).
    const std::string pose = "<pose type=\"Structure\"><rotation type=\"Structure\"><w type=\"Float\">5e-01</w><x type=\"Float\">1</x>"
                             "<y type=\"Float\"/><z type=\"Float\"/></rotation><translation type=\"Structure\"><x type=\"Float\">1</x>"
                             "<y type=\"Float\">2</y><z type=\"Float\">3</z></translation></pose>";
    auto r = parse(syntheticFile(2, false, kN, pose));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Eigen::Isometry3d& p = r->scans[0].worldFromScan;
    EXPECT_TRUE(p.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    const Eigen::AngleAxisd aa(p.linear());
    EXPECT_NEAR(aa.angle(), 2 * std::atan2(1.0, 0.5), 1e-9);
    // Eigen gives the angle in [0, pi], so the axis's sign is the rotation's direction: +x, as the
    // quaternion says. A reader applying the inverse would give -x here.
    EXPECT_NEAR(aa.axis().x(), 1.0, 1e-9);
    const double a = 2 * std::atan2(1.0, 0.5);
    EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d(0, std::cos(a), std::sin(a)), 1e-9))
        << (p.linear() * Eigen::Vector3d::UnitY()).transpose();
    EXPECT_NEAR((p.linear() * p.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    const std::string zero = "<pose type=\"Structure\"><rotation type=\"Structure\"><w type=\"Float\"/></rotation></pose>";
    auto z = parse(syntheticFile(2, false, kN, zero));
    ASSERT_FALSE(z.ok());
    EXPECT_NE(z.error().message.find("quaternion is zero"), std::string::npos) << z.error().message;
}

TEST(E57Synthetic, ValueOutsideDeclaredRange) {
    BitWriter x;
    x.write(120, 7); // 0..100 needs 7 bits, which can also hold 120
    Packet p{{x.bytes, {}, {}}};
    const char* proto = "<prototype type=\"Structure\"><cartesianX type=\"Integer\" minimum=\"0\" maximum=\"100\"/>"
                        "<cartesianY type=\"Integer\" minimum=\"0\" maximum=\"0\"/><cartesianZ type=\"Integer\" minimum=\"0\" maximum=\"0\"/>"
                        "</prototype><codecs type=\"Vector\"/>";
    const std::string f = buildFile({{dataPacket(p)}}, [&](const auto& off) { return xmlRoot(scanXml(off[0], 1, {}, proto)); });
    auto r = parse(f);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("outside its range 0..100"), std::string::npos) << r.error().message;
}

TEST(E57Synthetic, BytestreamCountMismatch) {
    Packet p{{std::string(8, '\0'), std::string(8, '\0')}};
    const char* proto = "<prototype type=\"Structure\"><cartesianX type=\"Float\"/><cartesianY type=\"Float\"/><cartesianZ type=\"Float\"/>"
                        "</prototype><codecs type=\"Vector\"/>";
    const std::string f = buildFile({{dataPacket(p)}}, [&](const auto& off) { return xmlRoot(scanXml(off[0], 1, {}, proto)); });
    auto r = parse(f);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("2 bytestreams but the prototype has 3"), std::string::npos) << r.error().message;
}

TEST(E57Synthetic, UnsupportedCodecAndStringField) {
    const char* codec = "<prototype type=\"Structure\"><cartesianX type=\"Float\"/><cartesianY type=\"Float\"/><cartesianZ type=\"Float\"/>"
                        "</prototype><codecs type=\"Vector\"><vectorChild type=\"Structure\"/></codecs>";
    auto a = parse(buildFile({{}}, [&](const auto& off) { return xmlRoot(scanXml(off[0], 0, {}, codec)); }));
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().code, ErrorCode::UnsupportedFormat);
    const char* str = "<prototype type=\"Structure\"><cartesianX type=\"String\"/></prototype><codecs type=\"Vector\"/>";
    auto b = parse(buildFile({{}}, [&](const auto& off) { return xmlRoot(scanXml(off[0], 0, {}, str)); }));
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(b.error().message.find("'cartesianX'"), std::string::npos) << b.error().message;
}

TEST(E57Synthetic, BrokenXmlNamesThePosition) {
    struct Case {
        std::string xml, needle;
    };
    std::string deep = "<e57Root type=\"Structure\">";
    for (int i = 0; i < 100; ++i) deep += "<a type=\"Structure\">";
    const Case cases[] = {
        {"<e57Root type=\"Structure\"><data3D type=\"Vector\">", "never closed"},
        {"<!DOCTYPE x [<!ENTITY a \"aaaa\">]><e57Root type=\"Structure\"/>", "DOCTYPE"},
        {"<e57Root type=\"Structure\"><guid type=\"String\">&bogus;</guid></e57Root>", "unknown entity"},
        {"<e57Root type=\"Structure\"><a></b></e57Root>", "is closed by '</b>'"},
        {deep, "nested deeper"},
        {"<e57Root type=\"Structure\"><data3D type=\"Vector\"><vectorChild type=\"Structure\"/></data3D></e57Root>", "no 'points'"},
        {"<e57Root type=\"Structure\"><versionMajor type=\"Integer\">one</versionMajor></e57Root>", "not an integer"},
    };
    for (const Case& c : cases) {
        auto r = parse(buildFile({}, [&](const auto&) { return c.xml; }));
        ASSERT_FALSE(r.ok()) << c.xml.substr(0, 60);
        EXPECT_EQ(r.error().message.rfind("E57 reader: synthetic.e57: XML byte ", 0), 0u) << r.error().message;
        EXPECT_NE(r.error().message.find(c.needle), std::string::npos) << r.error().message;
    }
}

TEST(E57Synthetic, XmlEntitiesAndCdataDecode) {
    const std::string xml = xmlRoot("<vectorChild type=\"Structure\"><name type=\"String\">A&amp;B &#x263A;&#65;</name>"
                                    "<points type=\"CompressedVector\" fileOffset=\"0\" recordCount=\"0\"><prototype type=\"Structure\">"
                                    "<cartesianX type=\"Float\"/><cartesianY type=\"Float\"/><cartesianZ type=\"Float\"/></prototype>"
                                    "<codecs type=\"Vector\"/></points></vectorChild>");
    auto r = parse(buildFile({}, [&](const auto&) { return xml; }));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 1u);
    EXPECT_EQ(r->scans[0].name, "A&B \xE2\x98\xBA" "A");
}

TEST(E57Synthetic, BadHeaderFields) {
    std::string f = syntheticFile(1, false);
    {
        std::string g = f;
        g[40] = 0; // page size 0 is not 1024
        g[41] = 8;
        fixCrcs(g);
        auto r = parse(g);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("page size"), std::string::npos) << r.error().message;
    }
    {
        std::string g = f;
        for (int i = 32; i < 40; ++i) g[std::size_t(i)] = char(0x7F); // absurd XML length
        fixCrcs(g);
        auto r = parse(g);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("XML section"), std::string::npos) << r.error().message;
    }
    {
        auto r = parse(std::string("ASTM-E57") + std::string(20, '\0'));
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("file header"), std::string::npos) << r.error().message;
    }
    {
        auto r = parse("PLY junk");
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("no ASTM-E57 signature"), std::string::npos);
    }
}

// Every outcome of a damaged file: a value whose clouds validate, or an error naming the file.
void expectCleanOutcome(const std::string& bytes, const std::string& name, const std::string& what) {
    auto r = io::parseE57Bytes(bytes, name, {});
    if (r.ok()) {
        for (const Scan& s : r->scans) ASSERT_TRUE(s.cloud.validate(name).ok()) << what;
    } else {
        ASSERT_EQ(r.error().message.rfind("E57 reader: " + name + ": ", 0), 0u) << what << ": " << r.error().message;
    }
    auto i = io::inspectE57Bytes(bytes, name);
    if (!i.ok()) ASSERT_NE(i.error().message.find(name), std::string::npos) << what;
}

const char* kSmallFiles[] = {"cry-inc/tiny_spherical.e57", "cry-inc/tinyCartesianFloatRgb.e57", "pdal/A_B.e57",
                             "pye57/testWithNormals.e57", "cry-inc/integer_intensity.e57", "libe57format-testdata/ColourRepresentation.e57",
                             "cry-inc/tiny_pc_and_images.e57"};

TEST(E57Robustness, TruncatedAtManyLengths) {
    for (const char* f : kSmallFiles) {
        const std::string bytes = readSeed(sharedData(std::string("e57/") + f));
        ASSERT_FALSE(bytes.empty()) << f;
        const std::string name = fs::path(f).filename().string();
        const std::size_t step = std::max<std::size_t>(1, bytes.size() / 400);
        for (std::size_t len = 0; len < bytes.size(); len += step) {
            auto r = io::parseE57Bytes(std::string_view(bytes).substr(0, len), name, {});
            ASSERT_FALSE(r.ok()) << f << " cut at " << len; // the header states the full length
            ASSERT_EQ(r.error().message.rfind("E57 reader: " + name + ": ", 0), 0u) << r.error().message;
        }
    }
}

TEST(E57Robustness, SyntheticTruncatedWithRepairedHeader) {
    // Cut the synthetic file at page boundaries and patch the header's length, so the reader meets
    // sections and XML that run past the end rather than a length mismatch.
    const std::string f = syntheticFile(5, true);
    for (std::size_t pages = 1; pages * 1024 < f.size(); ++pages) {
        std::string g = f.substr(0, pages * 1024);
        const std::uint64_t len = g.size();
        std::memcpy(g.data() + 16, &len, 8);
        fixCrcs(g);
        expectCleanOutcome(g, "cut.e57", "pages " + std::to_string(pages));
        EXPECT_FALSE(io::parseE57Bytes(g, "cut.e57", {}).ok());
    }
}

TEST(E57Robustness, DeterministicByteMutations) {
    std::mt19937 rng(20240557u);
    std::vector<std::string> corpus;
    for (const char* f : kSmallFiles) corpus.push_back(readSeed(sharedData(std::string("e57/") + f)));
    corpus.push_back(syntheticFile(4, true));
    int mutations = 0, accepted = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string g = corpus[rng() % corpus.size()];
        const int flips = 1 + int(rng() % 4);
        for (int k = 0; k < flips; ++k) {
            const std::size_t at = rng() % g.size();
            switch (rng() % 3) {
            case 0: g[at] = char(g[at] ^ (1 << (rng() % 8))); break;
            case 1: g[at] = char(rng()); break;
            default: g[at] = char(rng() % 2 ? 0xFF : 0x00); break;
            }
        }
        // Two in three get their CRCs repaired, so mutations reach the XML and the packets.
        if (round % 3 != 0) fixCrcs(g);
        expectCleanOutcome(g, "mutant.e57", "round " + std::to_string(round));
        accepted += io::parseE57Bytes(g, "mutant.e57", {}).ok();
        ++mutations;
    }
    EXPECT_EQ(mutations, 3000);
    EXPECT_GT(accepted, 0);     // some mutations hit padding or numbers and still read
    EXPECT_LT(accepted, 3000);  // and many are caught
}

} // namespace
} // namespace scantag::testio

namespace scantag::testio {
namespace {

// The page checksum (hardware instruction where the CPU has it) against the standard check value
// and a bit-by-bit reference over every length and alignment up to 64 bytes.
TEST(E57Crc, MatchesReferenceAtEveryLengthAndAlignment) {
    EXPECT_EQ(io::e57::crc32c("123456789", 9), 0xE3069283u);
    auto reference = [](const unsigned char* p, std::size_t n) {
        std::uint32_t c = 0xFFFFFFFFu;
        for (std::size_t i = 0; i < n; ++i) {
            c ^= p[i];
            for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
        }
        return c ^ 0xFFFFFFFFu;
    };
    unsigned char buf[80];
    for (std::size_t i = 0; i < sizeof buf; ++i) buf[i] = static_cast<unsigned char>(i * 37 + 11);
    for (std::size_t offset = 0; offset < 8; ++offset)
        for (std::size_t n = 0; n <= 64; ++n) ASSERT_EQ(io::e57::crc32c(buf + offset, n), reference(buf + offset, n)) << offset << " " << n;
    // Long inputs take three lanes of 336 bytes joined by shift tables: page payloads, and lengths
    // around each multiple of the 1008-byte stride.
    std::vector<unsigned char> big(5000);
    std::uint32_t x = 12345;
    for (auto& b : big) b = static_cast<unsigned char>((x = x * 1103515245u + 12345u) >> 23);
    for (std::size_t n : {1007u, 1008u, 1009u, 1015u, 1020u, 2016u, 2023u, 3024u, 4999u})
        for (std::size_t offset : {0u, 3u})
            ASSERT_EQ(io::e57::crc32c(big.data() + offset, n), reference(big.data() + offset, n)) << offset << " " << n;
}

} // namespace
} // namespace scantag::testio
