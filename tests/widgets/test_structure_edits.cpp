// Manual corrections of a structure on a hand-made room with known geometry: split and merge give
// the wall back, openings follow their wall, bad corrections are refused naming the element and
// change nothing, and the project records (label images run-length coded) round-trip exactly,
// including a malformed image that is dropped rather than trusted.
#include "core/model/StructureJson.h"
#include "widgets/panels/StructureListModel.h"
#include "widgets/shell/StructureCollection.h"
#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "HandMadeRoom.h"

#include <gtest/gtest.h>

using namespace scantag;
using namespace scantag::widgets;
using structure::CellLabel;

namespace {

// The core operation on a bare section, as StructureCollection applies it.
Status applyCorrection(model::StructureSection& s, const model::Correction& c) {
    model::Model m;
    m.structure = std::move(s);
    auto st = model::applyCorrection(m, c);
    s = std::move(*m.structure);
    return st;
}

std::string jsonOf(const model::StructureSection& s) { return model::detail::structureToJson(s).dump(); }

} // namespace

TEST(StructureEdits, SplitThenMergeGivesTheWallBack) {
    const auto s0 = scantag::testing::handMadeRoom();
    auto split = model::SplitWall{"W1", 2.5};
    auto s = s0;
    ASSERT_TRUE(applyCorrection(s, split));
    ASSERT_EQ(s.walls.size(), 5u);
    const auto* a = findWall(s, "W1.1");
    const auto* b = findWall(s, "W1.2");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(s.walls[0].id, "W1.1"); // in place, polygon order kept
    EXPECT_EQ(s.walls[1].id, "W1.2");
    EXPECT_NEAR(wallLengthM(*a), 2.5, 1e-12);
    EXPECT_EQ(a->labels.cols, 25);
    EXPECT_EQ(b->labels.cols, 15);
    EXPECT_EQ(findOpening(s, "O1")->wall, "W1.1"); // the door lies before the cut
    ASSERT_TRUE(applyCorrection(s, model::MergeWalls{"W1.1", "W1.2"}));
    const auto* m = findWall(s, "W1.1+W1.2");
    ASSERT_NE(m, nullptr);
    EXPECT_LT((m->start - s0.walls[0].start).norm(), 1e-9);
    EXPECT_LT((m->end - s0.walls[0].end).norm(), 1e-9);
    EXPECT_LT((m->plane - s0.walls[0].plane).norm(), 1e-9);
    EXPECT_EQ(m->labels.cells, s0.walls[0].labels.cells);
    const auto* o = findOpening(s, "O1");
    EXPECT_EQ(o->wall, m->id);
    EXPECT_NEAR(o->u0, 1.0, 1e-9);
}

TEST(StructureEdits, OpeningsBeyondTheCutMoveToTheSecondPiece) {
    auto s = scantag::testing::handMadeRoom();
    auto split = model::SplitWall{"W1", 0.5};
    ASSERT_TRUE(applyCorrection(s, split));
    const auto* o = findOpening(s, "O1");
    EXPECT_EQ(o->wall, "W1.2");
    EXPECT_NEAR(o->u0, 0.5, 1e-12);
    EXPECT_NEAR(o->u1, 1.4, 1e-12);
}

TEST(StructureEdits, BadCorrectionsAreRefusedAndChangeNothing) {
    const auto s0 = scantag::testing::handMadeRoom();
    auto s = s0;
    auto inDoor = model::SplitWall{"W1", 1.5};
    auto st = applyCorrection(s, inDoor);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("inside opening O1"), std::string::npos) << st.error().message;
    auto outside = model::SplitWall{"W2", 3.5}; // W2 is 3 m long
    EXPECT_FALSE(applyCorrection(s, outside));
    EXPECT_FALSE(applyCorrection(s, model::MergeWalls{"W1", "W1"}));
    EXPECT_FALSE(applyCorrection(s, model::DeleteOpening{"O9"}));
    auto tall = model::EditOpening{"O1", 1.0, 1.9, 0, 2.6}; // above the 2.5 m wall
    st = applyCorrection(s, tall);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("O1"), std::string::npos);
    EXPECT_EQ(jsonOf(s), jsonOf(s0));
}

TEST(StructureEdits, DeletingAWallTakesItsOpeningsAndEditMovesTheCentre) {
    auto s = scantag::testing::handMadeRoom();
    auto edit = model::EditOpening{"O1", 2.0, 3.0, 0.9, 2.0};
    ASSERT_TRUE(applyCorrection(s, edit));
    const auto* o = findOpening(s, "O1");
    EXPECT_NEAR(o->centre.x(), 2.5, 1e-12);
    EXPECT_NEAR(o->centre.z(), 0.1 + 1.45, 1e-12);
    ASSERT_TRUE(applyCorrection(s, model::DeleteWall{"W1"}));
    EXPECT_EQ(s.walls.size(), 3u);
    EXPECT_TRUE(s.openings.empty());
}

