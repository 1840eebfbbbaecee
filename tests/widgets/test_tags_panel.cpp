// The Tags panel as a user meets it: a tag table loaded from a file, cells edited with validation,
// undo and redo, sorting and filtering, import and export, and the inventory markers in the 3D
// view: search, fly the camera there, see the marker's pixels, click a marker to select its tag.
#include "widgets/panels/TagMarkerLink.h"
#include "widgets/panels/TagTableModel.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/shell/TagCollection.h"
#include "widgets/view/PointCloudView.h"

#include "ViewTestScene.h"

#include "core/rfid/EpcDecoder.h"
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/SimulationOutputs.h"

#include <QCheckBox>
#include <QLineEdit>
#include <QListWidget>
#include <QScreen>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace scantag;
using namespace scantag::widgets;
namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "tags_panel";

fs::path writeFile(const std::string& name, const std::string& text) {
    fs::create_directories(kTmp);
    const fs::path p = kTmp / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// The TDS worked example (SGTIN-96, urn:epc:id:sgtin:0614141.812345.6789) and three more serials,
// placed over the test floor (x, y in -1..1, z = 0).
const char* kEpc[] = {"3074257bf7194e4000001a85", "3074257bf7194e4000001a86", "3074257bf7194e4000001a87",
                      "3074257bf7194e4000001a88"};

std::vector<rfid::TagRecord> inventory() {
    std::vector<rfid::TagRecord> out;
    auto add = [&](int i, rfid::Element e, const char* label, std::optional<Eigen::Vector3d> pos) {
        rfid::TagRecord t;
        t.epc = kEpc[i];
        t.element = e;
        t.label = label;
        t.position = pos;
        out.push_back(t);
        return &out.back();
    };
    auto* wall = add(0, rfid::Element::Wall, "north wall", Eigen::Vector3d(-0.6, 0.5, 0.0));
    wall->lengthM = 4.5;
    wall->heightM = 2.6;
    wall->openings = 1;
    wall->colour = rfid::Rgb{0xaa, 0xbb, 0xcc};
    auto* table = add(1, rfid::Element::Table, "desk", Eigen::Vector3d(0.6, -0.5, 0.0));
    table->heightM = 0.75;
    table->areaM2 = 1.2;
    auto* chair = add(2, rfid::Element::Chair, "office chair", Eigen::Vector3d(0.5, 0.6, 0.0));
    chair->legLengthM = 0.45;
    chair->legSeparationM = 0.5;
    auto* sofa = add(3, rfid::Element::Sofa, "sofa without position", std::nullopt);
    sofa->areaM2 = 1.6;
    sofa->volumeM3 = 0.9;
    return out;
}

QModelIndex cell(TagsPanel& p, int sourceRow, TagColumn c) {
    return p.filterModel()->mapFromSource(p.tableModel()->index(sourceRow, int(c)));
}

} // namespace

TEST(TagsPanel, SimulatorTableLoadsWithUnitsAndAnHonestStatus) {
    sim::SceneOptions so;
    so.seed = 2012;
    auto scene = sim::makeScene(so);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    const fs::path file = writeFile("sim_tags.csv", sim::tagsCsv(*scene));
    TagsPanel panel;
    ASSERT_TRUE(panel.importFile(QString::fromStdString(file.string()))) << panel.messageText().toStdString();
    ASSERT_EQ(panel.collection()->count(), int(scene->tags.size()));
    ASSERT_GT(scene->tags.size(), 10u);
    TagTableModel& m = *panel.tableModel();
    EXPECT_EQ(m.columnCount(), kTagColumnCount);
    EXPECT_EQ(m.headerData(int(TagColumn::HeightM), Qt::Horizontal).toString(), "Height (m)");
    EXPECT_EQ(m.headerData(int(TagColumn::AreaM2), Qt::Horizontal).toString(), "Area (m²)");
    EXPECT_EQ(m.headerData(int(TagColumn::RssiDbm), Qt::Horizontal).toString(), "RSSI (dBm)");
    for (int r = 0; r < m.rowCount(); ++r) {
        EXPECT_EQ(m.index(r, int(TagColumn::Epc)).data().toString().toStdString(), scene->tags[std::size_t(r)].epc);
        EXPECT_EQ(m.index(r, int(TagColumn::Label)).data().toString().toStdString(), scene->tags[std::size_t(r)].label);
        EXPECT_EQ(m.index(r, int(TagColumn::Status)).data().toString(), "not matched (no detection run)");
    }
    // The structure stage's verdicts, once they arrive.
    const auto& t = scene->tags;
    panel.collection()->setMatches({{t[0].epc, model::TagMatchStatus::Matched, "W1", {}, {}},
                                    {t[1].epc, model::TagMatchStatus::Conflict, "", {"W2", "W3"}, "fits two walls"},
                                    {t[2].epc, model::TagMatchStatus::Decoy, "", {}, {}}});
    EXPECT_EQ(m.index(0, int(TagColumn::Status)).data().toString(), "matched (W1)");
    EXPECT_EQ(m.index(1, int(TagColumn::Status)).data().toString(), "conflict (W2, W3)");
    EXPECT_EQ(m.index(1, int(TagColumn::Status)).data(Qt::ToolTipRole).toString(), "fits two walls");
    EXPECT_EQ(m.index(2, int(TagColumn::Status)).data().toString(), "decoy");
    EXPECT_EQ(m.index(3, int(TagColumn::Status)).data().toString(), "unmatched");
}

