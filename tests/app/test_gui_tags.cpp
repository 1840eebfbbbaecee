// Opening a project whose model.json lists a tag table shows its tags in the Tags panel and as
// markers in the view, as `scantag-cli run --tags` leaves it; a broken table is reported by name.
#include "GuiTestFiles.h"

#include "app/gui/MainWindow.h"
#include "core/rfid/TagTableCsv.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/shell/TagCollection.h"
#include "widgets/tasks/TaskRunner.h"
#include "widgets/view/PointCloudView.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QSignalSpy>
#include <QUndoStack>

using scantag::app::MainWindow;
using scantag::testing::scratchDir;
using scantag::testing::writeAsciiPly;
using scantag::testing::writeText;
namespace w = scantag::widgets;

namespace {

bool openAndWait(MainWindow& win, const QStringList& paths) {
    QSignalSpy idle(win.taskRunner(), &w::TaskRunner::idle);
    win.openPaths(paths);
    return idle.count() > 0 || idle.wait(20000);
}

QString tagTable() {
    return QString::fromStdString(std::string(scantag::rfid::kTagTableHeader)) +
           "\n3074257bf7194e4000001a85,wall,,4.5,,2.6,,,,,,1,#aabbcc,0.5,0.2,1.2,W1,-51.5,2,17\n"
           "3074257bf7194e4000001a86,table,,,,0.75,,1.2,,,,,,,,,,,,\n";
}

QString modelJson(const QString& tagsEntry) {
    return QStringLiteral(R"({"schema":"scantag.model/1","units":"m","scans":[{"name":"s","file":"s.ply"}])") +
           (tagsEntry.isEmpty() ? QString() : QStringLiteral(",\"tags\":") + tagsEntry) + QStringLiteral("}");
}

} // namespace

TEST(GuiTags, ModelJsonWithATagTableShowsItsTagsAndMarkers) {
    const QString dir = scratchDir("tags-project");
    writeAsciiPly(dir + "/s.ply", 200);
    writeText(dir + "/tags.csv", tagTable());
    writeText(dir + "/model.json", modelJson(R"({"file":"tags.csv","count":2})"));
    MainWindow win;
    win.show();
    ASSERT_TRUE(openAndWait(win, {dir + "/model.json"}));
    auto* panel = win.findChild<w::TagsPanel*>();
    ASSERT_NE(panel, nullptr);
    ASSERT_EQ(panel->collection()->count(), 2);
    EXPECT_EQ(panel->collection()->at(0).label, "W1");
    ASSERT_EQ(win.view()->markers().size(), 1u); // only the wall tag has a position
    EXPECT_EQ(win.view()->markers()[0].world, Eigen::Vector3d(0.5, 0.2, 1.2));
    // Loading is one undo step, as an import is.
    EXPECT_EQ(panel->undoStack()->count(), 1);
    EXPECT_TRUE(panel->undoStack()->undoText().startsWith("Load tags from")) << panel->undoStack()->undoText().toStdString();
}

TEST(GuiTags, BrokenOrMissingTagTablesAreReportedAndTheScansStillOpen) {
    const QString dir = scratchDir("tags-broken");
    writeAsciiPly(dir + "/s.ply", 200);
    writeText(dir + "/bad.csv", QStringLiteral("epc,element\n1,2\n"));
    writeText(dir + "/model.json", modelJson(R"({"file":"bad.csv","count":2})"));
    MainWindow win;
    win.show();
    ASSERT_TRUE(openAndWait(win, {dir}));
    auto* panel = win.findChild<w::TagsPanel*>();
    EXPECT_EQ(panel->collection()->count(), 0);
    EXPECT_EQ(win.view()->scanCount(), 1u);
    bool named = false;
    for (int i = 0; i < win.logPanel()->entryCount(); ++i) named = named || win.logPanel()->entryText(i).contains("bad.csv");
    EXPECT_TRUE(named);

    writeText(dir + "/model.json", modelJson(R"({"file":"gone.csv"})"));
    MainWindow win2;
    win2.show();
    ASSERT_TRUE(openAndWait(win2, {dir}));
    EXPECT_EQ(win2.findChild<w::TagsPanel*>()->collection()->count(), 0);
    EXPECT_EQ(win2.view()->scanCount(), 1u);
    named = false;
    for (int i = 0; i < win2.logPanel()->entryCount(); ++i) named = named || win2.logPanel()->entryText(i).contains("gone.csv");
    EXPECT_TRUE(named);
}

TEST(GuiTags, TagEditsGoOnTheWindowsUndoStackAndTheEditMenuUndoesThem) {
    const QString dir = scratchDir("tags-undo");
    writeAsciiPly(dir + "/s.ply", 200);
    writeText(dir + "/tags.csv", tagTable());
    writeText(dir + "/model.json", modelJson(R"({"file":"tags.csv","count":2})"));
    MainWindow win;
    win.show();
    ASSERT_TRUE(openAndWait(win, {dir + "/model.json"}));
    auto* panel = win.findChild<w::TagsPanel*>();
    ASSERT_NE(panel, nullptr);
    ASSERT_EQ(panel->undoStack(), win.undoStack());
    ASSERT_EQ(win.undoStack()->count(), 1);
    auto* undo = win.findChild<QAction*>(QStringLiteral("editUndo"));
    auto* redo = win.findChild<QAction*>(QStringLiteral("editRedo"));
    ASSERT_NE(undo, nullptr);
    ASSERT_NE(redo, nullptr);
    EXPECT_TRUE(undo->isEnabled());
    EXPECT_TRUE(undo->text().contains("Load tags from")) << undo->text().toStdString();
    undo->trigger();
    EXPECT_EQ(panel->collection()->count(), 0);
    EXPECT_TRUE(win.view()->markers().empty());
    EXPECT_FALSE(undo->isEnabled());
    redo->trigger();
    EXPECT_EQ(panel->collection()->count(), 2);
    EXPECT_EQ(win.view()->markers().size(), 1u);
    EXPECT_NE(win.findChild<QWidget*>(QStringLiteral("undoHistory")), nullptr);
}
