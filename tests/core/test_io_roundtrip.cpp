// Write-then-read round trips on synthetic scans with known truth: every attribute, the grid, the
// scanner origin, the pose and a georeferenced origin offset of 10^6 m.
#include "test_io_common.h"

#include <stop_token>

using namespace scantag;
using namespace scantag::testio;

namespace {

void expectSameCloudExactly(const Cloud& a, const Cloud& b) {
    EXPECT_EQ(a.origin, b.origin);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.intensity, b.intensity);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.grid.rows, b.grid.rows);
    EXPECT_EQ(a.grid.cols, b.grid.cols);
    EXPECT_EQ(a.grid.cellToPoint, b.grid.cellToPoint);
}

} // namespace

TEST(PlyRoundTrip, BinaryAndAsciiKeepEverythingBitForBit) {
    const Scan original = makeSyntheticScan(23, 41, {1.0e6, 2.5e6, 120.0});
    ASSERT_TRUE(original.cloud.validate("synthetic").ok());
    for (bool binary : {true, false}) {
        SCOPED_TRACE(binary ? "binary" : "ascii");
        const auto file = tmpPath(binary ? "roundtrip-bin.ply" : "roundtrip-ascii.ply");
        std::vector<double> progress;
        TaskContext ctx;
        ctx.progress = [&](double f) { progress.push_back(f); };
        ASSERT_TRUE(io::writePly(file, original, binary, ctx).ok());
        ASSERT_FALSE(progress.empty());
        EXPECT_EQ(progress.back(), 1.0);
        EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));

        progress.clear();
        auto r = io::readScanFile(file, ctx);
        ASSERT_TRUE(r.ok()) << r.error().describe();
        EXPECT_EQ(r->format, binary ? "ply-binary-le" : "ply-ascii");
        ASSERT_EQ(r->scans.size(), 1u);
        const Scan& back = r->scans[0];
        EXPECT_EQ(back.name, file.stem().string());
        EXPECT_EQ(back.scannerOrigin, original.scannerOrigin);
        EXPECT_EQ(back.worldFromScan.matrix(), original.worldFromScan.matrix());
        expectSameCloudExactly(original.cloud, back.cloud);
        // Storage is not cell order, so this checks the row/col properties and not luck.
        const std::int32_t i = back.cloud.grid.pointAt(5, 7);
        EXPECT_EQ(back.cloud.pointD(std::size_t(i)), original.cloud.pointD(std::size_t(original.cloud.grid.pointAt(5, 7))));
        ASSERT_FALSE(progress.empty());
        EXPECT_EQ(progress.back(), 1.0);
        for (std::size_t k = 1; k < progress.size(); ++k) EXPECT_LE(progress[k - 1], progress[k]);
    }
}

