// Open3D as an outside oracle: same files, independent decoder. Compares counts, bounds and the
// first/last points. Skipped when Debian's python3-open3d is not installed
// (failed under CI=true).
#include "test_io_common.h"
#include "tests/support/OracleRequired.h"

#include "core/io/AsciiIO.h"
#include "core/io/PcdIO.h"

#include <cstdio>
#include <map>
#include <sstream>

namespace scantag::testio {
namespace {

constexpr const char* kPython = "/usr/bin/python3"; // Debian's python, where python3-open3d installs

struct Summary {
    std::size_t count = 0;
    double v[12] = {}; // min xyz, max xyz, first xyz, last xyz
};

bool open3dAvailable() {
    const std::string cmd = std::string(kPython) + " -c 'import open3d' >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}

std::map<std::string, Summary> runOracle(const std::vector<fs::path>& files) {
    std::string cmd = std::string(kPython) + " " + SCANTAG_PCD_ORACLE_SCRIPT;
    for (const auto& f : files) cmd += " '" + f.string() + "'";
    cmd += " 2>/dev/null";
    std::map<std::string, Summary> out;
    std::FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return out;
    std::string text;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) text.append(buf, n);
    pclose(pipe);
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream ls(line);
        std::string path;
        Summary s;
        ls >> path >> s.count;
        for (double& v : s.v) ls >> v;
        out[path] = s;
    }
    return out;
}

void compare(const Cloud& c, const Summary& s, const std::string& name) {
    ASSERT_EQ(c.size(), s.count) << name;
    if (c.empty()) return;
    const auto b = c.bounds();
    const Eigen::Vector3d got[4] = {b.min(), b.max(), c.pointD(0), c.pointD(c.size() - 1)};
    for (int k = 0; k < 4; ++k)
        for (int a = 0; a < 3; ++a) {
            const double want = s.v[3 * k + a];
            // Float positions relative to the origin: 1e-6 relative to the coordinate's size.
            EXPECT_NEAR(got[k][a], want, 1e-5 + 1e-6 * std::abs(want)) << name << " value " << k << " axis " << a;
        }
}

TEST(PcdAsciiOracle, Open3dAgreesOnPcdPtsXyz) {
    if (!open3dAvailable()) SCANTAG_ORACLE_MISSING("python3-open3d not installed (installer/bootstrap.sh installs it)");
    std::vector<fs::path> pcds;
    for (const char* dir : {"pcl-room-scans", "pcl-office-kinect", "pcl-pairwise-kinect", "pcl-facade-openings", "open3d-fragments"})
        for (const auto& e : fs::directory_iterator(sharedData(std::string("clouds/") + dir)))
            if (e.path().extension() == ".pcd") pcds.push_back(e.path());
    ASSERT_GE(pcds.size(), 18u);
    // Open3D stops PTS at the count line's number; bunny_8.pts declares 8 and holds 9, so it is left out.
    std::vector<fs::path> texts{sharedData("clouds/pdal-edgecases/autzen.pts"), sharedData("clouds/pdal-edgecases/test.pts")};
    // An XYZ file of our own (Open3D's .xyz is "x y z" per line).
    const fs::path xyz = tmpPath("oracle.xyz");
    {
        std::string t;
        for (int i = 0; i < 5000; ++i)
            t += std::to_string(1000.25 + i * 0.125) + " " + std::to_string(-3.5 + (i % 71) * 0.01) + " " + std::to_string((i * 37) % 1000 * 0.001) + "\n";
        writeBytes(xyz, t);
    }
    texts.push_back(xyz);
    std::vector<fs::path> all = pcds;
    all.insert(all.end(), texts.begin(), texts.end());
    const auto oracle = runOracle(all);
    ASSERT_EQ(oracle.size(), all.size()) << "the oracle script printed too few lines";
    for (const auto& f : pcds) {
        auto r = io::readPcd(f);
        ASSERT_TRUE(r.ok()) << r.error().describe();
        compare(r->scans[0].cloud, oracle.at(f.string()), f.filename().string());
    }
    for (const auto& f : texts) {
        auto r = io::readAsciiPoints(f);
        ASSERT_TRUE(r.ok()) << r.error().describe();
        compare(r->scans[0].cloud, oracle.at(f.string()), f.filename().string());
    }
}

} // namespace
} // namespace scantag::testio
