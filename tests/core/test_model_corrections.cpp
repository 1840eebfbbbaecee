// Corrections in core (core/model/Corrections.h) on a hand-made room with known geometry: each
// operation applied to a model, the JSON forms (corrections.json and the project record) round
// trip, a list is all or nothing with an error naming the file, the entry and the problem, and a
// malformed corrections.json is refused whole.
#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "core/model/StructureJson.h"

#include "../widgets/HandMadeRoom.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace scantag;
using namespace scantag::model;

namespace {

Model roomModel() {
    Model m;
    m.scans.push_back({"scan_00", "scan_00.ply", 3, std::nullopt});
    m.structure = scantag::testing::handMadeRoomWithMoldings();
    return m;
}

std::string structureJson(const Model& m) { return detail::structureToJson(*m.structure).dump(); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// One of each operation, in an order where each applies to the result of the ones before.
std::vector<Correction> oneOfEach() {
    return {EditOpening{"O1", 2.0, 2.9, 0.0, 2.1}, SplitWall{"W3", 1.5},    MergeWalls{"W3.1", "W3.2"},
            DeleteMolding{"M4"},                   DeleteOpening{"O1"},    DeleteWall{"W2"}};
}

} // namespace

TEST(Corrections, EachOperationChangesTheModel) {
    Model m = roomModel();
    // A door moved along its wall: the architrave follows, the skirting is cleared from the new
    // frame (M3 trimmed, keeping its tag), and nothing else moves.
    ASSERT_TRUE(applyCorrection(m, EditOpening{"O1", 2.0, 2.9, 0.0, 2.1}));
    const auto& s = *m.structure;
    EXPECT_NEAR(findOpening(s, "O1")->u0, 2.0, 1e-12);
    EXPECT_NEAR(findMolding(s, "M1")->u0, 1.92, 1e-12);
    EXPECT_NEAR(findMolding(s, "M3")->u0, 2.98, 1e-12);
    EXPECT_FALSE(findMolding(s, "M3")->tag.empty());
    // A split gives two walls in place, the skirting across the cut becomes two untagged runs (cutRun).
    ASSERT_TRUE(applyCorrection(m, SplitWall{"W3", 1.5}));
    ASSERT_TRUE(findWall(s, "W3.1") && findWall(s, "W3.2"));
    EXPECT_EQ(findWall(s, "W3"), nullptr);
    ASSERT_TRUE(findMolding(s, "M5.1") && findMolding(s, "M5.2"));
    EXPECT_TRUE(findMolding(s, "M5.1")->tag.empty());
    EXPECT_NEAR(wallLengthM(*findWall(s, "W3.1")), 1.5, 1e-12);
    ASSERT_TRUE(applyCorrection(m, MergeWalls{"W3.1", "W3.2"}));
    ASSERT_NE(findWall(s, "W3.1+W3.2"), nullptr);
    EXPECT_NEAR(wallLengthM(*findWall(s, "W3.1+W3.2")), 4.0, 1e-9);
    ASSERT_TRUE(applyCorrection(m, DeleteMolding{"M4"}));
    EXPECT_EQ(findMolding(s, "M4"), nullptr);
    ASSERT_TRUE(applyCorrection(m, DeleteOpening{"O1"}));
    EXPECT_EQ(findOpening(s, "O1"), nullptr);
    EXPECT_EQ(findMolding(s, "M1"), nullptr); // its architrave went with it
    ASSERT_TRUE(applyCorrection(m, DeleteWall{"W1"}));
    EXPECT_EQ(findWall(s, "W1"), nullptr);
    for (const auto& g : s.moldings) EXPECT_NE(g.wall, "W1") << g.id;
    EXPECT_EQ(m.scans.size(), 1u); // a structure correction leaves the rest of the model alone
}

TEST(Corrections, AListAppliesAsItsOperationsOneByOne) {
    Model stepwise = roomModel(), whole = roomModel();
    const auto list = oneOfEach();
    for (const auto& c : list) ASSERT_TRUE(applyCorrection(stepwise, c)) << describe(c);
    ASSERT_TRUE(applyCorrections(whole, list, "fix.json"));
    EXPECT_EQ(structureJson(whole), structureJson(stepwise));
}

TEST(Corrections, ABadOperationRefusesTheWholeListNamingFileEntryAndProblem) {
    const Model before = roomModel();
    Model m = before;
    // Three good ones, then a rectangle past the end of its 4 m wall, then one more good one.
    std::vector<Correction> list = {SplitWall{"W3", 1.5}, DeleteMolding{"M4"}, DeleteOpening{"O1"}, DeleteWall{"W9"}};
    auto st = applyCorrections(m, list, "fix.json");
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, ErrorCode::InvalidArgument);
    EXPECT_TRUE(has(st.error().message, "fix.json: corrections[3] (Delete wall W9): no wall W9")) << st.error().message;
    EXPECT_EQ(structureJson(m), structureJson(before)); // untouched, though three had applied

    list = {SplitWall{"W3", 1.5}, EditOpening{"O1", 3.5, 4.5, 0.0, 2.0}};
    st = applyCorrections(m, list, "fix.json");
    ASSERT_FALSE(st);
    EXPECT_TRUE(has(st.error().message, "corrections[1]")) << st.error().message;
    EXPECT_TRUE(has(st.error().message, "does not fit along wall W1")) << st.error().message;
    EXPECT_EQ(structureJson(m), structureJson(before));

    // One at a time: the same refusal, with the part named, and nothing changed.
    auto one = applyCorrection(m, SplitWall{"W1", 1.5});
    ASSERT_FALSE(one);
    EXPECT_TRUE(has(one.error().message, "structure correction: split point 1.50 m of wall W1 lies inside opening O1")) << one.error().message;
    EXPECT_FALSE(checkCorrection(m, MergeWalls{"W1", "W1"}));
    EXPECT_EQ(structureJson(m), structureJson(before));

