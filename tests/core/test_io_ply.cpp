// PLY reader against real files (CloudCompare's binary output, Open3D's coloured mesh, PDAL's edge
// cases) and hand-built files covering big-endian data, every scalar type and list properties.
#include "test_io_common.h"

#include <cstring>
#include <limits>
#include <stop_token>

using namespace scantag;
using namespace scantag::testio;

TEST(PlyReader, CloudCompareBinaryFragmentsFromThreeDMatch) {
    auto r = io::readScanFile(sharedData("clouds/3dmatch-pair/cloud_bin_0.ply"));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "ply-binary-le");
    ASSERT_EQ(r->scans.size(), 1u);
    const Scan& s = r->scans[0];
    EXPECT_EQ(s.name, "cloud_bin_0");
    const Cloud& c = s.cloud;
    EXPECT_EQ(c.size(), 258342u); // "element vertex 258342"
    EXPECT_FALSE(c.hasIntensity() || c.hasRgb() || c.hasNormals() || c.isOrganised());
    EXPECT_TRUE(c.origin.isZero());
    // Floats come through bit for bit (values decoded independently with Python's struct).
    EXPECT_EQ(c.positions.front(), Eigen::Vector3f(0.0045344531536102295f, -0.7470409870147705f, 0.8090294599533081f));
    EXPECT_EQ(c.positions.back(), Eigen::Vector3f(-0.7989716529846191f, 0.12122046947479248f, 3.71455979347229f));
    const auto box = c.bounds();
    EXPECT_FLOAT_EQ(float(box.min().x()), -1.5549416542053223f);
    EXPECT_FLOAT_EQ(float(box.max().z()), 3.787652015686035f);

    auto r1 = io::readPly(sharedData("clouds/3dmatch-pair/cloud_bin_1.ply"));
    ASSERT_TRUE(r1.ok()) << r1.error().describe();
    EXPECT_EQ(r1->scans[0].cloud.size(), 268977u);
}

TEST(PlyReader, BinaryMeshWithNormalsColourAndFaceListsIsWalkedToTheEnd) {
    auto r = io::readPly(sharedData("clouds/open3d-fragments/frag_115.ply"));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    EXPECT_EQ(c.size(), 64365u);
    ASSERT_TRUE(c.hasNormals());
    ASSERT_TRUE(c.hasRgb());
    EXPECT_EQ(c.positions[0], Eigen::Vector3f(0.84765625f, 2.679497718811035f, 1.59765625f));
    EXPECT_EQ(c.normals[0], Eigen::Vector3f(-0.4354782998561859f, 0.4669536054134369f, -0.7696187496185303f));
    EXPECT_EQ(c.rgb[0], (Rgb8{120, 115, 114}));
    EXPECT_EQ(c.rgb.back(), (Rgb8{155, 142, 159}));
}

