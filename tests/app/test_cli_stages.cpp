// scantag-cli run's stages on a room written by scantag-sim: every stage runs by default, --stages
// chooses, a stage that does not run says why in one line while the others still write model.json,
// an unregistered scan is left out of detection (never merged at the identity pose), and
// --corrections replays an operator's corrections as `edit` does.
#include "RunProcess.h"

#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "core/model/StructureJson.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using scantag::testing::ProcessResult;
using scantag::testing::runProcess;
namespace fs = std::filesystem;
namespace m = scantag::model;

namespace {

const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const std::string kSim = std::string(SCANTAG_BIN_DIR) + "/scantag-sim";
const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "cli-stages";

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

// The sample's room (cmake/SampleProject.cmake's simulator arguments, coarser), one per test:
// CTest runs each test as its own process, possibly in parallel.
const fs::path& room() {
    static const fs::path dir = [] {
        const fs::path d = kTmp / testName() / "room";
        fs::remove_all(d);
        auto s = runProcess(kSim, {"--out", d.string(), "--seed", "2012", "--layout", "L", "--scans", "3", "--step-deg", "0.2", "--formats",
                                   "ply", "--quiet"});
        if (s.exitCode != 0) throw std::runtime_error("scantag-sim failed: " + s.err);
        return d;
    }();
    return dir;
}

fs::path out(const std::string& name) {
    const fs::path d = kTmp / testName() / name;
    fs::remove_all(d);
    return d;
}

// `run` on scans 00..n-1 of the room with `extra` arguments.
ProcessResult run(int n, std::vector<std::string> extra) {
    std::vector<std::string> a{"run"};
    for (int i = 0; i < n; ++i) a.push_back((room() / ("scan_0" + std::to_string(i) + ".ply")).string());
    a.insert(a.end(), extra.begin(), extra.end());
    return runProcess(kCli, a);
}

std::string structureOf(const fs::path& dir) {
    auto read = m::readModelFile(dir);
    if (!read || !read->structure) return "no structure";
    read->structure->labelImages.clear();
    return m::detail::structureToJson(*read->structure).dump();
}

void writeText(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

} // namespace

TEST(CliStages, EveryStageRunsByDefaultAndDetectIsKeptForOlderScripts) {
    const std::string picks = (room() / "picks.csv").string(), tags = (room() / "tags.csv").string();
    const fs::path plain = out("default"), flagged = out("flag");
    auto r = run(3, {"--picks", picks, "--tags", tags, "--out", plain.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("structure: floor"), std::string::npos) << r.out;
    auto model = m::readModelFile(plain);
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_TRUE(model->registration);
    ASSERT_TRUE(model->structure);
    EXPECT_GE(model->structure->walls.size(), 6u);
    EXPECT_TRUE(fs::is_regular_file(plain / "structure" / "W1_labels.png"));
    // --detect (as cmake/SampleProject.cmake still says) gives the same model.
    auto f = run(3, {"--picks", picks, "--tags", tags, "--detect", "--out", flagged.string()});
    ASSERT_EQ(f.exitCode, 0) << f.err;
    EXPECT_EQ(structureOf(flagged), structureOf(plain));
}

TEST(CliStages, StagesChooseAndAStageThatDoesNotRunSaysWhyInOneLine) {
    const std::string picks = (room() / "picks.csv").string();
    // Import alone: the picks are not used, and the run says so.
    const fs::path a = out("import");
    auto r = run(3, {"--picks", picks, "--stages", "import", "--out", a.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("run: register: not run: not in --stages"), std::string::npos) << r.err;
    auto model = m::readModelFile(a);
    ASSERT_TRUE(model);
    EXPECT_FALSE(model->registration);
    EXPECT_FALSE(model->structure);
    EXPECT_FALSE(fs::exists(a / "structure"));
    // Registration asked for without picks: it says why, the import is still written, exit 1.
    const fs::path b = out("register");
    r = run(2, {"--stages", "import,register", "--out", b.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("run: register: not run: no --picks given"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    model = m::readModelFile(b);
    ASSERT_TRUE(model) << "the import stage's result was not written";
    EXPECT_EQ(model->scans.size(), 2u);
    // Bad picks: registration fails, detection still runs on the reference scan alone.
    const fs::path bad = kTmp / testName() / "bad_picks.csv";
    writeText(bad, "target,scan,x_m,y_m,z_m\nT1,scan_00,oops,0,0\n");
    const fs::path c = out("badpicks");
    r = run(2, {"--picks", bad.string(), "--out", c.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("run: register: not run: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad_picks.csv: line 2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run: detect: scan 'scan_01' left out"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_regular_file(c / "model.json"));
    // Usage errors, before any stage: one line each.
    r = run(1, {"--stages", "import,fit", "--out", out("x").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--stages: unknown stage 'fit' (import, register, detect)"), std::string::npos) << r.err;
    r = run(1, {"--stages", "import", "--corrections", bad.string(), "--out", out("x").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--corrections: needs the detect stage"), std::string::npos) << r.err;
}

TEST(CliStages, AnUnregisteredScanIsLeftOutOfDetectionNotMergedAtTheIdentity) {
    // Picks without scan_02: it cannot be registered.
    std::ifstream in(room() / "picks.csv");
    std::string line, kept;
    while (std::getline(in, line))
        if (line.find("scan_02") == std::string::npos) kept += line + "\n";
    const fs::path picks = kTmp / testName() / "picks_01.csv";
    writeText(picks, kept);
    const fs::path three = out("three"), two = out("two");
    auto r = run(3, {"--picks", picks.string(), "--out", three.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("run: detect: scan 'scan_02' left out: "), std::string::npos) << r.err;
    auto model = m::readModelFile(three);
    ASSERT_TRUE(model && model->registration);
    ASSERT_EQ(model->registration->scans.size(), 3u);
    EXPECT_TRUE(model->registration->scans[1].registered);
    EXPECT_FALSE(model->registration->scans[2].registered);
    // Detection saw exactly what a run without scan_02 sees.
    auto t = run(2, {"--picks", picks.string(), "--out", two.string()});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    ASSERT_NE(structureOf(two), "no structure");
    EXPECT_EQ(structureOf(three), structureOf(two));
}

TEST(CliStages, CorrectionsReplayInRunAsInEdit) {
    const std::string picks = (room() / "picks.csv").string();
    const fs::path detected = out("detected"), corrected = out("corrected"), edited = out("edited");
    auto r = run(3, {"--picks", picks, "--out", detected.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto model = m::readModelFile(detected);
    ASSERT_TRUE(model && model->structure);
    const auto& s = *model->structure;
    // An opening widened by 2 cm on each side, a plain wall split in the middle, a molding deleted.
    std::vector<m::Correction> list;
    ASSERT_FALSE(s.openings.empty());
    const auto& o = s.openings.front();
    list.push_back(m::EditOpening{o.id, o.u0 - 0.02, o.u1 + 0.02, o.z0, o.z1});
    std::string plainWall;
    for (const auto& w : s.walls)
        if (std::none_of(s.openings.begin(), s.openings.end(), [&](const auto& x) { return x.wall == w.id; }) && m::wallLengthM(w) > 1)
            plainWall = w.id;
    ASSERT_FALSE(plainWall.empty());
    list.push_back(m::SplitWall{plainWall, 0.5 * m::wallLengthM(*m::findWall(s, plainWall))});
    if (!s.moldings.empty()) list.push_back(m::DeleteMolding{s.moldings.back().id});
    const fs::path fix = kTmp / testName() / "fix.json";
    writeText(fix, m::toCorrectionsJson(list));

    r = run(3, {"--picks", picks, "--corrections", fix.string(), "--out", corrected.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("corrections: " + std::to_string(list.size()) + " applied"), std::string::npos) << r.out;
    // The pieces of the split wall have label images of their own, cut from the detected one.
    EXPECT_TRUE(fs::is_regular_file(corrected / "structure" / (plainWall + ".1_labels.png")));
    EXPECT_FALSE(fs::exists(corrected / "structure" / (plainWall + "_labels.png")));
    auto e = runProcess(kCli, {"edit", (detected / "model.json").string(), "--apply", fix.string(), "--out", (edited / "model.json").string()});
    ASSERT_EQ(e.exitCode, 0) << e.err;
    EXPECT_EQ(structureOf(corrected), structureOf(edited));
    EXPECT_NE(structureOf(corrected), structureOf(detected));

    // Corrections that do not apply: the structure stage does not run, the others still write.
    writeText(fix, m::toCorrectionsJson(std::vector<m::Correction>{m::DeleteWall{"W99"}}));
    const fs::path refused = out("refused");
    r = run(3, {"--picks", picks, "--corrections", fix.string(), "--out", refused.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("run: detect: not run: " + fix.string() + ": corrections[0] (Delete wall W99): no wall W99"), std::string::npos)
        << r.err;
    model = m::readModelFile(refused);
    ASSERT_TRUE(model);
    EXPECT_TRUE(model->registration);
    EXPECT_FALSE(model->structure);
}