    Model empty;
    auto none = applyCorrection(empty, DeleteWall{"W1"});
    ASSERT_FALSE(none);
    EXPECT_TRUE(has(none.error().message, "no structure section")) << none.error().message;
}

TEST(Corrections, CorrectionsJsonAndProjectRecordsRoundTrip) {
    const auto list = oneOfEach();
    const std::string text = toCorrectionsJson(list);
    EXPECT_TRUE(has(text, "\"schema\": \"scantag.corrections/1\"")) << text;
    EXPECT_TRUE(has(text, "\"op\": \"split-wall\"")) << text;
    auto back = parseCorrectionsJson(text, "fix.json");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, list);
    EXPECT_EQ(toCorrectionsJson(*back), text);
    for (const auto& c : list) {
        auto r = fromRecord(typeOf(c), recordJson(c));
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_EQ(*r, c);
        EXPECT_EQ(partOf(c), "structure");
        EXPECT_EQ(partOfType(typeOf(c)), "structure");
    }
    // The record form is the one projects have always stored.
    EXPECT_EQ(recordJson(SplitWall{"W3", 1.2}), R"({"element":"W3","split_at_m":1.2})");
    EXPECT_EQ(recordJson(EditOpening{"O1", 1, 2, 0, 2.1}), R"({"element":"O1","u_m":[1.0,2.0],"z_m":[0.0,2.1]})");
    EXPECT_EQ(subjectOf(MergeWalls{"W1", "W2"}), "W1");
    EXPECT_EQ(partOfType("accept-object"), "");
    // Replayed from the parsed file, the model is the one the list made.
    Model a = roomModel(), b = roomModel();
    ASSERT_TRUE(applyCorrections(a, list, "a"));
    ASSERT_TRUE(applyCorrections(b, *back, "b"));
    EXPECT_EQ(structureJson(a), structureJson(b));
}

TEST(Corrections, AMalformedFileIsRefusedWholeNamingTheEntry) {
    struct Case {
        const char* text;
        const char* expect;
    };
    const Case cases[] = {
        {"{", "fix.json: not JSON"},
        {"[]", "fix.json: expected a JSON object"},
        {R"({"corrections": []})", "fix.json: no \"schema\""},
        {R"({"schema": "scantag.model/1", "corrections": []})", "is not scantag.corrections/1"},
        {R"({"schema": "scantag.corrections/1"})", "\"corrections\" must be an array"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "delete-wall", "element": "W1"}, 7]})",
         "fix.json: corrections[1]: expected an object"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"element": "W1"}]})", "corrections[0]: no \"op\""},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "move-wall", "element": "W1"}]})",
         "corrections[0]: unknown op \"move-wall\" (one of delete-wall"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "delete-wall", "element": "W1"}, {"op": "split-wall", "element": "W2"}]})",
         "fix.json: corrections[1] (split-wall): split_at_m: expected a finite number"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "edit-opening", "element": "O1", "u_m": [1], "z_m": [0, 2]}]})",
         "corrections[0] (edit-opening): u_m: expected [low, high]"},
        {R"({"schema": "scantag.corrections/1", "corrections": [{"op": "merge-walls", "element": "W1", "other": ""}]})",
         "corrections[0] (merge-walls): other: expected an element id"},
    };
    for (const auto& c : cases) {
        auto r = parseCorrectionsJson(c.text, "fix.json");
        ASSERT_FALSE(r) << c.text;
        EXPECT_TRUE(has(r.error().message, c.expect)) << c.text << "\n  gave: " << r.error().message;
    }
    EXPECT_EQ(parseCorrectionsJson(R"({"schema": "scantag.model/1", "corrections": []})", "f").error().code, ErrorCode::UnsupportedFormat);
    auto empty = parseCorrectionsJson(R"({"schema": "scantag.corrections/1", "corrections": []})", "fix.json");
    ASSERT_TRUE(empty);
    EXPECT_TRUE(empty->empty());

    const auto dir = std::filesystem::temp_directory_path() / "scantag-corrections-test";
    std::filesystem::create_directories(dir);
    auto missing = readCorrectionsFile(dir / "none.json");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_TRUE(has(missing.error().message, "none.json")) << missing.error().message;
    {
        std::ofstream(dir / "fix.json") << toCorrectionsJson(oneOfEach());
    }
    auto read = readCorrectionsFile(dir / "fix.json");
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(*read, oneOfEach());
    std::filesystem::remove_all(dir);
}

TEST(Corrections, TheFormatSampleParsesAndRoundTrips) {
    auto list = model::readCorrectionsFile(std::filesystem::path(SCANTAG_SOURCE_DIR) / "docs/formats/samples/corrections_sample.json");
    ASSERT_TRUE(list.ok()) << list.error().describe();
    ASSERT_EQ(list->size(), 4u);
    EXPECT_EQ(model::typeOf((*list)[1]), "split-wall");
    auto back = model::parseCorrectionsJson(model::toCorrectionsJson(*list), "again.json");
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(model::toCorrectionsJson(*back), model::toCorrectionsJson(*list));
}

// Found by fuzz_corrections: a number beyond double's range threw the parser's out_of_range, which
// nothing caught, so replaying such a file ended the program.
TEST(Corrections, ANumberBeyondDoublesRangeIsAnErrorNotACrash) {
    auto r = model::parseCorrectionsJson(
        R"({"schema":"scantag.corrections/1","corrections":[{"op":"split-wall","element":"W1","split_at_m":1e400}]})", "huge.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("huge.json"), std::string::npos) << r.error().message;
}
