// The main window as a user meets it: six docks, the welcome page, colour actions driving the view,
// files that fail to open reported by name while the others open, and the layout remembered.
#include "GuiTestFiles.h"

#include "app/gui/MainWindow.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/ScansPanel.h"
#include "widgets/panels/WelcomePanel.h"
#include "widgets/shell/MessageBar.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/tasks/TaskRunner.h"
#include "widgets/view/PointCloudView.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTableWidget>
#include <QTest>

using scantag::app::MainWindow;
using scantag::testing::scratchDir;
using scantag::testing::writeAsciiPly;
using scantag::testing::writeText;
namespace w = scantag::widgets;

namespace {

void clearSettings() { QSettings(QStringLiteral("ScanTag"), QStringLiteral("ScanTag Studio")).clear(); }

// Opens `paths` and waits until the runner has gone idle (event-driven via QSignalSpy).
bool openAndWait(MainWindow& win, const QStringList& paths) {
    QSignalSpy idle(win.taskRunner(), &w::TaskRunner::idle);
    win.openPaths(paths);
    return idle.count() > 0 || idle.wait(20000);
}

bool logHas(const w::LogPanel* log, const QString& level, const QString& needle) {
    for (int i = 0; i < log->entryCount(); ++i) {
        const QString t = log->entryText(i);
        if (t.startsWith(level) && t.contains(needle)) return true;
    }
    return false;
}

QString logDump(const w::LogPanel* log) {
    QStringList lines;
    for (int i = 0; i < log->entryCount(); ++i) lines << log->entryText(i);
    return lines.join('\n');
}

} // namespace

TEST(GuiMainWindow, ConstructsWithItsDocksAndTheWelcomePage) {
    clearSettings();
    MainWindow win;
    QStringList names;
    for (auto* dock : win.findChildren<QDockWidget*>()) names << dock->objectName();
    names.sort();
    EXPECT_EQ(names, (QStringList{"logDock", "registrationDock", "reviewDock", "scansDock", "structureDock", "tagsDock",
                                   "undoHistoryDock"}));
    EXPECT_EQ(win.centralStack()->currentWidget(), win.welcomePanel());
    EXPECT_EQ(win.scansPanel()->rowCount(), 0);
    QStringList menus;
    for (QAction* a : win.menuBar()->actions()) menus << a->text();
    EXPECT_EQ(menus, (QStringList{"&File", "&Edit", "&View", "&Help"}));
    // Shortcuts a user sees next to the menu entries.
    QMap<QString, QKeySequence> shortcuts;
    for (QAction* a : win.findChildren<QAction*>()) shortcuts[a->text()] = a->shortcut();
    EXPECT_EQ(shortcuts.value("&Open scans..."), QKeySequence(QKeySequence::Open));
    EXPECT_EQ(shortcuts.value("&Quit"), QKeySequence("Ctrl+Q"));
    EXPECT_EQ(shortcuts.value("&Fit all"), QKeySequence("F"));
    EXPECT_EQ(win.findChild<QAction*>("editUndo")->shortcut(), QKeySequence(QKeySequence::Undo));
    EXPECT_EQ(win.findChild<QAction*>("editRedo")->shortcut(), QKeySequence(QKeySequence::Redo));
}

TEST(GuiMainWindow, ColourActionsSwitchTheViewAndFollowIt) {
    clearSettings();
    MainWindow win;
    win.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&win));
    QAction* height = win.colourAction("colourHeight");
    QAction* scan = win.colourAction("colourScan");
    ASSERT_TRUE(height && scan);
    EXPECT_EQ(height->shortcut(), QKeySequence("Ctrl+4"));
    height->trigger();
    EXPECT_EQ(win.view()->colourMode(), w::ColourMode::Height);
    EXPECT_TRUE(height->isChecked());
    scan->trigger();
    EXPECT_EQ(win.view()->colourMode(), w::ColourMode::Scan);
    EXPECT_FALSE(height->isChecked());
    // The other direction: the view changes (e.g. by key) and the menu follows.
    win.view()->setColourMode(w::ColourMode::Intensity);
    EXPECT_TRUE(win.colourAction("colourIntensity")->isChecked());
}

TEST(GuiMainWindow, BadFilesAreLoggedByNameAndTheOthersStillOpen) {
    clearSettings();
    const QString dir = scratchDir("badfiles");
    const QString good = dir + "/good_room.ply";
    const QString garbage = dir + "/garbage.ply";
    const QString missing = dir + "/does_not_exist.ply";
    writeAsciiPly(good, 500);
    writeText(garbage, "this is not a point cloud\n\x01\x02\x03");
    MainWindow win;
    win.show();
    ASSERT_TRUE(openAndWait(win, {missing, garbage, good}));
    const auto* log = win.logPanel();
    EXPECT_TRUE(logHas(log, "Error", "does_not_exist.ply")) << logDump(log).toStdString();
    EXPECT_TRUE(logHas(log, "Error", "garbage.ply")) << logDump(log).toStdString();
    EXPECT_TRUE(win.messageBar()->isVisible());
    EXPECT_TRUE(win.messageBar()->text().contains("garbage.ply"));
    EXPECT_TRUE(win.isVisible());
    ASSERT_EQ(win.scanCollection()->count(), 1) << logDump(log).toStdString();
    EXPECT_EQ(win.scansPanel()->rowCount(), 1);
    EXPECT_EQ(win.scansPanel()->cellText(0, 1), "good_room.ply");
    EXPECT_EQ(win.scansPanel()->cellText(0, 4), "unorganised");
    EXPECT_EQ(win.view()->pointCount(), 500u);
    EXPECT_EQ(win.centralStack()->currentWidget(), win.view());
}

