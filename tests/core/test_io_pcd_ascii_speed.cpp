// Throughput report, not a timed test: disabled by default, run with
//   test_core_io_pcd_ascii --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
// It writes a 10M-point binary PCD and a 10M-line XYZ file to SCANTAG_TEST_TMP and prints points/s
// for the fread floor and for our readers (the counts are asserted, the times only printed).
#include "test_io_common.h"
#include "test_io_pcd_common.h"

#include <chrono>
#include <cstdio>

namespace scantag::testio {
namespace {

constexpr std::size_t kPoints = 10'000'000;

double secondsOf(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void writeSpeedFiles(const fs::path& pcd, const fs::path& xyz) {
    if (!fs::exists(pcd)) {
        std::string out = pcdHeader({{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}}, kPoints, 1, "binary");
        out.reserve(out.size() + kPoints * 12);
        for (std::size_t i = 0; i < kPoints; ++i) {
            const float v[3] = {float(i % 10007) * 0.001f, float(i % 997) * 0.01f, float(i % 101) * 0.03f};
            out.append(reinterpret_cast<const char*>(v), 12);
        }
        writeBytes(pcd, out);
    }
    if (!fs::exists(xyz)) {
        std::string out;
        out.reserve(kPoints * 26);
        char line[96];
        for (std::size_t i = 0; i < kPoints; ++i) {
            const int n = std::snprintf(line, sizeof line, "%.3f %.3f %.3f\n", 289000.0 + double(i % 100003) * 0.017,
                                        4320000.0 + double(i % 9973) * 0.031, 170.0 + double(i % 101) * 0.03);
            out.append(line, std::size_t(n));
        }
        writeBytes(xyz, out);
    }
}

TEST(PcdAsciiSpeed, DISABLED_Report) {
    const fs::path pcd = tmpPath("speed_10M.pcd"), xyz = tmpPath("speed_10M.xyz");
    writeSpeedFiles(pcd, xyz);
    for (const fs::path& f : {pcd, xyz}) {
        const std::size_t bytes = fs::file_size(f);
        const double tRead = secondsOf([&] { EXPECT_EQ(readBytes(f).size(), bytes); });
        double tFread = 0;
        tFread = secondsOf([&] {
            std::FILE* h = std::fopen(f.c_str(), "rb");
            ASSERT_NE(h, nullptr);
            std::unique_ptr<char[]> buf(new char[bytes]);
            EXPECT_EQ(std::fread(buf.get(), 1, bytes, h), bytes);
            std::fclose(h);
        });
        std::size_t n = 0;
        const double tParse = secondsOf([&] {
            auto r = f.extension() == ".pcd" ? io::readPcd(f) : io::readAsciiPoints(f);
            ASSERT_TRUE(r.ok()) << r.error().describe();
            n = r->scans[0].cloud.size();
        });
        EXPECT_EQ(n, kPoints);
        std::printf("%s: %.0f MB, fread floor %.3f s (%.1f Mpts/s), reader %.3f s (%.1f Mpts/s)  [ifstream %.3f s]\n",
                    f.filename().c_str(), double(bytes) / 1e6, tFread, double(kPoints) / tFread / 1e6, tParse,
                    double(kPoints) / tParse / 1e6, tRead);
    }
}

} // namespace
} // namespace scantag::testio
