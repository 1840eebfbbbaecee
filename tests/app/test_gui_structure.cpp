// The Structure panel as a user meets it, on a simulated room with known truth, registered and
// detected by `scantag-cli run --detect` as the sample would be: it opens showing its structure
// (label images read back from the PNGs beside model.json); detection runs
// again through the panel (one undo step) and finds the walls and openings of ground_truth.json;
// corrections (delete an opening, edit its rectangle, split and merge walls) are undo steps that
// undo exactly; a tag selected in the Tags panel selects its element; the occupancy image shows
// the selected wall; and the structure survives a project file round trip (SessionPart).
#include "RunProcess.h"

#include "app/gui/MainWindow.h"
#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "core/model/StructureJson.h"
#include "core/project/ProjectStore.h"
#include "widgets/panels/OccupancyImageView.h"
#include "widgets/panels/StructureCommands.h"
#include "widgets/panels/StructureEditBox.h"
#include "widgets/panels/StructureListModel.h"
#include "widgets/panels/StructurePanel.h"
#include "widgets/panels/StructureViewLink.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/shell/StructureCollection.h"
#include "widgets/tasks/TaskRunner.h"
#include "widgets/view/PointCloudView.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QTableView>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

using scantag::app::MainWindow;
namespace w = scantag::widgets;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "gui-structure";
const fs::path kRoom = kTmp / "room";    // scantag-sim's output, with ground_truth.json
const fs::path kProject = kTmp / "run"; // scantag-cli run --detect's model.json and label images

// The bundled sample's room (same simulator arguments as cmake/SampleProject.cmake) plus moldings:
// L-shaped, so some walls have no opening, which the click test needs.
void makeRoom() {
    using scantag::testing::runProcess;
    const std::string bin = SCANTAG_BIN_DIR;
    fs::remove_all(kTmp);
    auto sim = runProcess(bin + "/scantag-sim", {"--out", kRoom.string(), "--seed", "2012", "--layout", "L", "--scans", "3", "--step-deg", "0.2", "--formats", "ply", "--moldings", "--quiet"});
    ASSERT_EQ(sim.exitCode, 0) << sim.err;
    auto run = runProcess(bin + "/scantag-cli", {"run", (kRoom / "scan_00.ply").string(), (kRoom / "scan_01.ply").string(),
                                                 (kRoom / "scan_02.ply").string(), "--picks", (kRoom / "picks.csv").string(),
                                                 "--tags", (kRoom / "tags.csv").string(), "--detect", "--out", kProject.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
}

nlohmann::json groundTruth() {
    std::ifstream in(kRoom / "ground_truth.json");
    return nlohmann::json::parse(in);
}

std::string jsonOf(const scantag::model::StructureSection& s) { return scantag::model::detail::structureToJson(s).dump(); }

// The project stores the label cells themselves, not the PNG paths beside some model.json, so a
// structure read back from a project compares equal without them.
std::string jsonWithoutImagePaths(scantag::model::StructureSection s) {
    s.labelImages.clear();
    return jsonOf(s);
}

// Screenshots for the report: the window as the screen shows it (a widget grab misses VTK's pixels).
void saveScreenshot(MainWindow& win, const std::string& name) {
    fs::create_directories(kTmp);
    win.view()->renderNow();
    QTest::qWait(50);
    const QPixmap shot = win.screen()->grabWindow(win.winId());
    shot.save(QString::fromStdString((kTmp / name).string()));
}

// One window for the suite: the room has three scans of about a million points each.
class GuiStructure : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        makeRoom();
        win_ = new MainWindow;
        win_->resize(1600, 1000);
        win_->show();
        QSignalSpy idle(win_->taskRunner(), &w::TaskRunner::idle);
        win_->openPaths({QString::fromStdString((kProject / "model.json").string())});
        ASSERT_TRUE(idle.wait(120000));
        QTest::qWait(100);
    }
    static void TearDownTestSuite() {
        delete win_;
        win_ = nullptr;
    }
    w::StructurePanel* panel() { return win_->findChild<w::StructurePanel*>(); }
    w::StructureCollection* structure() { return panel()->collection(); }
    QUndoStack* stack() { return win_->undoStack(); }
    void showStructureDock() {
        auto* dock = win_->findChild<QDockWidget*>(QStringLiteral("structureDock"));
        dock->show();
        dock->raise();
        QTest::qWait(50);
    }
    // Runs detection through the panel's button and waits for it.
    bool detect() {
        QSignalSpy done(panel(), &w::StructurePanel::detectionFinished);
        if (!panel()->runButton()->isEnabled()) return false;
        QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
        if (done.count() == 0 && !done.wait(180000)) return false;
        return done.front().front().toBool();
    }
    static MainWindow* win_;
};
MainWindow* GuiStructure::win_ = nullptr;

} // namespace