TEST(TagsPanel, EditsAreValidatedAndUndoable) {
    const fs::path file = writeFile("inventory.csv", *rfid::formatTagTable(inventory()));
    TagsPanel panel;
    ASSERT_TRUE(panel.importFile(QString::fromStdString(file.string())));
    QUndoStack* stack = panel.undoStack();
    ASSERT_NE(stack, nullptr);
    ASSERT_EQ(stack->count(), 1); // the import
    QAbstractItemModel* view = panel.table()->model();
    const auto& tags = *panel.collection();

    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::HeightM), "2.75"));
    EXPECT_EQ(tags.at(0).heightM, 2.75);
    EXPECT_EQ(stack->count(), 2);
    EXPECT_EQ(stack->undoText(), QString("Edit height of tag 3074257b") + QChar(0x2026));
    EXPECT_EQ(view->data(cell(panel, 0, TagColumn::HeightM)).toString(), "2.75");
    stack->undo();
    EXPECT_EQ(tags.at(0).heightM, 2.6);
    EXPECT_EQ(view->data(cell(panel, 0, TagColumn::HeightM)).toString(), "2.6");
    stack->redo();
    EXPECT_EQ(tags.at(0).heightM, 2.75);

    // Units convert to metres.
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::LengthM), "520 cm"));
    EXPECT_DOUBLE_EQ(*tags.at(0).lengthM, 5.2);
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::LengthM), "4500mm"));
    EXPECT_DOUBLE_EQ(*tags.at(0).lengthM, 4.5);
    // The same value again is no edit: no undo step, no complaint.
    const int before = stack->count();
    EXPECT_FALSE(view->setData(cell(panel, 0, TagColumn::LengthM), "4.5 m"));
    EXPECT_EQ(stack->count(), before);
    ASSERT_TRUE(view->setData(cell(panel, 1, TagColumn::AreaM2), "1.5 m²"));
    EXPECT_DOUBLE_EQ(*tags.at(1).areaM2, 1.5);

    // Refused edits change nothing and say why.
    const int steps = stack->count();
    const rfid::TagRecord wall = tags.at(0);
    struct Bad {
        TagColumn column;
        const char* text;
        const char* reason;
    };
    const Bad bad[] = {
        {TagColumn::HeightM, "-1", "out of range"},
        {TagColumn::HeightM, "150", "out of range"},
        {TagColumn::HeightM, "tall", "not a number"},
        {TagColumn::HeightM, "9 ft", "unit 'ft'"},
        {TagColumn::HeightM, "", "wall needs height_m"},
        {TagColumn::AreaM2, "3", "does not apply to wall"},
        {TagColumn::Openings, "-2", "out of range"},
        {TagColumn::Openings, "1.5", "not a whole number"},
        {TagColumn::Colour, "red", "not a #rrggbb colour"},
        {TagColumn::Epc, "xyz", "epc"},
        {TagColumn::Epc, "3074257bf7194e4000001a", "epc"},        // not whole 16-bit words
        {TagColumn::Epc, "3074257bf7194e4000001a86", "already used"}, // row 1's EPC
        {TagColumn::Kind, "door", "not a kind of wall"},
        {TagColumn::Element, "spaceship", "not an element"},
        {TagColumn::X, "east", "not a number"},
        {TagColumn::Antenna, "0", "out of range"},
    };
    for (const Bad& b : bad) {
        EXPECT_FALSE(view->setData(cell(panel, 0, b.column), b.text)) << b.text;
        EXPECT_TRUE(panel.messageText().contains(b.reason)) << b.text << " -> " << panel.messageText().toStdString();
    }
    EXPECT_EQ(stack->count(), steps);
    EXPECT_EQ(tags.at(0), wall);

    // Accepted forms: colour without '#', a new valid EPC (stored lowercase), a whole position.
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::Colour), "A0B0C0"));
    EXPECT_EQ(rfid::toHex(*tags.at(0).colour), "#a0b0c0");
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::Epc), "3074257BF7194E4000001A99"));
    EXPECT_EQ(tags.at(0).epc, "3074257bf7194e4000001a99");
    ASSERT_TRUE(view->setData(cell(panel, 3, TagColumn::Z), "1, 2, 0.5"));
    EXPECT_EQ(*tags.at(3).position, Eigen::Vector3d(1, 2, 0.5));
    ASSERT_TRUE(view->setData(cell(panel, 3, TagColumn::Y), "-3"));
    EXPECT_EQ(*tags.at(3).position, Eigen::Vector3d(1, -3, 0.5));

    // Changing the element drops what the new one does not take; the row is incomplete until
    // filled in, and export refuses it by name; undo brings the wall back in one step.
    const rfid::TagRecord beforeElement = tags.at(0);
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::Element), "table"));
    EXPECT_EQ(stack->undoText(), QString("Change element of tag 3074257b") + QChar(0x2026) + " to table");
    EXPECT_EQ(tags.at(0).element, rfid::Element::Table);
    EXPECT_FALSE(tags.at(0).lengthM.has_value());
    EXPECT_FALSE(tags.at(0).openings.has_value());
    EXPECT_EQ(tags.at(0).heightM, 2.75); // a table takes a height
    EXPECT_TRUE(view->data(cell(panel, 0, TagColumn::Epc), Qt::ToolTipRole).toString().contains("table needs area_m2"));
    EXPECT_FALSE(panel.exportFile(QString::fromStdString((kTmp / "incomplete.csv").string())));
    EXPECT_TRUE(panel.messageText().contains("area_m2")) << panel.messageText().toStdString();
    ASSERT_TRUE(view->setData(cell(panel, 0, TagColumn::AreaM2), "2"));
    EXPECT_FALSE(rfid::validateTag(tags.at(0)).has_value());
    stack->undo();
    stack->undo();
    EXPECT_EQ(tags.at(0), beforeElement);
}