TEST(GuiMainWindow, ProjectFolderLoadsScansWithTheirPoses) {
    clearSettings();
    const QString dir = scratchDir("project");
    QDir().mkpath(dir + "/scans");
    writeAsciiPly(dir + "/scans/a.ply", 300);
    writeAsciiPly(dir + "/scans/b.ply", 200);
    writeText(dir + "/model.json", R"({"schema":"scantag.model/1","scans":[
        {"name":"Station A","file":"scans/a.ply","points":300,"world_from_scan":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
        {"name":"Station B","file":"scans/b.ply","points":200,"world_from_scan":[1,0,0,5, 0,1,0,-2, 0,0,1,0.5, 0,0,0,1]},
        {"name":"Lost","file":"scans/missing.ply"}]})");
    MainWindow win;
    win.show();
    ASSERT_TRUE(openAndWait(win, {dir}));
    const auto& scans = win.scanCollection()->scans();
    ASSERT_EQ(scans.size(), 2u) << logDump(win.logPanel()).toStdString();
    EXPECT_EQ(scans[0]->name, "Station A");
    EXPECT_EQ(scans[1]->name, "Station B");
    EXPECT_TRUE(scans[1]->worldFromScan.translation().isApprox(Eigen::Vector3d(5, -2, 0.5)));
    EXPECT_TRUE(logHas(win.logPanel(), "Error", "missing.ply"));
    // The panel shows each pose, and its check boxes hide and show scans in the view.
    EXPECT_EQ(win.scansPanel()->cellText(0, 5), "identity");
    EXPECT_EQ(win.scansPanel()->cellText(1, 5), QString::fromUtf8("(5.000, -2.000, 0.500) m, yaw 0.00°"));
    win.scansPanel()->table()->item(1, 0)->setCheckState(Qt::Unchecked);
    EXPECT_FALSE(win.view()->isScanVisible(1));
    EXPECT_EQ(win.view()->drawnPointCount(), 300u);
    win.scansPanel()->table()->item(1, 0)->setCheckState(Qt::Checked);
    EXPECT_TRUE(win.view()->isScanVisible(1));
    // Removing a scan through the panel updates the collection and the view.
    win.scansPanel()->table()->selectRow(0);
    win.scansPanel()->removeButton()->click();
    ASSERT_EQ(win.scanCollection()->count(), 1);
    EXPECT_EQ(win.scanCollection()->scans()[0]->name, "Station B");
    EXPECT_EQ(win.view()->pointCount(), 200u);
}

TEST(GuiMainWindow, GeometryAndDockStateAreRestored) {
    clearSettings();
    QRect saved;
    {
        MainWindow first;
        first.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
        first.setGeometry(120, 90, 1234, 777);
        QTest::qWait(50);
        first.findChild<QDockWidget*>("tagsDock")->hide();
        saved = first.geometry();
        first.close(); // closeEvent saves
    }
    EXPECT_TRUE(QFile::exists(QSettings(QStringLiteral("ScanTag"), QStringLiteral("ScanTag Studio")).fileName()));
    MainWindow second;
    EXPECT_EQ(second.size(), saved.size());
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    EXPECT_EQ(second.geometry().size(), saved.size());
    EXPECT_FALSE(second.findChild<QDockWidget*>("tagsDock")->isVisible());
    EXPECT_TRUE(second.findChild<QDockWidget*>("scansDock")->isVisible());
}

TEST(GuiMainWindow, WelcomePageOpensTheSampleProjectAndRemembersIt) {
    clearSettings();
    const QString dir = scratchDir("sample");
    writeAsciiPly(dir + "/scan_00.ply", 120);
    writeText(dir + "/model.json",
              R"({"schema":"scantag.model/1","scans":[{"name":"scan_00","file":"scan_00.ply","points":120}]})");
    qputenv("SCANTAG_SAMPLE_DIR", dir.toLocal8Bit());
    MainWindow win;
    qunsetenv("SCANTAG_SAMPLE_DIR");
    win.show();
    ASSERT_TRUE(win.welcomePanel()->sampleButton()->isEnabled());
    QSignalSpy idle(win.taskRunner(), &w::TaskRunner::idle);
    win.welcomePanel()->sampleButton()->click();
    ASSERT_TRUE(idle.wait(20000));
    ASSERT_EQ(win.scanCollection()->count(), 1) << logDump(win.logPanel()).toStdString();
    EXPECT_EQ(win.centralStack()->currentWidget(), win.view());
    const QStringList recent =
        QSettings(QStringLiteral("ScanTag"), QStringLiteral("ScanTag Studio")).value("recentFiles").toStringList();
    EXPECT_EQ(recent, QStringList{QDir(dir).absolutePath()});
}

TEST(GuiMainWindow, ClosingWhileLoadingCancelsAndWaits) {
    clearSettings();
    const QString dir = scratchDir("shutdown");
    writeAsciiPly(dir + "/big.ply", 400'000);
    QElapsedTimer clock;
    {
        MainWindow win;
        win.show();
        win.openPaths({dir + "/big.ply", dir + "/big.ply", dir + "/big.ply"});
        EXPECT_TRUE(win.taskRunner()->isBusy());
        clock.start();
        win.close();
    } // ~MainWindow: cancels, waits for the worker, calls no callbacks into the dead window
    EXPECT_LT(clock.elapsed(), 10000);
}