TEST(StructureEdits, ProjectRecordsRoundTripAndReplayCorrections) {
    StructureCollection a;
    StructureState st;
    st.present = true;
    st.detected = scantag::testing::handMadeRoom();
    st.source = "test";
    a.setState(st);
    auto split = model::SplitWall{"W3", 1.0};
    ASSERT_TRUE(a.addCorrection(split));
    ASSERT_TRUE(a.addCorrection(model::DeleteOpening{"O1"}));
    EXPECT_FALSE(a.addCorrection(model::DeleteOpening{"O1"})); // already gone
    EXPECT_EQ(a.corrections().size(), 2u);
    project::ProjectContent content;
    a.saveTo(content);
    EXPECT_EQ(content.corrections.size(), 2u);
    EXPECT_EQ(content.corrections[1].type, "delete-opening");
    EXPECT_EQ(content.corrections[1].elementId, 100000); // the detected opening's record
    EXPECT_EQ(content.corrections[0].elementId, 1002);   // W3, the third wall
    StructureCollection b;
    b.loadFrom(content);
    EXPECT_EQ(b.corrections(), a.corrections());
    EXPECT_EQ(jsonOf(b.current()), jsonOf(a.current()));
    for (std::size_t i = 0; i < a.state().detected.walls.size(); ++i)
        EXPECT_EQ(b.state().detected.walls[i].labels.cells, a.state().detected.walls[i].labels.cells);
    // A wall record whose runs do not add up loses its image, not the wall; nothing is over-allocated.
    for (auto& r : content.elements)
        if (r.id == 1000) {
            const auto pos = r.json.find("\"runs\":[");
            ASSERT_NE(pos, std::string::npos);
            r.json.insert(pos + 8, "2,999999999999,");
        }
    StructureCollection c;
    c.loadFrom(content);
    ASSERT_EQ(c.state().detected.walls.size(), 4u);
    EXPECT_TRUE(c.state().detected.walls[0].labels.cells.empty());
    EXPECT_FALSE(c.state().detected.walls[1].labels.cells.empty());
}

TEST(StructureEdits, MoldingsFollowASplitAndAMergeOfTheirWall) {
    const auto s0 = scantag::testing::handMadeRoomWithMoldings();
    auto s = s0;
    auto split = model::SplitWall{"W1", 3.0};
    ASSERT_TRUE(applyCorrection(s, split));
    EXPECT_EQ(findMolding(s, "M1")->wall, "W1.1"); // with its door
    EXPECT_EQ(findMolding(s, "M2")->wall, "W1.1");
    EXPECT_EQ(findMolding(s, "M3"), nullptr);      // across the cut: two runs, untagged
    const auto* a = findMolding(s, "M3.1");
    const auto* b = findMolding(s, "M3.2");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->wall, "W1.1");
    EXPECT_EQ(b->wall, "W1.2");
    EXPECT_NEAR(a->u0, 1.98, 1e-12);
    EXPECT_NEAR(a->u1, 3.0, 1e-12);
    EXPECT_NEAR(b->u0, 0.0, 1e-12);
    EXPECT_NEAR(b->u1, 1.0, 1e-12);
    EXPECT_NEAR(a->lengthM + b->lengthM, 4.0 - 1.98, 1e-12);
    EXPECT_TRUE(a->tag.empty() && b->tag.empty());
    ASSERT_TRUE(findMolding(s, "M4.1") && findMolding(s, "M4.2"));
    EXPECT_EQ(findMolding(s, "M5")->wall, "W3");   // other walls untouched
    ASSERT_TRUE(applyCorrection(s, model::MergeWalls{"W1.1", "W1.2"}));
    const std::string merged = "W1.1+W1.2";
    for (const char* id : {"M1", "M2", "M3.1", "M3.2", "M4.1", "M4.2"}) {
        ASSERT_NE(findMolding(s, id), nullptr) << id;
        EXPECT_EQ(findMolding(s, id)->wall, merged) << id;
    }
    EXPECT_NEAR(findMolding(s, "M1")->u0, 0.92, 1e-9); // where they were on W1
    EXPECT_NEAR(findMolding(s, "M3.2")->u0, 3.0, 1e-9);
    EXPECT_NEAR(findMolding(s, "M3.2")->u1, 4.0, 1e-9);
}

