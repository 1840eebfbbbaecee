// The LAS reader against an outside implementation: tests/core/oracles/las_oracle.cjs decodes
// every LAS file in shared/data/las with the npm package @loaders.gl/las and we compare point
// count, bounds, first and last point, intensity and colour. Skipped when node or the package is
// missing (failed under CI=true). The package is looked for in $SCANTAG_NODE_MODULES, then <build>/oracles/las: a folder
// where `npm install @loaders.gl/las @loaders.gl/core` was run (never inside the source tree).
#include "test_io_las_common.h"
#include "tests/support/OracleRequired.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <sys/wait.h>

using namespace scantag;
using namespace scantag::testio;
using namespace scantag::testlas;

namespace {

struct CommandRun {
    int exitCode = -1;
    std::string out;
};

CommandRun runCommand(const std::string& cmd) {
    CommandRun r;
    std::FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int status = ::pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

TEST(LasOracle, AgreesWithLoadersGlOnEveryFileItReads) {
    if (runCommand("node --version 2>/dev/null").exitCode != 0) SCANTAG_ORACLE_MISSING("node is not installed");
    const fs::path root = sharedData("las");
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.path().extension() == ".las") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 30u);
    std::string roots = SCANTAG_LAS_ORACLE_DIR;
    if (const char* env = std::getenv("SCANTAG_NODE_MODULES")) roots = std::string(env) + ":" + roots;
    std::string cmd = "SCANTAG_NODE_MODULES=" + shellQuote(roots) + " node " + shellQuote(SCANTAG_LAS_ORACLE_SCRIPT);
    for (const auto& f : files) cmd += " " + shellQuote(f.string());
    const CommandRun run = runCommand(cmd + " 2>/dev/null");
    if (run.exitCode == 3) SCANTAG_ORACLE_MISSING("@loaders.gl/las not found in " << roots);
    ASSERT_EQ(run.exitCode, 0) << run.out;

    // We refuse bad_vlr_count.las (its third VLR overlaps the points); loaders.gl ignores VLRs.
    const std::set<std::string> weRefuse = {"bad_vlr_count.las"};
    std::size_t compared = 0;
    std::istringstream lines(run.out);
    for (std::string line; std::getline(lines, line);) {
        const auto j = nlohmann::json::parse(line);
        const fs::path file = j.at("file").get<std::string>();
        const std::string name = file.filename().string();
        SCOPED_TRACE(name);
        auto ours = io::readLas(file);
        if (j.contains("error")) continue; // outside what loaders.gl reads (1.4, PF4+, broken headers)
        if (weRefuse.count(name)) {
            EXPECT_FALSE(ours.ok());
            continue;
        }
        ASSERT_TRUE(ours.ok()) << ours.error().message;
        const Cloud& c = ours->scans.front().cloud;
        ASSERT_EQ(c.size(), j.at("count").get<std::size_t>());
        ++compared;
        if (c.empty()) continue;
        const auto b = c.bounds();
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(b.min()[k], j["min"][k].get<double>(), 1e-3);
            EXPECT_NEAR(b.max()[k], j["max"][k].get<double>(), 1e-3);
            EXPECT_NEAR(c.pointD(0)[k], j["first"][k].get<double>(), 1e-3);
            EXPECT_NEAR(c.pointD(c.size() - 1)[k], j["last"][k].get<double>(), 1e-3);
        }
        EXPECT_FLOAT_EQ(c.intensity.front(), j["firstIntensity"].get<float>() / 65535.0f);
        EXPECT_FLOAT_EQ(c.intensity.back(), j["lastIntensity"].get<float>() / 65535.0f);
        EXPECT_EQ(c.hasRgb(), !j["firstRgb"].is_null());
        if (c.hasRgb()) {
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(int(c.rgb.front()[k]), j["firstRgb"][k].get<int>());
                EXPECT_EQ(int(c.rgb.back()[k]), j["lastRgb"][k].get<int>());
            }
        }
    }
    // 27 of the files are LAS <= 1.3 with formats 0-3, which loaders.gl reads.
    EXPECT_GE(compared, 25u);
}