TEST_F(GuiStructure, ModelJsonOpensShowingItsStructure) {
    const auto truth = groundTruth();
    ASSERT_TRUE(structure()->hasStructure()) << "model.json has no structure section";
    EXPECT_EQ(structure()->current().walls.size(), truth["walls"].size());
    EXPECT_EQ(stack()->command(stack()->count() - 1)->text().left(20), QStringLiteral("Load structure from "));
    // Every wall came with its label image, read back from the PNG beside model.json.
    for (const auto& wall : structure()->current().walls) EXPECT_FALSE(wall.labels.cells.empty()) << wall.id;
    // The overlays reached the view: floor, ceiling, one patch per wall, one frame per opening.
    const auto scene = w::StructureViewLink::sceneFor(structure()->current());
    EXPECT_GE(scene.shapes.size(), 2 + structure()->current().walls.size() + structure()->current().openings.size());
    // Opened for its room: the Structure panel is the one in front.
    auto* dock = win_->findChild<QDockWidget*>(QStringLiteral("structureDock"));
    ASSERT_NE(dock, nullptr);
    EXPECT_FALSE(dock->visibleRegion().isEmpty());
    showStructureDock();
    saveScreenshot(*win_, "model-opened.png");
}

TEST_F(GuiStructure, DetectionThroughThePanelFindsTheTruthInOneUndoStep) {
    const auto truth = groundTruth();
    // The loaded structure is what the same detection gave in `scantag-cli run`, so an undo that did
    // nothing would look like one that worked; delete an opening first, so the state the undo must
    // return to differs from the detection's.
    ASSERT_FALSE(structure()->current().openings.empty());
    panel()->selectElement(QString::fromStdString(structure()->current().openings.front().id));
    ASSERT_TRUE(panel()->editBox()->deleteButton()->isEnabled());
    QTest::mouseClick(panel()->editBox()->deleteButton(), Qt::LeftButton);
    const auto edited = structure()->current();
    ASSERT_EQ(edited.openings.size() + 1, truth["openings"].size());
    const int before = stack()->count();
    ASSERT_TRUE(detect()) << panel()->messageText().toStdString();
    const auto& s = structure()->current();
    EXPECT_EQ(s.walls.size(), truth["walls"].size());
    EXPECT_EQ(s.openings.size(), truth["openings"].size());
    EXPECT_NEAR(s.ceiling.z - s.floor.z, truth["ceiling_z"].get<double>() - truth["floor_z"].get<double>(), 0.01);
    ASSERT_EQ(stack()->count(), before + 1);
    EXPECT_EQ(stack()->command(before)->text(),
              QStringLiteral("Detect structure (%1 walls, %2 openings)").arg(s.walls.size()).arg(s.openings.size()));
    // The list: floor, ceiling, walls, openings, columns, then the tags that matched nothing.
    auto* m = panel()->listModel();
    EXPECT_EQ(m->countOf(w::StructureRowKind::Wall), int(s.walls.size()));
    EXPECT_EQ(m->countOf(w::StructureRowKind::Opening), int(s.openings.size()));
    EXPECT_EQ(m->idAt(0), QStringLiteral("FLOOR"));
    // Tag refinement: at least one opening says what its tag changed or confirmed.
    bool anyTagged = false;
    for (int r = 0; r < m->rowCount(); ++r)
        anyTagged |= m->kindAt(r) == w::StructureRowKind::Opening && !m->index(r, int(w::StructureColumn::Tags)).data().toString().isEmpty();
    EXPECT_TRUE(anyTagged);
    // Selecting an opening shows its wall's occupancy image with empty and occupied cells.
    panel()->selectElement(QString::fromStdString(s.openings.front().id));
    auto* img = panel()->imageView();
    EXPECT_EQ(img->wallId().toStdString(), s.openings.front().wall);
    EXPECT_GT(img->count(scantag::structure::CellLabel::Empty), 0u);
    EXPECT_GT(img->count(scantag::structure::CellLabel::Occupied), 0u);
    showStructureDock();
    saveScreenshot(*win_, "detected-opening-selected.png");
    // Undo goes back to the edited structure, in the collection and in the panel's list; redo
    // returns the run.
    const std::string detected = jsonOf(s);
    ASSERT_NE(jsonOf(edited), detected);
    stack()->undo();
    EXPECT_EQ(stack()->index(), before);
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(edited));
    EXPECT_EQ(m->countOf(w::StructureRowKind::Opening), int(edited.openings.size()));
    stack()->redo();
    EXPECT_EQ(jsonOf(structure()->current()), detected);
    EXPECT_EQ(m->countOf(w::StructureRowKind::Opening), int(truth["openings"].size()));
}