TEST(PlyRoundTrip, PlainCloudWithoutExtrasWritesAPlainPly) {
    Scan s;
    s.cloud.positions = {{1, 2, 3}, {-4.5f, 0.125f, 1e-7f}};
    const auto file = tmpPath("plain.ply");
    ASSERT_TRUE(io::writePly(file, s, false).ok());
    const std::string text = readBytes(file);
    EXPECT_EQ(text.find("scantag_origin"), std::string::npos);
    EXPECT_EQ(text.find("scantag_grid"), std::string::npos);
    EXPECT_EQ(text.find("scantag_world_from_scan"), std::string::npos);
    EXPECT_NE(text.find("end_header\n1 2 3\n-4.5 0.125 1e-07\n"), std::string::npos) << text;
    auto r = io::readPly(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    expectSameCloudExactly(s.cloud, r->scans[0].cloud);
}

TEST(PtxRoundTrip, TwoScansWithDifferentPosesInOneFile) {
    Scan a = makeSyntheticScan(17, 29, {1.0e6, -2.0e6, 50.0});
    a.name = "a";
    Scan b = makeSyntheticScan(5, 9, Eigen::Vector3d::Zero(), false);
    b.name = "b";
    b.worldFromScan = makePose(-2.2, -0.1, {-12.0, 7.5, 0.25});
    b.scannerOrigin = {0, 0, 1.75};
    // b goes out unorganised: a 1-row grid in file order.
    b.cloud.grid = GridLayout{};
    const auto file = tmpPath("two-scans.ptx");
    ASSERT_TRUE(io::writePtx(file, {&a, &b}).ok());

    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->scans.size(), 2u);
    const Scan& ra = r->scans[0];
    const Scan& rb = r->scans[1];
    EXPECT_EQ(ra.name, "two-scans_1");
    EXPECT_EQ(rb.name, "two-scans_2");
    for (const auto& [orig, back] : {std::pair{&a, &ra}, std::pair{&b, &rb}}) {
        EXPECT_NEAR((back->worldFromScan.matrix() - orig->worldFromScan.matrix()).cwiseAbs().maxCoeff(), 0.0, 1e-9);
        EXPECT_NEAR((back->scannerOrigin - orig->scannerOrigin).norm(), 0.0, 1e-9);
    }

    // Scan a: same grid, and each cell's point within the 1 µm printing step plus float rounding.
    EXPECT_EQ(ra.cloud.grid.rows, 17);
    EXPECT_EQ(ra.cloud.grid.cols, 29);
    EXPECT_EQ(ra.cloud.size(), a.cloud.size());
    EXPECT_FALSE(ra.cloud.hasNormals()); // PTX has no normals
    double worst = 0;
    for (int row = 0; row < 17; ++row)
        for (int col = 0; col < 29; ++col) {
            const std::int32_t io = a.cloud.grid.pointAt(row, col), ib = ra.cloud.grid.pointAt(row, col);
            ASSERT_EQ(io < 0, ib < 0) << row << "," << col;
            if (io < 0) continue;
            worst = std::max(worst, (ra.cloud.pointD(std::size_t(ib)) - a.cloud.pointD(std::size_t(io))).norm());
            EXPECT_NEAR(ra.cloud.intensity[std::size_t(ib)], a.cloud.intensity[std::size_t(io)], 1e-6);
            EXPECT_EQ(ra.cloud.rgb[std::size_t(ib)], a.cloud.rgb[std::size_t(io)]);
        }
    EXPECT_LT(worst, 1e-5);
    EXPECT_GT(ra.cloud.origin.norm(), 1e6); // the reader put the offset back

    // Scan b: a 1 x N grid in storage order, intensity filled with PTX's 0.5 placeholder.
    EXPECT_EQ(rb.cloud.grid.rows, 1);
    EXPECT_EQ(rb.cloud.grid.cols, int(b.cloud.size()));
    ASSERT_EQ(rb.cloud.size(), b.cloud.size());
    EXPECT_FALSE(rb.cloud.hasRgb());
    for (std::size_t i = 0; i < b.cloud.size(); ++i) {
        EXPECT_NEAR((rb.cloud.pointD(i) - b.cloud.pointD(i)).norm(), 0.0, 2e-6);
        EXPECT_EQ(rb.cloud.intensity[i], 0.5f);
    }
    // World positions agree too.
    EXPECT_NEAR((rb.scannerInWorld() - b.scannerInWorld()).norm(), 0.0, 1e-9);
}

TEST(ScanWriters, CancelLeavesNoFileAndInvalidInputIsRejected) {
    const Scan s = makeSyntheticScan(4, 4, Eigen::Vector3d::Zero());
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx{stop.get_token(), {}, {}};
    const auto ply = tmpPath("cancelled.ply");
    const auto ptx = tmpPath("cancelled.ptx");
    std::filesystem::remove(ply);
    std::filesystem::remove(ptx);
    auto w1 = io::writePly(ply, s, true, ctx);
    ASSERT_FALSE(w1.ok());
    EXPECT_EQ(w1.error().code, ErrorCode::Cancelled);
    EXPECT_FALSE(std::filesystem::exists(ply));
    EXPECT_FALSE(std::filesystem::exists(ply.string() + ".partial"));
    auto w2 = io::writePtx(ptx, {&s}, ctx);
    ASSERT_FALSE(w2.ok());
    EXPECT_EQ(w2.error().code, ErrorCode::Cancelled);
    EXPECT_FALSE(std::filesystem::exists(ptx));

    Scan broken = s;
    broken.cloud.intensity.pop_back();
    auto w3 = io::writePly(tmpPath("broken.ply"), broken);
    ASSERT_FALSE(w3.ok());
    EXPECT_EQ(w3.error().code, ErrorCode::InvalidArgument);
    EXPECT_NE(w3.error().message.find("broken.ply"), std::string::npos);
    auto w4 = io::writePtx(tmpPath("none.ptx"), {});
    ASSERT_FALSE(w4.ok());
    EXPECT_EQ(w4.error().code, ErrorCode::InvalidArgument);
    auto w5 = io::writePly(std::filesystem::path(SCANTAG_TEST_TMP), s);
    ASSERT_FALSE(w5.ok());
    EXPECT_EQ(w5.error().code, ErrorCode::IoError);
}
