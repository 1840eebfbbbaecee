// A mapped file truncated by another program must give an Error, not SIGBUS (MappedFile's guard,
// core/io/MappedFile.cpp). Truncating from the test itself is deterministic: the pages past the new
// end vanish at once, so the next touch of them is the fault the guard must absorb.
#include "test_io_common.h"

#include "core/io/IoSupport.h"

#include <filesystem>
#include <fstream>

using namespace scantag;
using namespace scantag::testio;

namespace {

namespace fs = std::filesystem;

fs::path writeFilled(const std::string& name, std::size_t size, char fill) {
    const fs::path file = tmpPath(name);
    std::ofstream(file, std::ios::binary) << std::string(size, fill);
    return file;
}

TEST(MappedFile, TruncatedAfterOpeningReadsZerosAndSaysChanged) {
    const std::size_t size = std::size_t(8) << 20;
    const fs::path file = writeFilled("mapped_trunc.bin", size, 'a');
    auto m = io::detail::MappedFile::open(file, "test reader");
    ASSERT_TRUE(m.ok()) << m.error().describe();
    EXPECT_FALSE(m->changed());
    fs::resize_file(file, std::size_t(1) << 20);
    // Every byte, past the new end too: without the guard this dies of SIGBUS.
    const std::string_view v = m->view();
    ASSERT_EQ(v.size(), size);
    std::size_t as = 0, zeros = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const char c = static_cast<const volatile char*>(v.data())[i];
        as += c == 'a';
        zeros += c == 0;
    }
    EXPECT_EQ(as, std::size_t(1) << 20);
    EXPECT_EQ(zeros, size - (std::size_t(1) << 20));
    EXPECT_TRUE(m->changed());
}

TEST(MappedFile, ShrunkWithinTheLastPageIsChangedToo) {
    const fs::path file = writeFilled("mapped_shrunk.bin", (std::size_t(2) << 20) + 100, 'b');
    auto m = io::detail::MappedFile::open(file, "test reader");
    ASSERT_TRUE(m.ok());
    fs::resize_file(file, (std::size_t(2) << 20) + 10); // no page vanishes, the size says it
    EXPECT_TRUE(m->changed());
}

TEST(MappedFile, UntouchedFileIsNotChanged) {
    const fs::path file = writeFilled("mapped_same.bin", std::size_t(3) << 20, 'c');
    auto m = io::detail::MappedFile::open(file, "test reader");
    ASSERT_TRUE(m.ok());
    std::size_t sum = 0;
    for (char c : m->view()) sum += std::size_t(c == 'c');
    EXPECT_EQ(sum, std::size_t(3) << 20);
    EXPECT_FALSE(m->changed());
}

// The importer path (what the application runs): the file is cut to a tenth by the first progress
// report, while the parser is reading it. The answer is an error naming the file, never a crash.
void expectTruncationError(const std::string& name, const Scan& scan) {
    const fs::path file = tmpPath(name);
    ASSERT_TRUE(io::writePly(file, scan, true).ok());
    const std::uintmax_t full = fs::file_size(file);
    ASSERT_GT(full, std::uintmax_t(4) << 20);
    bool cut = false;
    TaskContext ctx;
    ctx.progress = [&](double) {
        if (!cut) fs::resize_file(file, full / 10);
        cut = true;
    };
    auto r = io::readScanFile(file, ctx);
    ASSERT_TRUE(cut);
    ASSERT_FALSE(r.ok()) << "a truncated file read as " << r->scans.at(0).cloud.size() << " points";
    EXPECT_EQ(r.error().code, ErrorCode::IoError);
    EXPECT_NE(r.error().message.find(name + ": the file was truncated"), std::string::npos) << r.error().message;
}

TEST(MappedFile, PlyTruncatedWhileReadingIsAnError) {
    Scan scan;
    scan.name = "t";
    const std::size_t n = 400'000;
    for (std::size_t i = 0; i < n; ++i) scan.cloud.positions.emplace_back(float(i % 1000) * 0.01f, float(i / 1000) * 0.01f, 1.0f);
    scan.cloud.intensity.assign(n, 0.5f);
    expectTruncationError("mapped_trunc.ply", scan);
    // The same file untouched reads whole, so the error above came from the truncation.
    ASSERT_TRUE(io::writePly(tmpPath("mapped_whole.ply"), scan, true).ok());
    auto whole = io::readScanFile(tmpPath("mapped_whole.ply"));
    ASSERT_TRUE(whole.ok()) << whole.error().describe();
    EXPECT_EQ(whole->scans.at(0).cloud.size(), n);
}

} // namespace