TEST_F(GuiStructure, DeleteAnOpeningUndoRedo) {
    ASSERT_TRUE(structure()->hasStructure());
    const auto before = structure()->current();
    ASSERT_FALSE(before.openings.empty());
    const QString id = QString::fromStdString(before.openings.front().id);
    panel()->selectElement(id);
    ASSERT_TRUE(panel()->editBox()->deleteButton()->isEnabled());
    QTest::mouseClick(panel()->editBox()->deleteButton(), Qt::LeftButton);
    EXPECT_EQ(structure()->current().openings.size(), before.openings.size() - 1);
    EXPECT_EQ(stack()->command(stack()->index() - 1)->text(), QStringLiteral("Delete opening ") + id);
    EXPECT_EQ(structure()->corrections().size(), 1u);
    stack()->undo();
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(before));
    EXPECT_TRUE(structure()->corrections().empty());
    stack()->redo();
    EXPECT_EQ(structure()->current().openings.size(), before.openings.size() - 1);
    EXPECT_EQ(w::findOpening(structure()->current(), id.toStdString()), nullptr);
    stack()->undo();
}

TEST_F(GuiStructure, EditAnOpeningsRectangleNumerically) {
    const auto before = structure()->current();
    const auto& o = before.openings.front();
    panel()->selectElement(QString::fromStdString(o.id));
    auto* box = panel()->editBox();
    box->rectEdit(0)->setValue(o.u0 + 0.05);
    box->rectEdit(1)->setValue(o.u1 - 0.05);
    box->rectEdit(3)->setValue(o.z1 - 0.10);
    QTest::mouseClick(box->applyRectButton(), Qt::LeftButton);
    const auto* edited = w::findOpening(structure()->current(), o.id);
    ASSERT_NE(edited, nullptr);
    EXPECT_NEAR(edited->u0, o.u0 + 0.05, 1e-3);
    EXPECT_NEAR(edited->widthM(), o.widthM() - 0.10, 2e-3);
    EXPECT_NEAR(edited->z1, o.z1 - 0.10, 1e-3);
    // The centre follows the rectangle: the edit narrowed it symmetrically and lowered its top.
    EXPECT_NEAR((edited->centre - o.centre).head<2>().norm(), 0.0, 2e-3);
    EXPECT_NEAR(edited->centre.z(), o.centre.z() - 0.05, 2e-3);
    EXPECT_TRUE(stack()->command(stack()->index() - 1)->text().startsWith(QStringLiteral("Edit opening ")));
    // A rectangle past the wall's end is refused with a message, and nothing is pushed.
    const int count = stack()->count();
    EXPECT_FALSE(panel()->setSelectedOpeningRect(o.u0, 1000.0, o.z0, o.z1));
    EXPECT_EQ(stack()->count(), count);
    EXPECT_NE(panel()->messageText().indexOf(QStringLiteral("does not fit")), -1) << panel()->messageText().toStdString();
    stack()->undo();
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(before));
}