TEST(TagsPanel, ImportIsOneStepAndBadFilesAreNamedNotFatal) {
    TagsPanel panel;
    QSignalSpy log(&panel, &TagsPanel::logMessage);
    const fs::path broken = writeFile("broken.csv", std::string(rfid::kTagTableHeader) + "\n3074,wall,,4,,,,,,,,,,,,,,,,\n");
    EXPECT_FALSE(panel.importFile(QString::fromStdString(broken.string())));
    EXPECT_TRUE(panel.messageText().contains("broken.csv")) << panel.messageText().toStdString();
    EXPECT_TRUE(panel.messageText().contains("line 2")) << panel.messageText().toStdString();
    ASSERT_GE(log.count(), 1);
    EXPECT_EQ(log.last().at(0).value<LogLevel>(), LogLevel::Error);
    EXPECT_FALSE(panel.importFile(QString::fromStdString((kTmp / "absent.csv").string())));
    EXPECT_TRUE(panel.messageText().contains("absent.csv"));
    EXPECT_EQ(panel.collection()->count(), 0);
    EXPECT_EQ(panel.undoStack()->count(), 0);

    const fs::path good = writeFile("good.csv", *rfid::formatTagTable(inventory()));
    ASSERT_TRUE(panel.importFile(QString::fromStdString(good.string())));
    EXPECT_EQ(panel.collection()->count(), 4);
    EXPECT_EQ(panel.undoStack()->count(), 1);
    EXPECT_EQ(panel.undoStack()->undoText(), "Import 4 tag(s) from good.csv");
    // Importing again replaces by EPC: still four rows.
    ASSERT_TRUE(panel.importFile(QString::fromStdString(good.string())));
    EXPECT_EQ(panel.collection()->count(), 4);
    panel.undoStack()->undo();
    panel.undoStack()->undo();
    EXPECT_EQ(panel.collection()->count(), 0);
    panel.undoStack()->redo();
    EXPECT_EQ(panel.collection()->tags(), inventory());

    // Export writes the canonical table back, equal record for record.
    const fs::path out = kTmp / "exported.csv";
    ASSERT_TRUE(panel.exportFile(QString::fromStdString(out.string()))) << panel.messageText().toStdString();
    auto back = rfid::readTagTable(out);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, inventory());
    EXPECT_FALSE(panel.exportFile(QString::fromStdString((kTmp / "no-such-dir" / "x.csv").string())));
    EXPECT_TRUE(panel.messageText().contains("no-such-dir"));
}