TEST(PlyReader, PdalEdgeCases) {
    {
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/simple_binary.ply"));
        ASSERT_TRUE(r.ok()) << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.size(), 3u);
        EXPECT_EQ(c.positions[0], Eigen::Vector3f(-1, 0, 0));
        EXPECT_EQ(c.positions[1], Eigen::Vector3f(0, 1, 0));
        EXPECT_EQ(c.positions[2], Eigen::Vector3f(1, 0, 0));
    }
    {
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/simple_text.ply")); // "ply " magic
        ASSERT_TRUE(r.ok()) << r.error().describe();
        EXPECT_EQ(r->format, "ply-ascii");
        ASSERT_EQ(r->scans[0].cloud.size(), 3u);
        EXPECT_EQ(r->scans[0].cloud.positions[2], Eigen::Vector3f(1, 0, 0));
    }
    {
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/mesh.ply")); // float64 + ASCII faces
        ASSERT_TRUE(r.ok()) << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.size(), 4u);
        EXPECT_EQ(c.pointD(3), Eigen::Vector3d(2, 2, 2));
    }
    {
        // float64 with 1234567890.12345: needs the origin offset to keep the decimals.
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/issue_2421.ply"));
        ASSERT_TRUE(r.ok()) << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.size(), 1u);
        EXPECT_FALSE(c.origin.isZero());
        EXPECT_NEAR(c.pointD(0).x(), 1.23457, 1e-6);
        EXPECT_NEAR(c.pointD(0).y(), 12345.6789, 1e-6);
        EXPECT_NEAR(c.pointD(0).z(), 1234567890.12345, 1e-5);
        EXPECT_FALSE(c.hasIntensity()); // the int32 'i' is an extra dimension, not intensity
    }
    {
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/text_extradim.ply"));
        ASSERT_TRUE(r.ok()) << r.error().describe();
        const Cloud& c = r->scans[0].cloud;
        ASSERT_EQ(c.size(), 1u);
        EXPECT_EQ(c.positions[0], Eigen::Vector3f(-2.64944f, -13.0955f, 0.00640115f));
        ASSERT_TRUE(c.hasNormals());
        EXPECT_EQ(c.normals[0], Eigen::Vector3f(-0.0237552f, -0.00902114f, 0.999665f));
        ASSERT_TRUE(c.hasRgb());
        EXPECT_EQ(c.rgb[0], (Rgb8{63, 200, 64})); // blue is a char here
    }
    for (const char* name : {"sized_dims.ply", "unsized_dims.ply"}) { // int8/char x, uint16/ushort y, no z
        auto r = io::readScanFile(sharedData(std::string("clouds/pdal-edgecases/") + name));
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_NE(r.error().message.find(std::string("PLY reader: ") + name + ": line 4: vertex element has no scalar 'z'"),
                  std::string::npos)
            << r.error().message;
    }
    {
        auto r = io::readScanFile(sharedData("clouds/pdal-edgecases/no_vertex.ply"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_EQ(r.error().message, "PLY reader: no_vertex.ply: header declares no 'vertex' element");
    }
}

namespace {

template <typename T>
void putBe(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    for (std::size_t i = sizeof(T); i-- > 0;) out += b[i]; // assumes a little-endian test host
}

} // namespace

TEST(PlyReader, BigEndianEveryTypeAndAListInsideTheVertexElement) {
    std::string b = "ply\r\nformat binary_big_endian 1.0\r\n"
                    "element vertex 2\r\n"
                    "property char flags\r\nproperty double x\r\nproperty float32 y\r\nproperty int z\r\n"
                    "property list uchar ushort extra\r\n"
                    "property ushort red\r\nproperty uint16 green\r\nproperty ushort blue\r\n"
                    "property uchar scalar_Intensity\r\n"
                    "property short s\r\nproperty uint u\r\nproperty int8 i8\r\n"
                    "element face 1\r\nproperty list uint8 int32 vertex_indices\r\nend_header\r\n";
    auto vertex = [&](std::int8_t flags, double x, float y, std::int32_t z, std::vector<std::uint16_t> extra, std::uint16_t red,
                      std::uint16_t green, std::uint16_t blue, std::uint8_t intensity) {
        putBe(b, flags);
        putBe(b, x);
        putBe(b, y);
        putBe(b, z);
        putBe(b, std::uint8_t(extra.size()));
        for (auto e : extra) putBe(b, e);
        putBe(b, red);
        putBe(b, green);
        putBe(b, blue);
        putBe(b, intensity);
        putBe(b, std::int16_t(-2));
        putBe(b, std::uint32_t(4000000000u));
        putBe(b, std::int8_t(-1));
    };
    vertex(-5, 1234567.125, -2.5f, 7, {1, 2, 3}, 65535, 0, 25700, 200);
    vertex(1, -0.5, 0.25f, -3, {}, 257, 514, 0, 0);
    putBe(b, std::uint8_t(3));
    for (std::int32_t i : {0, 1, 1}) putBe(b, i);
    const auto file = tmpPath("bigendian.ply");
    writeBytes(file, b);

    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "ply-binary-be");
    const Cloud& c = r->scans[0].cloud;
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.origin, Eigen::Vector3d(1234567, -3, 7)); // the first point, rounded
    EXPECT_EQ(c.pointD(0), Eigen::Vector3d(1234567.125, -2.5, 7));
    EXPECT_EQ(c.pointD(1), Eigen::Vector3d(-0.5, 0.25, -3));
    ASSERT_TRUE(c.hasRgb());
    EXPECT_EQ(c.rgb[0], (Rgb8{255, 0, 100})); // 16-bit channels scaled by 1/257
    EXPECT_EQ(c.rgb[1], (Rgb8{1, 2, 0}));
    ASSERT_TRUE(c.hasIntensity());
    EXPECT_EQ(c.intensity[0], 200.f);

    // The same file cut inside the face list, and with a vertex list count pointing past the end.
    writeBytes(file, b.substr(0, b.size() - 2));
    auto cut = io::readScanFile(file);
    ASSERT_FALSE(cut.ok());
    EXPECT_NE(cut.error().message.find("byte 455: file ends inside element 'face' record 1 of 1: list 'vertex_indices' claims 3 items of 4 bytes, only 10 bytes remain"), std::string::npos)
        << cut.error().message;
    std::string badList = b;
    badList[b.find("end_header\r\n") + 12 + 1 + 8 + 4 + 4] = char(250);
    writeBytes(file, badList);
    auto listErr = io::readScanFile(file);
    ASSERT_FALSE(listErr.ok());
    EXPECT_NE(listErr.error().message.find("list 'extra' claims 250 items"), std::string::npos) << listErr.error().message;
}