TEST_F(GuiStructure, SplitAndMergeWallsUndo) {
    const auto before = structure()->current();
    const auto& w0 = before.walls.front();
    const double len = w::wallLengthM(w0);
    // Split where the wall has no opening.
    double at = len / 2;
    for (int k = 1; k < 20; ++k) {
        bool free = true;
        for (const auto& o : before.openings) free &= !(o.wall == w0.id && at > o.u0 - 0.1 && at < o.u1 + 0.1);
        if (free) break;
        at = len * k / 20.0;
    }
    panel()->selectElement({});
    EXPECT_FALSE(panel()->splitSelectedWall(at).ok()); // nothing selected: refused, nothing pushed
    panel()->selectElement(QString::fromStdString(w0.id));
    panel()->editBox()->splitAt()->setValue(at);
    QTest::mouseClick(panel()->editBox()->splitButton(), Qt::LeftButton);
    const auto& split = structure()->current();
    ASSERT_EQ(split.walls.size(), before.walls.size() + 1) << panel()->messageText().toStdString();
    const auto* a = w::findWall(split, w0.id + ".1");
    const auto* b = w::findWall(split, w0.id + ".2");
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(w::wallLengthM(*a) + w::wallLengthM(*b), len, 1e-6);
    EXPECT_EQ(a->labels.cols + b->labels.cols, w0.labels.cols);
    // Merging the two halves gives the wall back (same line, same label image).
    panel()->selectElements({QString::fromStdString(a->id), QString::fromStdString(b->id)});
    ASSERT_TRUE(panel()->editBox()->mergeButton()->isEnabled());
    QTest::mouseClick(panel()->editBox()->mergeButton(), Qt::LeftButton);
    const auto& merged = structure()->current();
    ASSERT_EQ(merged.walls.size(), before.walls.size());
    const auto* m = w::findWall(merged, w0.id + ".1+" + w0.id + ".2");
    ASSERT_NE(m, nullptr);
    EXPECT_LT((m->start - w0.start).norm(), 1e-6);
    EXPECT_LT((m->end - w0.end).norm(), 1e-6);
    EXPECT_EQ(m->labels.cells, w0.labels.cells);
    EXPECT_EQ(panel()->selectedElement().toStdString(), m->id); // the merged wall stays selected
    EXPECT_EQ(stack()->command(stack()->index() - 1)->text().toStdString(),
              "Merge walls " + w0.id + ".1 and " + w0.id + ".2");
    stack()->undo();
    stack()->undo();
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(before));
    // Merging two different walls: one wall fewer, its openings moved onto it.
    panel()->selectElements({QString::fromStdString(before.walls[0].id), QString::fromStdString(before.walls[1].id)});
    ASSERT_TRUE(panel()->mergeSelectedWalls().ok()) << panel()->messageText().toStdString();
    EXPECT_EQ(structure()->current().walls.size(), before.walls.size() - 1);
    stack()->undo();
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(before));
}

TEST_F(GuiStructure, TagSelectionSelectsItsElement) {
    const auto& s = structure()->current();
    const scantag::structure::Opening* tagged = nullptr;
    for (const auto& o : s.openings)
        if (!o.tag.empty()) tagged = &o;
    ASSERT_NE(tagged, nullptr) << "no opening took a tag's EPC";
    auto* tags = win_->findChild<w::TagsPanel*>();
    panel()->selectElement({});
    tags->selectTag(QString::fromStdString(tagged->tag));
    EXPECT_EQ(panel()->selectedElement().toStdString(), tagged->id);
    EXPECT_EQ(w::StructureViewLink::elementOfTag(s, QString::fromStdString(tagged->tag).toUpper()).toStdString(), tagged->id);
}