TEST(TagsPanel, SortsNumericallyAndFilters) {
    TagsPanel panel;
    panel.addTags(inventory(), "test");
    QTableView* table = panel.table();
    table->sortByColumn(int(TagColumn::AreaM2), Qt::AscendingOrder);
    // Areas: desk 1.2, sofa 1.6, the others empty (sorted last).
    EXPECT_EQ(table->model()->index(0, int(TagColumn::Label)).data().toString(), "desk");
    EXPECT_EQ(table->model()->index(1, int(TagColumn::Label)).data().toString(), "sofa without position");
    table->sortByColumn(int(TagColumn::AreaM2), Qt::DescendingOrder);
    EXPECT_EQ(table->model()->index(0, int(TagColumn::Label)).data().toString(), "sofa without position");
    EXPECT_TRUE(table->model()->index(3, int(TagColumn::AreaM2)).data().toString().isEmpty());
    panel.filterEdit()->setText("CHAIR");
    ASSERT_EQ(table->model()->rowCount(), 1);
    EXPECT_EQ(table->model()->index(0, int(TagColumn::Label)).data().toString(), "office chair");
    // Selecting a row the filter hides clears the filter.
    panel.selectTag(kEpc[1]);
    EXPECT_TRUE(panel.filterEdit()->text().isEmpty());
    EXPECT_EQ(panel.selectedEpc(), kEpc[1]);
}

TEST(TagsPanel, WorksStandaloneAndOnASharedUndoStack) {
    TagsPanel panel;
    QUndoStack* own = panel.undoStack();
    ASSERT_NE(own, nullptr);
    QUndoStack shared;
    panel.setUndoStack(&shared);
    panel.addTags(inventory(), "Load tags");
    EXPECT_EQ(shared.count(), 1);
    EXPECT_EQ(own->count(), 0);
    ASSERT_TRUE(panel.table()->model()->setData(cell(panel, 1, TagColumn::HeightM), "0.8"));
    EXPECT_EQ(shared.count(), 2);
    shared.undo();
    EXPECT_EQ(panel.collection()->at(1).heightM, 0.75);
}

class TagsInViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        view = std::make_unique<PointCloudView>();
        view->resize(800, 600);
        view->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
        view->setScans({test::makeFloor()});
        panel = std::make_unique<TagsPanel>();
        panel->resize(500, 700);
        panel->move(820, 0);
        panel->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(panel.get()));
        link = new TagMarkerLink(panel.get(), view.get());
        const fs::path file = writeFile("inventory_view.csv", *rfid::formatTagTable(inventory()));
        ASSERT_TRUE(panel->importFile(QString::fromStdString(file.string())));
    }
    void TearDown() override {
        panel.reset();
        view.reset();
    }

    QImage shot(const char* name) {
        view->renderNow();
        QImage img = view->screen()->grabWindow(view->winId()).toImage().convertToFormat(QImage::Format_RGB32);
        img.save(QString::fromStdString((fs::path(SCANTAG_TEST_TMP) / name).string()));
        return img;
    }
    QPoint pixelOf(const Eigen::Vector3d& world) const {
        const auto p = view->projectToWidget(world);
        EXPECT_TRUE(p);
        return p ? QPoint(int(std::floor(p->x())), int(std::floor(p->y()))) : QPoint(-1000, -1000);
    }

    std::unique_ptr<PointCloudView> view;
    std::unique_ptr<TagsPanel> panel;
    TagMarkerLink* link = nullptr;
};

TEST_F(TagsInViewTest, TagsWithPositionsBecomeMarkersThatShowOnScreen) {
    ASSERT_EQ(view->markers().size(), 3u); // the sofa has no position
    EXPECT_EQ(view->markers()[1].id, kEpc[1]);
    EXPECT_EQ(view->markers()[1].text, QString("desk  ") + QChar(0x2026) + "001a86");
    EXPECT_EQ(view->markers()[1].detail, QString("desk\n") + kEpc[1]);
    view->viewTop();
    const QImage img = shot("tags_markers_top.png");
    const auto isMarker = [](QRgb c) { return test::isNear(c, 255, 140, 0, 40); };
    for (const auto& m : view->markers())
        EXPECT_GE(test::fractionMatching(img, pixelOf(m.world), 2, isMarker), 0.8) << m.id.toStdString();
    // The floor under the markers is red / blue, not orange: the check above sees the marker.
    EXPECT_EQ(test::fractionMatching(img, pixelOf({-0.6, -0.5, 0}), 2, isMarker), 0.0);

    panel->markersCheck()->setChecked(false);
    const QImage hidden = shot("tags_markers_hidden.png");
    EXPECT_EQ(test::fractionMatching(hidden, pixelOf(view->markers()[0].world), 2, isMarker), 0.0);
}