TEST(StructureEdits, AnEditedOpeningTakesItsArchitraveAndDeletionsTakeTheirMoldings) {
    auto s = scantag::testing::handMadeRoomWithMoldings();
    auto edit = model::EditOpening{"O1", 2.0, 2.9, 0, 2.0};
    ASSERT_TRUE(applyCorrection(s, edit));
    const auto* m = findMolding(s, "M1");
    EXPECT_NEAR(m->u0, 1.92, 1e-12);
    EXPECT_NEAR(m->u1, 2.98, 1e-12);
    EXPECT_NEAR(m->z0, 0.0, 1e-12);
    EXPECT_NEAR(m->z1, 2.08, 1e-12);
    EXPECT_NEAR(m->lengthM, 2 * (2.0 + 0.04) + (0.9 + 0.08), 1e-12); // 0.1 m lower: two jambs shorter
    auto inFrame = model::SplitWall{"W1", 1.95}; // beside the door, within its architrave (1.92..2.98 after the edit)
    const auto refused = applyCorrection(s, inFrame);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("inside architrave M1"), std::string::npos) << refused.error().message;
    ASSERT_TRUE(applyCorrection(s, model::DeleteOpening{"O1"}));
    EXPECT_EQ(findMolding(s, "M1"), nullptr);
    auto st = applyCorrection(s, model::DeleteMolding{"M9"});
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("no molding M9"), std::string::npos) << st.error().message;
    ASSERT_TRUE(applyCorrection(s, model::DeleteMolding{"M5"}));
    EXPECT_EQ(findMolding(s, "M5"), nullptr);
    ASSERT_TRUE(applyCorrection(s, model::DeleteWall{"W1"}));
    EXPECT_TRUE(s.moldings.empty());
    EXPECT_EQ(model::describe(model::DeleteMolding{"M5"}), "Delete molding M5");
}

// A skirting stops at a door's frame. The door moved 1 m along W1 and its frame now covers
// 1.92..2.98 m, where skirting M3 began at 1.98 m; a skirting once ran on into the frame.
TEST(StructureEdits, AnEditedDoorClearsTheSkirtingFromItsNewFrame) {
    auto s = scantag::testing::handMadeRoomWithMoldings();
    const std::string m3Tag = findMolding(s, "M3")->tag;
    auto edit = model::EditOpening{"O1", 2.0, 2.9, 0, 2.1};
    ASSERT_TRUE(applyCorrection(s, edit));
    const auto* m3 = findMolding(s, "M3");
    ASSERT_NE(m3, nullptr);
    EXPECT_NEAR(m3->u0, 2.98, 1e-12);
    EXPECT_NEAR(m3->u1, 4.0, 1e-12);
    EXPECT_NEAR(m3->lengthM, 1.02, 1e-12);
    EXPECT_EQ(m3->tag, m3Tag); // the same run, shorter
    EXPECT_NEAR(findMolding(s, "M2")->u1, 0.92, 1e-12); // nothing says a skirting runs where the door was
    EXPECT_NEAR(findMolding(s, "M4")->u1, 4.0, 1e-12);  // a crown is no skirting
    EXPECT_NEAR(findMolding(s, "M5")->u1, 4.0, 1e-12);  // another wall

    // Wider: the frame reaches 3.88 m, then past the wall's end, and M3 is gone.
    edit.u0M = 2.5, edit.u1M = 3.8;
    ASSERT_TRUE(applyCorrection(s, edit));
    ASSERT_NE(findMolding(s, "M3"), nullptr);
    EXPECT_NEAR(findMolding(s, "M3")->u0, 3.88, 1e-12);
    edit.u1M = 3.95;
    ASSERT_TRUE(applyCorrection(s, edit));
    EXPECT_EQ(findMolding(s, "M3"), nullptr);
    EXPECT_NE(findMolding(s, "M2"), nullptr);
}