TEST_F(GuiStructure, MoldingsAreListedDrawnTaggedAndDeletedWithUndo) {
    const auto truth = groundTruth();
    const auto before = structure()->current();
    ASSERT_FALSE(truth["moldings"].empty());
    EXPECT_EQ(before.moldings.size(), truth["moldings"].size());
    auto* m = panel()->listModel();
    EXPECT_EQ(m->countOf(w::StructureRowKind::Molding), int(before.moldings.size()));
    // Drawn as patches on their walls' faces: at least one per molding, an architrave one per side.
    const auto scene = w::StructureViewLink::sceneFor(before);
    std::map<std::string, int> patches;
    for (const auto& shape : scene.shapes) ++patches[shape.id.toStdString()];
    for (const auto& g : before.moldings) {
        EXPECT_GE(patches[g.id], g.kind == scantag::structure::MoldingKind::Architrave ? 3 : 1) << g.id;
        EXPECT_FALSE(g.tag.empty()) << g.id << " took no tag";
    }
    // Its tag selected in the Tags panel selects it; Delete removes it in one undo step.
    const auto& g = before.moldings.front();
    auto* tags = win_->findChild<w::TagsPanel*>();
    panel()->selectElement({});
    tags->selectTag(QString::fromStdString(g.tag));
    ASSERT_EQ(panel()->selectedElement().toStdString(), g.id);
    ASSERT_TRUE(panel()->editBox()->deleteButton()->isEnabled());
    QTest::mouseClick(panel()->editBox()->deleteButton(), Qt::LeftButton);
    EXPECT_EQ(w::findMolding(structure()->current(), g.id), nullptr);
    EXPECT_EQ(stack()->command(stack()->index() - 1)->text(), QStringLiteral("Delete molding ") + QString::fromStdString(g.id));
    stack()->undo();
    EXPECT_EQ(jsonOf(structure()->current()), jsonOf(before));
    // For the report: the overlays alone, an architrave selected.
    for (const auto& a : before.moldings)
        if (a.kind == scantag::structure::MoldingKind::Architrave) panel()->selectElement(QString::fromStdString(a.id));
    auto* view = win_->view();
    for (std::size_t k = 0; k < 3; ++k) view->setScanVisible(k, false);
    view->setMarkersVisible(false);
    view->viewFront();
    showStructureDock();
    saveScreenshot(*win_, "moldings-front.png");
    for (std::size_t k = 0; k < 3; ++k) view->setScanVisible(k, true);
    view->setMarkersVisible(true);
}

// The room's curtain hides one edge of a window from every scanner. The run had tags, which set
// its size; without its tag the list and the edit box say which edge is hidden and the range the
// width lies in.
TEST_F(GuiStructure, AHiddenEdgeIsListedAsARangeAndNamedInTheEditBox) {
    const auto before = structure()->state();
    auto st = before;
    scantag::structure::Opening* hidden = nullptr;
    for (auto& o : st.detected.openings)
        if (!o.firmLeft || !o.firmRight) hidden = &o;
    ASSERT_NE(hidden, nullptr) << "the curtained window has no soft edge";
    hidden->tag.clear();
    const QString id = QString::fromStdString(hidden->id);
    structure()->setState(st);
    showStructureDock();
    panel()->selectElement(id);
    auto* m = panel()->listModel();
    const int row = m->rowOf(id);
    ASSERT_GE(row, 0);
    const QString size = m->data(m->index(row, int(w::StructureColumn::Size)), Qt::DisplayRole).toString();
    EXPECT_NE(size.indexOf(QStringLiteral("edge hidden: width ")), -1) << size.toStdString();
    EXPECT_NE(m->data(m->index(row, 0), Qt::ToolTipRole).toString().indexOf(QStringLiteral("Set rectangle")), -1);
    EXPECT_NE(panel()->editBox()->hintText().indexOf(QStringLiteral("edge hidden")), -1) << panel()->editBox()->hintText().toStdString();
    panel()->list()->scrollTo(m->index(row, 0));
    saveScreenshot(*win_, "hidden-edge.png");
    structure()->setState(before);
}

