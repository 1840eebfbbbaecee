// scantag-cli edit MODEL --apply corrections.json on a hand-made model.json (no detection, so it is
// fast): the written structure is what core's applyCorrections makes of it (the code the GUI's undo
// steps call), paths still resolve from a new folder, keys of newer stages survive, and a bad or
// malformed file is refused whole with one line naming it, leaving model.json as it was.
#include "RunProcess.h"

#include "../widgets/HandMadeRoom.h"

#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "core/model/StructureJson.h"
#include "core/project/ProjectStore.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using scantag::testing::runProcess;
namespace fs = std::filesystem;
namespace m = scantag::model;

namespace {

const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";
const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "cli-corrections";

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeText(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

// A room as `detect` would write it: one scan beside it, label images named, and an "objects" key
// from a stage this reader does not know.
fs::path writeRoom(const std::string& name) {
    const fs::path dir = kTmp / name;
    fs::remove_all(dir);
    m::Model model;
    model.scans.push_back({"scan_00", "scan_00.ply", 3, std::nullopt});
    model.structure = scantag::testing::handMadeRoomWithMoldings();
    for (auto& w : model.structure->walls) {
        model.structure->labelImages[w.id] = "structure/" + w.id + "_labels.png";
        w.labels = {};
    }
    auto j = nlohmann::json::parse(m::toJson(model));
    j["objects"] = nlohmann::json::array({{{"id", "T1"}, {"type", "table"}}});
    writeText(dir / "model.json", j.dump(2));
    writeText(dir / "scan_00.ply", "");
    return dir / "model.json";
}

std::vector<m::Correction> fixes() {
    return {m::EditOpening{"O1", 2.0, 2.9, 0.0, 2.1}, m::SplitWall{"W3", 1.5}, m::DeleteMolding{"M4"}, m::MergeWalls{"W3.1", "W3.2"}};
}

std::string structureOf(const fs::path& modelFile) {
    auto read = m::readModelFile(modelFile);
    if (!read || !read->structure) return "unreadable";
    read->structure->labelImages.clear();
    return m::detail::structureToJson(*read->structure).dump();
}

} // namespace

TEST(CliEdit, WritesWhatCoreMakesOfTheCorrectionsFromAnotherFolder) {
    const fs::path in = writeRoom("edit");
    const fs::path fix = kTmp / "edit" / "fix.json";
    writeText(fix, m::toCorrectionsJson(fixes()));
    const fs::path out = kTmp / "edit" / "elsewhere" / "deeper" / "model.json";
    auto r = runProcess(kCli, {"edit", in.string(), "--apply", fix.string(), "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("4 corrections"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("walls 4 -> 4"), std::string::npos) << r.out; // split, then merged back

    auto expected = m::readModelFile(in);
    ASSERT_TRUE(expected);
    ASSERT_TRUE(m::applyCorrections(*expected, fixes(), "fix.json"));
    expected->structure->labelImages.clear();
    EXPECT_EQ(structureOf(out), m::detail::structureToJson(*expected->structure).dump());

    auto written = m::readModelFile(out);
    ASSERT_TRUE(written) << written.error().message;
    EXPECT_TRUE(written->problems.empty());
    // Paths were rebased, so they still name the files beside the input.
    EXPECT_TRUE(fs::equivalent(m::resolveScanFile(out, written->scans[0]), in.parent_path() / "scan_00.ply"));
    const auto& images = written->structure->labelImages;
    ASSERT_TRUE(images.count("W1"));
    EXPECT_EQ(fs::weakly_canonical(m::resolveModelPath(out, images.at("W1"))),
              fs::weakly_canonical(in.parent_path() / "structure" / "W1_labels.png"));
    EXPECT_FALSE(images.count("W3")) << "a merged wall has a new image, which edit does not draw";
    EXPECT_NE(r.err.find("no label image for W3.1+W3.2"), std::string::npos) << r.err;
    // A newer stage's key is kept as it was.
    const auto j = nlohmann::json::parse(readText(out));
    EXPECT_EQ(j["objects"][0]["type"], "table");

    // Without --out, in place.
    r = runProcess(kCli, {"edit", in.string(), "--apply", fix.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(structureOf(in), structureOf(out));
}

TEST(CliEdit, ABadOrMalformedFileIsRefusedWholeAndModelJsonIsKept) {
    const fs::path in = writeRoom("bad");
    const std::string before = readText(in);
    const fs::path out = kTmp / "bad" / "out" / "model.json";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        // Two good operations, then a rectangle outside its wall: nothing is written.
        {m::toCorrectionsJson(std::vector<m::Correction>{m::SplitWall{"W3", 1.5}, m::DeleteMolding{"M4"},
                                                          m::EditOpening{"O1", 3.5, 4.5, 0.0, 2.0}}),
         "fix.json: corrections[2] (Edit opening O1 (1.00 x 2.00 m)): opening O1: 3.50..4.50 m does not fit along wall W1"},
        {m::toCorrectionsJson(std::vector<m::Correction>{m::DeleteWall{"W1"}, m::DeleteOpening{"O7"}}),
         "fix.json: corrections[1] (Delete opening O7): no opening O7"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "delete-wall", "element": "W1"}, {"op": "paint-wall"}]})",
         "fix.json: corrections[1]: unknown op \"paint-wall\""},
        {"{\"schema\": \"scantag.corrections/1\", \"corrections\": [", "fix.json: not JSON"},
    };
    for (const auto& c : cases) {
        const fs::path fix = kTmp / "bad" / "fix.json";
        writeText(fix, c.text);
        auto r = runProcess(kCli, {"edit", in.string(), "--apply", fix.string(), "--out", out.string()});
        EXPECT_EQ(r.exitCode, 1) << c.text;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out));
        r = runProcess(kCli, {"edit", in.string(), "--apply", fix.string()});
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_EQ(readText(in), before) << "refused in place, yet model.json changed";
    }
    // A model without a structure section has nothing to correct.
    m::Model bare;
    bare.scans.push_back({"scan_00", "scan_00.ply", 3, std::nullopt});
    writeText(kTmp / "bad" / "bare" / "model.json", m::toJson(bare));
    writeText(kTmp / "bad" / "fix.json", m::toCorrectionsJson(fixes()));
    auto r = runProcess(kCli, {"edit", (kTmp / "bad" / "bare").string(), "--apply", (kTmp / "bad" / "fix.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no structure section"), std::string::npos) << r.err;
    r = runProcess(kCli, {"edit", in.string(), "--apply", (kTmp / "bad" / "none.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("none.json: no such file"), std::string::npos) << r.err;
}

// The corrections the GUI saved in a project replay from the project itself: records of other parts
// are left out, and a record that does not parse refuses the project, naming the record.
TEST(CliEdit, AppliesTheCorrectionsAProjectStores) {
    const fs::path in = writeRoom("project");
    scantag::project::ProjectContent content;
    std::int64_t id = 1;
    content.corrections.push_back({id++, 0, "accept-object", R"({"object":"T1"})"}); // a later part's record
    for (const auto& c : fixes()) content.corrections.push_back({id++, 0, std::string(m::typeOf(c)), m::recordJson(c)});
    const fs::path project = kTmp / "project" / "site.stproj";
    ASSERT_TRUE(scantag::project::saveProject(project, content));
    const fs::path fix = kTmp / "project" / "fix.json";
    writeText(fix, m::toCorrectionsJson(fixes()));
    const fs::path a = kTmp / "project" / "a" / "model.json", b = kTmp / "project" / "b" / "model.json";
    auto r = runProcess(kCli, {"edit", in.string(), "--apply", project.string(), "--out", a.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("4 corrections from"), std::string::npos) << r.out;
    r = runProcess(kCli, {"edit", in.string(), "--apply", fix.string(), "--out", b.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(structureOf(a), structureOf(b));

    content.corrections.push_back({id, 0, "split-wall", R"({"element":"W1"})"});
    const fs::path broken = kTmp / "project" / "broken.stproj";
    ASSERT_TRUE(scantag::project::saveProject(broken, content));
    r = runProcess(kCli, {"edit", in.string(), "--apply", broken.string(), "--out", (kTmp / "project" / "c" / "model.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("broken.stproj: correction record " + std::to_string(id) + ": split-wall: split_at_m"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(kTmp / "project" / "c"));
}
