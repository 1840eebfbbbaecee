// Cross-check against an independent decoder: web-e57 (the Rust "e57" crate as WebAssembly) run
// by tests/core/oracles/e57_oracle.mjs. Runs when `node` and the package are present
// (npm install --prefix <build>/oracles/e57 web-e57@1.2.0, or the environment variable
// SCANTAG_E57_ORACLE_DIR naming such a prefix); skipped otherwise, failed under CI=true. The oracle writes world coordinates (pose applied) of all scans.
#include "core/io/E57IO.h"
#include "test_io_common.h"
#include "tests/support/OracleRequired.h"
#include "test_io_e57_rotated.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace scantag::testio {
namespace {

std::string nodePath() {
    if (const char* p = std::getenv("SCANTAG_E57_ORACLE_DIR"); p && *p) return (fs::path(p) / "node_modules").string();
    return (fs::path(SCANTAG_E57_ORACLE_DIR) / "node_modules").string();
}

bool oracleAvailable(std::string& why) {
    if (std::system("command -v node >/dev/null 2>&1") != 0) {
        why = "node not installed";
        return false;
    }
    if (!fs::exists(fs::path(nodePath()) / "web-e57" / "e57.js")) {
        why = "web-e57 not installed (npm install --prefix " SCANTAG_E57_ORACLE_DIR " web-e57@1.2.0)";
        return false;
    }
    return true;
}

nlohmann::json runOracle(const fs::path& file) {
    const std::string cmd = "NODE_PATH='" + nodePath() + "' node --no-warnings --experimental-wasm-modules '" +
                            std::string(SCANTAG_E57_ORACLE_SCRIPT) + "' '" + file.string() + "' 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), &pclose);
    if (!pipe) return {};
    std::string out;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), pipe.get())) out += buf.data();
    return nlohmann::json::parse(out, nullptr, false);
}

TEST(E57Oracle, CountsBoundsAndEndPointsAgreeWithWebE57) {
    std::string why;
    if (!oracleAvailable(why)) SCANTAG_ORACLE_MISSING(why);
    const char* files[] = {"pye57/pumpAVisualReferenceImage.e57", "cry-inc/bunnyInt19.e57",  "cry-inc/bunnyFloat.e57",
                           "cry-inc/tinyCartesianFloatRgb.e57",   "cry-inc/tiny_spherical.e57", "pdal/A_B.e57",
                           "pdal/A_B_different_dims.e57",         "pye57/translationWithoutRotation.e57",
                           "libe57format-testdata/ColouredCubeFloat.e57"};
    std::vector<fs::path> paths;
    for (const char* rel : files) paths.push_back(sharedData(std::string("e57/") + rel));
    // No shared file has a rotated scan pose; this real one with a rotation added shows web-e57
    // and we turn the points the same way (test_io_e57_rotated.h).
    paths.push_back(rotatedPoseE57());
    for (const fs::path& f : paths) {
        SCOPED_TRACE(f.string());
        const nlohmann::json o = runOracle(f);
        ASSERT_TRUE(o.is_object() && o.contains("count")) << o.dump();
        auto r = io::readE57(f);
        ASSERT_TRUE(r.ok()) << r.error().describe();
        std::size_t count = 0;
        Eigen::AlignedBox3d world;
        Eigen::Vector3d first = Eigen::Vector3d::Constant(NAN), last = first;
        for (const Scan& s : r->scans)
            for (std::size_t i = 0; i < s.cloud.size(); ++i) {
                const Eigen::Vector3d p = s.worldFromScan * s.cloud.pointD(i);
                world.extend(p);
                if (count == 0) first = p;
                last = p;
                ++count;
            }
        ASSERT_EQ(count, o["count"].get<std::size_t>());
        // Float-relative positions: allow a float step at the data's magnitude.
        const double tol = 1e-6 * std::max(1.0, world.max().cwiseAbs().maxCoeff());
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(world.min()[k], o["min"][k].get<double>(), tol) << k;
            EXPECT_NEAR(world.max()[k], o["max"][k].get<double>(), tol) << k;
            EXPECT_NEAR(first[k], o["first"][k].get<double>(), tol) << k;
            EXPECT_NEAR(last[k], o["last"][k].get<double>(), tol) << k;
        }
    }
}

} // namespace
} // namespace scantag::testio