TEST_F(GuiStructure, ClickingAWallInTheViewSelectsIt) {
    const auto& s = structure()->current();
    // A wall without openings, clicked at its middle in the top view (walls are lines there).
    const scantag::structure::Wall* plain = nullptr;
    for (const auto& wall : s.walls) {
        bool any = false;
        for (const auto& o : s.openings) any |= o.wall == wall.id;
        if (!any && w::wallLengthM(wall) > 1.0) plain = &wall;
    }
    ASSERT_NE(plain, nullptr);
    win_->view()->setMarkersVisible(false); // markers win clicks; this one is for the wall
    win_->view()->viewTop();
    win_->view()->renderNow();
    const Eigen::Vector2d mid = 0.5 * (plain->start + plain->end);
    const auto px = win_->view()->projectToWidget({mid.x(), mid.y(), s.floor.z + plain->heightM / 2});
    ASSERT_TRUE(px);
    panel()->selectElement({});
    QTest::mouseClick(win_->view(), Qt::LeftButton, {}, px->toPoint());
    EXPECT_EQ(panel()->selectedElement().toStdString(), plain->id);
    win_->view()->setMarkersVisible(true);
    saveScreenshot(*win_, "top-view-wall-selected.png");
}

TEST_F(GuiStructure, SessionPartRoundTripThroughAProjectFile) {
    // One correction of each kind on top of the detection, then save and load the project file.
    const auto& s0 = structure()->current();
    ASSERT_GE(s0.walls.size(), 3u);
    ASSERT_TRUE(w::pushCorrection(stack(), structure(), scantag::model::DeleteOpening{s0.openings.back().id}));
    // may hit an opening; the others still count
    (void)w::pushCorrection(stack(), structure(), scantag::model::SplitWall{s0.walls.back().id, 0.3});
    const auto& o = structure()->current().openings.front();
    ASSERT_TRUE(w::pushCorrection(stack(), structure(), scantag::model::EditOpening{o.id, o.u0 + 0.01, o.u1, o.z0, o.z1 - 0.02}));
    scantag::project::ProjectContent content;
    content.elements.push_back({5, "table", R"({"x":1})"}); // another part's record: left alone
    structure()->saveTo(content);
    fs::create_directories(kTmp);
    const fs::path file = kTmp / "roundtrip.stproj";
    fs::remove(file);
    ASSERT_TRUE(scantag::project::saveProject(file, content));
    auto loaded = scantag::project::loadProject(file);
    ASSERT_TRUE(loaded) << loaded.error().describe();
    w::StructureCollection copy;
    copy.loadFrom(*loaded);
    ASSERT_TRUE(copy.hasStructure());
    EXPECT_EQ(copy.corrections(), structure()->corrections());
    EXPECT_TRUE(copy.state().detected.labelImages.empty());
    EXPECT_EQ(jsonOf(copy.state().detected), jsonWithoutImagePaths(structure()->state().detected));
    EXPECT_EQ(jsonOf(copy.current()), jsonWithoutImagePaths(structure()->current()));
    ASSERT_EQ(copy.current().walls.size(), structure()->current().walls.size());
    for (std::size_t i = 0; i < copy.current().walls.size(); ++i)
        EXPECT_EQ(copy.current().walls[i].labels.cells, structure()->current().walls[i].labels.cells) << i;
    // Saving again replaces this part's records and keeps the other part's.
    structure()->saveTo(*loaded);
    EXPECT_EQ(std::count_if(loaded->elements.begin(), loaded->elements.end(), [](auto& r) { return r.type == "table"; }), 1);
    EXPECT_EQ(loaded->elements.size(), content.elements.size());
    // An empty project clears the part.
    copy.loadFrom({});
    EXPECT_FALSE(copy.hasStructure());
    while (stack()->canUndo() && !structure()->corrections().empty()) stack()->undo();
}