// A window edited down to the floor keeps the skirting under it; a door placed across the middle of
// a run cuts it in two untagged pieces, as a split does.
TEST(StructureEdits, ADoorAcrossARunCutsItInTwo) {
    auto s = scantag::testing::handMadeRoomWithMoldings();
    std::erase_if(s.moldings, [](const structure::Molding& m) { return m.kind == structure::MoldingKind::Architrave; });
    auto edit = model::EditOpening{"O1", 2.5, 3.2, 0, 2.0};
    ASSERT_TRUE(applyCorrection(s, edit));
    EXPECT_EQ(findMolding(s, "M3"), nullptr);
    const auto* a = findMolding(s, "M3.1");
    const auto* b = findMolding(s, "M3.2");
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->u0, 1.98, 1e-12);
    EXPECT_NEAR(a->u1, 2.5, 1e-12);
    EXPECT_NEAR(b->u0, 3.2, 1e-12);
    EXPECT_NEAR(b->u1, 4.0, 1e-12);
    EXPECT_NEAR(a->lengthM + b->lengthM, 4.0 - 1.98 - 0.7, 1e-12);
    EXPECT_TRUE(a->tag.empty() && b->tag.empty());

    auto w = scantag::testing::handMadeRoomWithMoldings();
    w.openings[0].kind = structure::OpeningKind::Window;
    w.openings[0].z0 = 0.9;
    std::erase_if(w.moldings, [](const structure::Molding& m) { return m.kind == structure::MoldingKind::Architrave; });
    auto toFloor = model::EditOpening{"O1", 2.5, 3.2, 0.0, 2.0};
    ASSERT_TRUE(applyCorrection(w, toFloor));
    EXPECT_NE(findMolding(w, "M3"), nullptr); // a window is not walked through
}

TEST(StructureEdits, MoldingRecordsAndTheirDeletionRoundTrip) {
    StructureCollection a;
    StructureState st;
    st.present = true;
    st.detected = scantag::testing::handMadeRoomWithMoldings();
    a.setState(st);
    ASSERT_TRUE(a.addCorrection(model::DeleteMolding{"M4"}));
    project::ProjectContent content;
    a.saveTo(content);
    int moldingRecords = 0;
    for (const auto& r : content.elements) moldingRecords += r.type == "molding";
    EXPECT_EQ(moldingRecords, 5);
    ASSERT_EQ(content.corrections.size(), 1u);
    EXPECT_EQ(content.corrections[0].type, "delete-molding");
    EXPECT_EQ(content.corrections[0].elementId, 300003); // M4, the fourth molding
    StructureCollection b;
    b.loadFrom(content);
    EXPECT_EQ(b.state().detected.moldings.size(), 5u);
    EXPECT_EQ(b.current().moldings.size(), 4u);
    EXPECT_EQ(b.corrections(), a.corrections());
    EXPECT_EQ(jsonOf(b.current()), jsonOf(a.current()));
}

// An edge hidden by a curtain is a bound, not a measurement: the list says which edge and the
// range the size lies in, until a tag sets the size or the operator's rectangle replaces it.
TEST(StructureEdits, AHiddenEdgeIsShownAsARangeUntilATagOrAnEditSetsIt) {
    auto s = scantag::testing::handMadeRoom();
    auto& o = s.openings.front();
    o.kind = structure::OpeningKind::Window;
    o.z0 = o.seenZ0 = 0.9;
    o.firmLeft = false;
    o.seenU0 = 1.35; // seen through from 1.35 m; the box grew over the curtain to 1.0 m
    EXPECT_EQ(openingUncertainty(o).toStdString(), "left edge hidden: width 0.55\u20130.90 m");
    o.firmTop = false;
    o.seenZ1 = 1.9;
    EXPECT_EQ(openingUncertainty(o).toStdString(), "left, top edges hidden: width 0.55\u20130.90 m, height 1.00\u20131.20 m");

    StructureCollection c;
    StructureState st;
    st.present = true;
    st.detected = s;
    c.setState(st);
    StructureListModel list(&c);
    const int row = list.rowOf(QStringLiteral("O1"));
    ASSERT_GE(row, 0);
    const QString size = list.data(list.index(row, int(StructureColumn::Size)), Qt::DisplayRole).toString();
    EXPECT_NE(size.indexOf(QStringLiteral("left, top edges hidden")), -1) << size.toStdString();

    // The operator's rectangle is measured: every edge firm, nothing hidden any more.
    auto edit = model::EditOpening{"O1", 0.8, 1.9, 0.9, 2.1};
    ASSERT_TRUE(c.addCorrection(edit));
    const auto* e = findOpening(c.current(), "O1");
    EXPECT_TRUE(e->firmLeft && e->firmRight && e->firmBottom && e->firmTop);
    EXPECT_DOUBLE_EQ(e->seenU0, 0.8);
    EXPECT_TRUE(openingUncertainty(*e).isEmpty());
    const QString after = list.data(list.index(list.rowOf(QStringLiteral("O1")), int(StructureColumn::Size)), Qt::DisplayRole).toString();
    EXPECT_EQ(after.indexOf(QStringLiteral("hidden")), -1) << after.toStdString();

    // A tag's size is no bound either.
    o.tag = "3034257bf400010000000007";
    EXPECT_TRUE(openingUncertainty(o).isEmpty());
}
