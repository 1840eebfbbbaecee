// Bad input never crashes and always yields an error naming the file: truncation at every length,
// deterministic random byte mutations, absurd counts, and the file-system failure cases.
#include "test_io_common.h"

#include <chrono>
#include <cstdint>
#include <stop_token>

using namespace scantag;
using namespace scantag::testio;

namespace {


// kind 0: binary PLY, 1: ASCII PLY, 2: PTX with one scan, 3: PTX with two scans.
std::string validFile(const std::string& name, int kind) {
    const Scan s = makeSyntheticScan(6, 5, {1.0e6, 2.0e6, 10.0});
    const auto file = tmpPath(name);
    Status st = kind == 0   ? io::writePly(file, s, true)
                : kind == 1 ? io::writePly(file, s, false)
                : kind == 2 ? io::writePtx(file, {&s})
                            : io::writePtx(file, {&s, &s});
    EXPECT_TRUE(st.ok());
    return readBytes(file);
}

// Reads `bytes` as `name`, from memory, or through a real file in SCANTAG_TEST_TMP when
// `viaFile`. An error must name the file and not be Internal; a success must be a valid cloud.
bool readChecked(const std::string& name, const std::string& bytes, std::string& why, bool viaFile = false) {
    const auto file = tmpPath(name);
    if (viaFile) writeBytes(file, bytes);
    auto r = viaFile ? io::readScanFile(file) : io::readScanBytes(bytes, file);
    if (!r.ok()) {
        if (r.error().message.find(name) == std::string::npos) why = "error without file name: " + r.error().message;
        if (r.error().code == ErrorCode::Internal) why = "internal error: " + r.error().message;
        return false;
    }
    for (const Scan& s : r->scans)
        if (!s.cloud.validate("fuzz").ok()) why = "invalid cloud accepted";
    return true;
}

} // namespace

TEST(IoRobustness, TruncatedBinaryPlyFailsAtEveryLength) {
    const std::string full = validFile("trunc-src.ply", 0);
    ASSERT_GT(full.size(), 500u);
    for (std::size_t len = 0; len < full.size(); ++len) {
        std::string why;
        EXPECT_FALSE(readChecked("trunc.ply", full.substr(0, len), why, len % 50 == 0)) << "length " << len << " accepted";
        EXPECT_TRUE(why.empty()) << "length " << len << ": " << why;
    }
    std::string why;
    EXPECT_TRUE(readChecked("trunc.ply", full, why));
}

TEST(IoRobustness, TruncatedAsciiPlyAndPtxNeverCrash) {
    for (int kind : {1, 2}) {
        const std::string name = kind == 1 ? "trunc.ply" : "trunc.ptx";
        const std::string full = validFile(kind == 1 ? "trunc-src-a.ply" : "trunc-src.ptx", kind);
        // Cutting digits off the last number can leave a valid file, so only cuts before the last
        // line must fail.
        const std::size_t lastLine = full.rfind('\n', full.size() - 2) + 1;
        int accepted = 0;
        for (std::size_t len = 0; len < full.size(); ++len) {
            std::string why;
            const bool ok = readChecked(name, full.substr(0, len), why, len % 50 == 0);
            EXPECT_TRUE(why.empty()) << name << " length " << len << ": " << why;
            if (len < lastLine) EXPECT_FALSE(ok) << name << " length " << len << " accepted";
            accepted += ok;
        }
        EXPECT_LT(accepted, 40) << name;
    }
}

TEST(IoRobustness, RandomByteMutationsGiveErrorsOrValidClouds) {
    const std::string sources[3] = {validFile("fuzz-src.ply", 0), validFile("fuzz-src-a.ply", 1), validFile("fuzz-src.ptx", 3)};
    const char* names[3] = {"fuzz.ply", "fuzz-a.ply", "fuzz.ptx"};
    const char interesting[] = {'0', '9', '-', '.', 'e', ' ', '\n', '\r', 'n', char(0), char(0xff), char(0x7f)};
    SplitMix rng{20240611};
    int errors = 0, accepted = 0;
    for (int iter = 0; iter < 6000; ++iter) {
        const int k = iter % 3;
        std::string b = sources[k];
        const int flips = 1 + int(rng.next() % 4);
        for (int f = 0; f < flips; ++f) {
            const std::size_t at = std::size_t(rng.next() % b.size());
            b[at] = (rng.next() & 1) ? interesting[rng.next() % sizeof interesting] : char(rng.next() & 0xff);
        }
        std::string why;
        if (readChecked(names[k], b, why, iter % 20 == 0)) ++accepted;
        else ++errors;
        ASSERT_TRUE(why.empty()) << "iteration " << iter << ": " << why;
    }
    // Both outcomes must occur: flips in binary payloads are undetectable, flips in headers are not.
    EXPECT_GT(errors, 600);
    EXPECT_GT(accepted, 600);
}