// The corrections an operator makes in the panel, as the project stores them, replayed by
// `scantag-cli edit` onto the same model.json: the CLI writes the structure the panel shows, and
// undo still gives the loaded structure back step by step.
TEST_F(GuiStructure, CorrectionsReplayedByTheCliGiveWhatThePanelShows) {
    namespace m = scantag::model;
    const fs::path modelFile = kProject / "model.json";
    auto read = m::readModelFile(modelFile);
    ASSERT_TRUE(read && read->structure);
    panel()->loadFromModel(*read->structure, modelFile);
    const std::string loaded = jsonWithoutImagePaths(structure()->current());
    const int steps0 = stack()->index();
    const m::StructureSection s = structure()->current();
    // A door widened (its architrave follows, the skirting is cleared from the new frame), a wall
    // without openings split in the middle, a molding deleted: each through the panel.
    const scantag::structure::Opening* door = nullptr;
    for (const auto& o : s.openings)
        if (o.kind == scantag::structure::OpeningKind::Door && o.u0 > 0.3) door = &o;
    ASSERT_NE(door, nullptr);
    panel()->selectElement(QString::fromStdString(door->id));
    ASSERT_TRUE(panel()->setSelectedOpeningRect(door->u0 - 0.15, door->u1, door->z0, door->z1 - 0.03));
    std::string plain;
    for (const auto& wall : s.walls)
        if (std::none_of(s.openings.begin(), s.openings.end(), [&](const auto& o) { return o.wall == wall.id; })) plain = wall.id;
    ASSERT_FALSE(plain.empty());
    panel()->selectElement(QString::fromStdString(plain));
    ASSERT_TRUE(panel()->splitSelectedWall(0.5 * w::wallLengthM(*w::findWall(s, plain))));
    ASSERT_FALSE(s.moldings.empty());
    panel()->selectElement(QString::fromStdString(s.moldings.front().id));
    ASSERT_TRUE(panel()->deleteSelected());
    ASSERT_EQ(structure()->corrections().size(), 3u);
    const std::string shown = jsonWithoutImagePaths(structure()->current());
    ASSERT_NE(shown, loaded);

    scantag::project::ProjectContent content;
    structure()->saveTo(content);
    std::vector<m::Correction> stored;
    for (const auto& r : content.corrections) {
        auto c = m::fromRecord(r.type, r.json);
        ASSERT_TRUE(c) << c.error().message;
        stored.push_back(*c);
    }
    EXPECT_EQ(stored, structure()->corrections());
    const fs::path fix = kTmp / "replay" / "corrections.json";
    fs::create_directories(fix.parent_path());
    std::ofstream(fix) << m::toCorrectionsJson(stored);
    const fs::path out = kTmp / "replay" / "model.json";
    auto r = scantag::testing::runProcess(std::string(SCANTAG_BIN_DIR) + "/scantag-cli",
                                          {"edit", modelFile.string(), "--apply", fix.string(), "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto replayed = m::readModelFile(out);
    ASSERT_TRUE(replayed && replayed->structure) << r.err;
    EXPECT_EQ(jsonWithoutImagePaths(*replayed->structure), shown);
    // Straight from the project file the GUI saves, too.
    const fs::path project = kTmp / "replay" / "site.stproj";
    fs::remove(project);
    ASSERT_TRUE(scantag::project::saveProject(project, content));
    const fs::path out2 = kTmp / "replay" / "from-project" / "model.json";
    r = scantag::testing::runProcess(std::string(SCANTAG_BIN_DIR) + "/scantag-cli",
                                     {"edit", modelFile.string(), "--apply", project.string(), "--out", out2.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto fromProject = m::readModelFile(out2);
    ASSERT_TRUE(fromProject && fromProject->structure) << r.err;
    EXPECT_EQ(jsonWithoutImagePaths(*fromProject->structure), shown);

    for (int i = 0; i < 3; ++i) stack()->undo();
    EXPECT_EQ(stack()->index(), steps0);
    EXPECT_EQ(jsonWithoutImagePaths(structure()->current()), loaded);
}