// Enough vertices for many chunks, so both decoding threads work: every finite vertex comes out in
// file order with its attributes, NaN vertices leave, far coordinates keep the first point's origin,
// big endian is swapped, and a load cancelled before it starts is cancelled.
TEST(PlyReader, ManyVerticesDecodedInFileOrderOnTwoThreads) {
    const std::size_t n = 60000;
    std::string b = "ply\nformat binary_big_endian 1.0\nelement vertex " + std::to_string(n) +
                    "\nproperty double x\nproperty double y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                    "property uchar blue\nproperty float intensity\nend_header\n";
    auto x = [](std::size_t i) { return 650000.0 + double(i) * 0.001; };
    for (std::size_t i = 0; i < n; ++i) {
        putBe(b, i % 7 == 3 ? std::numeric_limits<double>::quiet_NaN() : x(i));
        putBe(b, 5200000.0 - double(i % 100));
        putBe(b, float(i % 5));
        putBe(b, std::uint8_t(i % 256));
        putBe(b, std::uint8_t(255 - i % 256));
        putBe(b, std::uint8_t(i % 13));
        putBe(b, float(i % 50) / 50.0f);
    }
    const auto file = tmpPath("many.ply");
    writeBytes(file, b);
    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    ASSERT_EQ(c.size(), n - (n + 3) / 7);
    EXPECT_EQ(c.origin, Eigen::Vector3d(650000, 5200000, 0));
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 7 == 3) continue;
        const Eigen::Vector3d p = c.pointD(k);
        ASSERT_NEAR(p.x(), x(i), 1e-4) << i;
        ASSERT_NEAR(p.y(), 5200000.0 - double(i % 100), 1e-4) << i;
        ASSERT_EQ(p.z(), double(i % 5)) << i;
        ASSERT_EQ(c.rgb[k], (Rgb8{std::uint8_t(i % 256), std::uint8_t(255 - i % 256), std::uint8_t(i % 13)})) << i;
        ASSERT_EQ(c.intensity[k], float(i % 50) / 50.0f) << i;
        ++k;
    }
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    auto cancelled = io::readScanFile(file, ctx);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.error().code, ErrorCode::Cancelled);
}

TEST(PlyReader, AsciiWithCommentsListsAndNonFiniteVertices) {
    const auto file = tmpPath("ascii-mixed.PLY");
    writeBytes(file, "ply\ncomment hello\nformat ascii 1.0\nobj_info x\nelement vertex 3\n"
                     "property list uchar float junk\nproperty float x\nproperty float y\nproperty float z\n"
                     "property float intensity\nelement edge 1\nproperty int a\nproperty int b\nend_header\n"
                     "2 9 9 1.5 +2 3e0 0.75\n0 nan 1 1 0.5\n"
                     "1 7\t-1.5 -2 -3 0.25\n0 1\n");
    auto r = io::readScanFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Cloud& c = r->scans[0].cloud;
    ASSERT_EQ(c.size(), 2u); // the nan vertex is dropped
    EXPECT_EQ(c.positions[0], Eigen::Vector3f(1.5f, 2, 3));
    EXPECT_EQ(c.positions[1], Eigen::Vector3f(-1.5f, -2, -3));
    EXPECT_EQ(c.intensity[1], 0.25f);
}

TEST(PlyReader, HeaderErrorsNameFileAndLine) {
    struct Case {
        const char* name;
        std::string text;
        std::string expect;
    };
    const std::vector<Case> cases = {
        {"magic.ply", "plx\nformat ascii 1.0\nend_header\n", "magic.ply: line 1: missing 'ply' magic"},
        {"format.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 0\nend_header\n",
         "format.ply: line 2: unknown format 'binary_middle_endian'"},
        {"noformat.ply", "ply\nelement vertex 0\nproperty float x\nend_header\n", "noformat.ply: header has no format line"},
        {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "noend.ply: header has no end_header line"},
        {"type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
         "type.ply: line 4: unknown property type 'float128'"},
        {"keyword.ply", "ply\nformat ascii 1.0\nelephant vertex 1\nend_header\n", "keyword.ply: line 3: unknown header keyword 'elephant'"},
        {"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0123456789ab",
         "huge.ply: line 3: element 'vertex' declares 1000000000000 records of at least 12 bytes; with the elements before it that needs 12000000000000 bytes after the header, but only 12 follow"},
        {"grid.ply", "ply\nformat ascii 1.0\ncomment scantag_grid 100000 20000\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty int row\nproperty int col\nend_header\n1 2 3 0 0\n",
         "grid.ply: scantag_grid 100000 x 20000 has far more cells than the 1 vertices"},
        {"cell.ply", "ply\nformat ascii 1.0\ncomment scantag_grid 2 2\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty int row\nproperty int col\nend_header\n1 2 3 2 0\n",
         "cell.ply: line 11: element 'vertex' record 1 of 1: cell (2, 0) lies outside the 2 x 2 grid"},
        {"text.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n4 five 6\n",
         "text.ply: line 9: 'five' is not a number (element 'vertex' record 2 of 2, property 'y')"},
        {"truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int i\nend_header\n0123456789ab0123456789ab",
         "truncated.ply: line 7: element 'face' declares 1 records of at least 1 bytes; with the elements before it that needs 25 bytes after the header, but only 24 follow"},
    };
    for (const auto& c : cases) {
        const auto file = tmpPath(c.name);
        writeBytes(file, c.text);
        auto r = io::readScanFile(file);
        ASSERT_FALSE(r.ok()) << c.name;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile) << c.name;
        EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << c.name << ": " << r.error().message;
    }
}