TEST(IoRobustness, AbsurdCountsFailFastWithoutAllocating) {
    const auto start = std::chrono::steady_clock::now();
    for (const char* count : {"1000000000000", "4294967295", "18446744073709551615", "99999999999999999999999"}) {
        const std::string text = std::string("ply\nformat binary_little_endian 1.0\nelement vertex ") + count +
                                 "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + std::string(36, '\0');
        const auto file = tmpPath("absurd.ply");
        writeBytes(file, text);
        auto r = io::readScanFile(file);
        ASSERT_FALSE(r.ok()) << count;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_NE(r.error().message.find("absurd.ply: line 3"), std::string::npos) << r.error().message;
    }
    const std::string list = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                             "property float z\nproperty list uint float junk\nend_header\n" +
                             std::string(12, '\0') + std::string(4, '\xff');
    writeBytes(tmpPath("absurd-list.ply"), list);
    auto r = io::readScanFile(tmpPath("absurd-list.ply"));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("list 'junk' claims 4294967295 items"), std::string::npos) << r.error().message;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(IoRobustness, FileSystemFailuresHaveTheirOwnCodes) {
    {
        auto r = io::readScanFile(tmpPath("does-not-exist.ply"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::NotFound);
        EXPECT_NE(r.error().message.find("does-not-exist.ply"), std::string::npos);
        auto p = io::readPtx(tmpPath("does-not-exist.ptx"));
        ASSERT_FALSE(p.ok());
        EXPECT_EQ(p.error().code, ErrorCode::NotFound);
        EXPECT_NE(p.error().message.find("PTX reader: does-not-exist.ptx"), std::string::npos);
    }
    {
        const auto dir = tmpPath("a-directory.ply");
        std::filesystem::create_directories(dir);
        auto r = io::readScanFile(dir);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::IoError);
        EXPECT_NE(r.error().message.find("a-directory.ply: is a directory"), std::string::npos) << r.error().message;
    }
    for (const char* name : {"empty.ply", "empty.ptx"}) {
        writeBytes(tmpPath(name), "");
        auto r = io::readScanFile(tmpPath(name));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_NE(r.error().message.find(std::string(name) + ": file is empty"), std::string::npos) << r.error().message;
    }
    {
        // An extension no importer claims, and no magic bytes: refused, saying what it saw.
        writeBytes(tmpPath("points.foo"), "1 2 3\n");
        auto r = io::readScanFile(tmpPath("points.foo"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::UnsupportedFormat);
        EXPECT_NE(r.error().message.find("scan import: points.foo: unrecognised format (extension '.foo', first bytes '1 2 3\\x0a'"),
                  std::string::npos)
            << r.error().message;
        // The same bytes named .xyz go to the ASCII reader.
        writeBytes(tmpPath("points.xyz"), "1 2 3\n");
        auto xyz = io::readScanFile(tmpPath("points.xyz"));
        ASSERT_TRUE(xyz.ok()) << xyz.error().describe();
        EXPECT_EQ(xyz->scans.at(0).cloud.size(), 1u);
        writeBytes(tmpPath("noext"), "");
        auto e = io::readScanFile(tmpPath("noext"));
        ASSERT_FALSE(e.ok());
        EXPECT_EQ(e.error().code, ErrorCode::UnsupportedFormat);
    }
    {
        // A PLY under another name is still a PLY.
        writeBytes(tmpPath("renamed.txt"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
        auto r = io::readScanFile(tmpPath("renamed.txt"));
        ASSERT_TRUE(r.ok()) << r.error().describe();
        EXPECT_EQ(r->scans[0].cloud.positions[0], Eigen::Vector3f(1, 2, 3));
        EXPECT_EQ(r->scans[0].sourceFile, tmpPath("renamed.txt"));
    }
}

TEST(IoRobustness, ReadersHonourCancellation) {
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx{stop.get_token(), {}, {}};
    auto p = io::readScanFile(sharedData("ptx/pdal/no-color.ptx"), ctx);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().code, ErrorCode::Cancelled);
    auto b = io::readScanFile(sharedData("clouds/pdal-edgecases/simple_binary.ply"), ctx);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().code, ErrorCode::Cancelled);
    auto a = io::readScanFile(sharedData("clouds/pdal-edgecases/simple_text.ply"), ctx);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().code, ErrorCode::Cancelled);
}