TEST_F(TagsInViewTest, SearchFliesToTheMarkerAndHighlightsIt) {
    view->viewTop();
    view->renderNow();
    const auto uri = rfid::decodeEpc(kEpc[2]);
    ASSERT_TRUE(uri.ok());
    EXPECT_EQ(uri->pureUri, "urn:epc:id:sgtin:0614141.812345.6791");
    // By label substring, by URI, by EPC hex (any case): the same single hit.
    for (const QString& q : {QString("CHAIR"), QString::fromStdString(uri->pureUri), QString("4E4000001A87")}) {
        panel->searchEdit()->setText(q);
        ASSERT_EQ(panel->hitList()->count(), 1) << q.toStdString();
        EXPECT_EQ(panel->searchHits(q), QStringList{kEpc[2]}) << q.toStdString();
    }
    panel->searchEdit()->setText("urn:epc:id:sgtin:0614141.812345");
    EXPECT_EQ(panel->hitList()->count(), 4);
    panel->searchEdit()->setText("chair");

    const Eigen::Vector3d before = view->cameraFocalPoint();
    const Eigen::Vector3d target(0.5, 0.6, 0.0);
    EXPECT_GT((before - target).norm(), 0.3);
    QSignalSpy arrived(view.get(), &PointCloudView::flightFinished);
    ASSERT_EQ(panel->hitList()->count(), 1);
    QTest::mouseClick(panel->hitList()->viewport(), Qt::LeftButton, Qt::NoModifier,
                      panel->hitList()->visualItemRect(panel->hitList()->item(0)).center());
    EXPECT_TRUE(view->isFlying()); // a smooth flight, not a jump
    ASSERT_TRUE(arrived.count() > 0 || arrived.wait(3000));
    EXPECT_LT((view->cameraFocalPoint() - target).norm(), 1e-9) << view->cameraFocalPoint().transpose();
    EXPECT_LE(view->cameraDistance(), PointCloudView::kFlyToDistanceM);
    EXPECT_EQ(panel->selectedEpc(), kEpc[2]);
    ASSERT_TRUE(view->highlightedMarker().has_value());
    EXPECT_EQ(view->markers()[*view->highlightedMarker()].id, kEpc[2]);

    // The highlighted marker is drawn in the highlight colour, at the centre of the view now.
    const QImage img = shot("tags_marker_highlight.png");
    const QPoint at = pixelOf(target);
    EXPECT_LT(std::abs(at.x() - view->width() / 2), 3);
    EXPECT_LT(std::abs(at.y() - view->height() / 2), 3);
    const auto isHighlight = [](QRgb c) { return test::isNear(c, 255, 0, 255, 40); };
    EXPECT_GE(test::fractionMatching(img, at, 3, isHighlight), 0.8);

    // Selecting another row in the table moves the highlight there (no flight).
    panel->selectTag(kEpc[0]);
    EXPECT_EQ(view->markers()[*view->highlightedMarker()].id, kEpc[0]);
    panel->selectTag(kEpc[3]); // no position: no marker to highlight
    EXPECT_FALSE(view->highlightedMarker().has_value());
}

TEST_F(TagsInViewTest, ClickingAMarkerSelectsItsTag) {
    view->viewTop();
    view->renderNow();
    const QPoint desk = pixelOf(view->markers()[1].world);
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, desk);
    EXPECT_EQ(panel->selectedEpc(), kEpc[1]);
    ASSERT_TRUE(view->highlightedMarker().has_value());
    EXPECT_EQ(*view->highlightedMarker(), 1u);
    // Far from every marker: the selection stays.
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, QPoint(4, 4));
    EXPECT_EQ(panel->selectedEpc(), kEpc[1]);
    // Edits move the marker with the tag.
    ASSERT_TRUE(panel->table()->model()->setData(cell(*panel, 1, TagColumn::X), "0.1"));
    EXPECT_EQ(view->markers()[1].world, Eigen::Vector3d(0.1, -0.5, 0.0));
    panel->undoStack()->undo();
    EXPECT_EQ(view->markers()[1].world, Eigen::Vector3d(0.6, -0.5, 0.0));
}
