// The project file in the window: save, reopen and compare every session part (scans and poses,
// tags, picks and targets, structure and its corrections); the modified state and the title
// through undo/redo of tag edits from the Edit menu; damaged files refused and left byte-identical;
// and crash recovery from a real `scantag` process killed with SIGKILL after an autosave.
#include "GuiTestFiles.h"
#include "RunProcess.h"
#include "../core/project_test_asserts.h"
#include "../widgets/HandMadeRoom.h"

#include "app/gui/MainWindow.h"
#include "app/gui/ProjectActions.h"
#include "core/model/StructureJson.h"
#include "core/project/ProjectStore.h"
#include "core/rfid/TagTableCsv.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/RegistrationPanel.h"
#include "widgets/panels/ScansPanel.h"
#include "widgets/panels/StructurePanel.h"
#include "widgets/panels/TagTableModel.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/params/ParameterForm.h"
#include "widgets/shell/MessageBar.h"
#include "widgets/shell/PickCollection.h"
#include "widgets/shell/ProjectDocument.h"
#include "widgets/shell/ProjectRecovery.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/shell/StructureCollection.h"
#include "widgets/shell/TagCollection.h"
#include "widgets/tasks/TaskRunner.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <QAction>
#include <QCloseEvent>
#include <QDoubleSpinBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <csignal>
#include <cstring>

using scantag::app::MainWindow;
using scantag::project::testing::readAll;
using scantag::testing::scratchDir;
using scantag::testing::writeAsciiPly;
using scantag::testing::writeText;
namespace w = scantag::widgets;

namespace {

w::ProjectDocument* doc(MainWindow& win) { return win.projectActions()->document(); }
w::TagCollection* tags(MainWindow& win) { return win.findChild<w::TagsPanel*>()->collection(); }
w::PickCollection* picks(MainWindow& win) { return win.findChild<w::RegistrationPanel*>()->collection(); }
w::StructureCollection* structure(MainWindow& win) { return win.findChild<w::StructurePanel*>()->collection(); }

bool waitIdle(MainWindow& win, int ms = 60000) {
    QElapsedTimer t;
    t.start();
    while (win.taskRunner()->isBusy() || win.taskRunner()->queuedCount() > 0 || doc(win)->isBusy()) {
        if (t.elapsed() > ms) return false;
        QTest::qWait(20);
    }
    return true;
}

QString tagTable() {
    return QString::fromStdString(std::string(scantag::rfid::kTagTableHeader)) +
           "\n3074257bf7194e4000001a85,wall,,4.5,,2.6,,,,,,1,#aabbcc,0.5,0.2,1.2,W1,-51.5,2,17\n"
           "3074257bf7194e4000001a86,table,,,,0.75,,1.2,,,,,,,,,,,,\n";
}

// A folder with two PLY scans and a tag table, opened in `win` (one undo step: the tags).
void openSession(MainWindow& win, const QString& dir) {
    writeAsciiPly(dir + "/a.ply", 700);
    writeAsciiPly(dir + "/b.ply", 400);
    writeText(dir + "/tags.csv", tagTable());
    writeText(dir + "/model.json",
              QStringLiteral(R"({"schema":"scantag.model/1","units":"m","scans":[{"name":"a","file":"a.ply"},)"
                             R"({"name":"b","file":"b.ply"}],"tags":{"file":"tags.csv","count":2}})"));
    win.openPaths({dir + "/model.json"});
    ASSERT_TRUE(waitIdle(win));
    ASSERT_EQ(win.scanCollection()->count(), 2);
    ASSERT_EQ(tags(win)->count(), 2);
}

bool saveAsAndWait(MainWindow& win, const QString& file) {
    QSignalSpy saved(doc(win), &w::ProjectDocument::saved);
    doc(win)->saveAs(file);
    return waitIdle(win) && saved.count() == 1;
}

bool openAndWait(MainWindow& win, const QString& file) {
    QSignalSpy opened(doc(win), &w::ProjectDocument::opened);
    win.openPaths({file});
    return waitIdle(win) && opened.count() == 1;
}

bool sameScan(const scantag::Scan& a, const scantag::Scan& b) {
    return a.name == b.name && a.cloud.size() == b.cloud.size() &&
           std::memcmp(a.cloud.positions.data(), b.cloud.positions.data(), a.cloud.size() * 12) == 0 &&
           a.cloud.intensity == b.cloud.intensity && a.cloud.origin == b.cloud.origin;
}

std::string chunkIds(const QString& file) {
    sqlite3* db = nullptr;
    std::string ids;
    if (sqlite3_open_v2(file.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt* q = nullptr;
        sqlite3_prepare_v2(db, "SELECT id FROM scan_chunks ORDER BY id", -1, &q, nullptr);
        while (q && sqlite3_step(q) == SQLITE_ROW) ids += std::to_string(sqlite3_column_int64(q, 0)) + ",";
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return ids;
}

void grab(QWidget& win, const QString& name) {
    QTest::qWait(300);
    win.screen()->grabWindow(win.winId()).save(QStringLiteral("/tmp/projgui-%1.png").arg(name));
}

// Registration state as an operator leaves it: picks in both scans, a renamed and an excluded
// target, one observation left out, and a solve in the history.
w::PickCollection::State registrationState() {
    w::PickCollection::State st;
    auto pick = [](std::string target, std::string scan, Eigen::Vector3d centre) {
        w::TargetPick p;
        p.target = std::move(target);
        p.scan = std::move(scan);
        p.raw = p.centre = centre;
        return p;
    };
    st.picks = {pick("T1", "a", {0.25, 1.5, 0.75}), pick("T2", "a", {2.125, -0.5, 1.0}),
                pick("T1", "b", {1.0, 0.5, 0.625}), pick("T3", "b", {-1.5, 2.0, 0.25})};
    st.targets = {{"T1", "north sphere", false}, {"T2", "", true}, {"T3", "", false}};
    st.excludedObservations = {"T3@b"};
    scantag::project::RegistrationRecord r;
    r.label = "targets, 2 scans";
    r.method = "pick-chain";
    r.rmsM = 0.0015;
    r.poses = {{"a", Eigen::Isometry3d::Identity(), ""}, {"b", std::nullopt, "one common target"}};
    r.targets = {{"T1", 2, 0.0015}};
    st.records.push_back(r);
    return st;
}

std::string structureJson(w::StructureCollection& s) { return scantag::model::detail::structureToJson(s.current()).dump(); }

} // namespace

TEST(GuiProjectFile, SaveReopenGivesTheSameSessionAndSavesThatMoveNoPointsKeepThePoints) {
    const QString dir = scratchDir("project-roundtrip");
    const QString file = dir + "/site.stproj";
    MainWindow win;
    win.show();
    openSession(win, dir);
    const Eigen::Isometry3d pose(Eigen::Translation3d(3.5, -1.25, 0.5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
    win.scanCollection()->setWorldFromScan(1, pose);
    auto edited = tags(win)->at(1);
    edited.label = "T-7";
    tags(win)->setTag(1, edited);
    picks(win)->setState(registrationState());
    w::StructureState st;
    st.present = true;
    st.detected = scantag::testing::handMadeRoom();
    st.source = "detection";
    structure(win)->setState(st);
    ASSERT_TRUE(scantag::project::testing::isOk(structure(win)->addCorrection(scantag::model::SplitWall{"W3", 1.5})));
    ASSERT_TRUE(scantag::project::testing::isOk(structure(win)->addCorrection(scantag::model::DeleteOpening{"O1"})));
    ASSERT_TRUE(saveAsAndWait(win, file));
    EXPECT_EQ(doc(win)->filePath(), file);
    EXPECT_FALSE(doc(win)->isModified());
    EXPECT_FALSE(win.isWindowModified());
    EXPECT_TRUE(win.windowTitle().startsWith("site[*]")) << win.windowTitle().toStdString();
    grab(win, "saved-as");

    MainWindow again;
    again.show();
    ASSERT_TRUE(openAndWait(again, file));
    EXPECT_EQ(doc(again)->filePath(), file);
    EXPECT_FALSE(doc(again)->isModified());
    EXPECT_EQ(again.undoStack()->count(), 0); // opening starts a fresh history
    // Scans and poses.
    ASSERT_EQ(again.scanCollection()->count(), 2);
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& a = *again.scanCollection()->scans()[i];
        const auto& b = *win.scanCollection()->scans()[i];
        EXPECT_TRUE(sameScan(a, b)) << i;
        EXPECT_TRUE(a.worldFromScan.matrix() == b.worldFromScan.matrix()) << i;
    }
    EXPECT_TRUE(again.scanCollection()->scans()[1]->worldFromScan.matrix() == pose.matrix());
    // Tags.
    EXPECT_EQ(tags(again)->tags(), tags(win)->tags());
    EXPECT_EQ(tags(again)->at(1).label, "T-7");
    // Picks, targets, exclusions and the solve history.
    const auto& p0 = picks(win)->state();
    const auto& p1 = picks(again)->state();
    ASSERT_EQ(p1.picks.size(), p0.picks.size());
    for (std::size_t i = 0; i < p0.picks.size(); ++i) {
        EXPECT_EQ(p1.picks[i].target, p0.picks[i].target) << i;
        EXPECT_EQ(p1.picks[i].scan, p0.picks[i].scan) << i;
        EXPECT_TRUE(p1.picks[i].centre == p0.picks[i].centre) << i;
    }
    EXPECT_EQ(p1.targets, p0.targets);
    EXPECT_EQ(picks(again)->displayName("T1"), "north sphere");
    EXPECT_EQ(p1.excludedObservations, p0.excludedObservations);
    ASSERT_EQ(p1.records.size(), 1u);
    EXPECT_EQ(p1.records[0].label, p0.records[0].label);
    EXPECT_EQ(p1.records[0].method, p0.records[0].method);
    EXPECT_EQ(p1.records[0].rmsM, p0.records[0].rmsM);
    ASSERT_EQ(p1.records[0].poses.size(), 2u);
    EXPECT_TRUE(p1.records[0].poses[0].worldFromScan.has_value());
    EXPECT_FALSE(p1.records[0].poses[1].worldFromScan.has_value());
    EXPECT_EQ(p1.records[0].poses[1].reason, "one common target");
    // The structure as detected, its corrections, and the corrected result.
    ASSERT_TRUE(structure(again)->hasStructure());
    EXPECT_EQ(structure(again)->corrections(), structure(win)->corrections());
    EXPECT_EQ(structureJson(*structure(again)), structureJson(*structure(win)));
    ASSERT_EQ(structure(again)->state().detected.walls.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(structure(again)->state().detected.walls[i].labels.cells, structure(win)->state().detected.walls[i].labels.cells);

    // A tag edit only: saved in place, the point chunks untouched (the scans are the objects read).
    const std::string before = chunkIds(file);
    ASSERT_FALSE(before.empty());
    auto renamed = tags(again)->at(0);
    renamed.label = "W1 north";
    tags(again)->setTag(0, renamed);
    QSignalSpy saved(doc(again), &w::ProjectDocument::saved);
    again.projectActions()->saveAction()->trigger();
    ASSERT_TRUE(waitIdle(again));
    ASSERT_EQ(saved.count(), 1);
    EXPECT_EQ(chunkIds(file), before);
    // A pose change: the moved scan is a new object, saved again; the file holds the new pose.
    const Eigen::Isometry3d moved(Eigen::Translation3d(0, 0, 2));
    again.scanCollection()->setWorldFromScan(0, moved);
    again.projectActions()->saveAction()->trigger();
    ASSERT_TRUE(waitIdle(again));
    ASSERT_EQ(saved.count(), 2);
    auto back = scantag::project::loadProject(file.toStdString());
    ASSERT_TRUE(scantag::project::testing::isOk(back));
    EXPECT_TRUE(back->scans[0]->worldFromScan.matrix() == moved.matrix());
    EXPECT_TRUE(back->scans[1]->worldFromScan.matrix() == pose.matrix());
    EXPECT_TRUE(sameScan(*back->scans[0], *win.scanCollection()->scans()[0]));
    EXPECT_EQ(back->tags[0].label, "W1 north");
}

// The project keeps the parameters its results came from (issue 16: no one wrote the parameter
// sets): the structure form's voxel size and the registration's sphere radius as the operator set
// them are in the file, and a window opening it shows them.
TEST(GuiProjectFile, SaveReopenKeepsTheParameterSets) {
    const QString dir = scratchDir("project-params");
    const QString file = dir + "/params.stproj";
    MainWindow win;
    win.show();
    openSession(win, dir);
    auto* voxel = qobject_cast<QDoubleSpinBox*>(win.findChild<w::StructurePanel*>()->parameterForm()->editorFor("voxel_size_m"));
    ASSERT_TRUE(voxel);
    voxel->setValue(0.035);
    win.findChild<w::RegistrationPanel*>()->setSphereRadiusM(0.05);
    auto rigForm = [](MainWindow& m) {
        return m.scansPanel()->importOptions()->findChild<w::ParameterForm*>("importParams_rig-rotating-platform");
    };
    ASSERT_TRUE(rigForm(win));
    auto* rangeMax = qobject_cast<QDoubleSpinBox*>(rigForm(win)->editorFor("range_max_m"));
    ASSERT_TRUE(rangeMax);
    rangeMax->setValue(9.0);
    ASSERT_TRUE(saveAsAndWait(win, file));
    EXPECT_FALSE(doc(win)->isModified());
    auto back = scantag::project::loadProject(file.toStdString());
    ASSERT_TRUE(scantag::project::testing::isOk(back));
    EXPECT_TRUE(back->parameterSets.count("structure"));
    EXPECT_TRUE(back->parameterSets.count("target_fit"));
    rangeMax->setValue(8.5); // after the save: not in the file, and unsaved work
    EXPECT_TRUE(doc(win)->isModified());
    ASSERT_TRUE(saveAsAndWait(win, dir + "/params-later.stproj"));

    MainWindow again;
    again.show();
    ASSERT_TRUE(openAndWait(again, file));
    auto* panel = again.findChild<w::StructurePanel*>();
    EXPECT_DOUBLE_EQ(panel->parameterForm()->parameters().getDouble("voxel_size_m"), 0.035);
    auto* shown = qobject_cast<QDoubleSpinBox*>(panel->parameterForm()->editorFor("voxel_size_m"));
    ASSERT_TRUE(shown);
    EXPECT_DOUBLE_EQ(shown->value(), 0.035);
    EXPECT_DOUBLE_EQ(again.findChild<w::RegistrationPanel*>()->sphereRadiusM(), 0.05);
    ASSERT_TRUE(rigForm(again));
    EXPECT_DOUBLE_EQ(rigForm(again)->parameters().getDouble("range_max_m"), 9.0);
    EXPECT_FALSE(doc(again)->isModified());
}

TEST(GuiProjectFile, TagEditsThroughTheEditMenuDriveTheCleanStateAndTheTitle) {
    const QString dir = scratchDir("project-undo");
    MainWindow win;
    win.show();
    openSession(win, dir);
    EXPECT_TRUE(doc(win)->isModified()); // scans loaded, not saved yet
    EXPECT_TRUE(win.isWindowModified());
    EXPECT_TRUE(win.windowTitle().startsWith("Untitled[*]")) << win.windowTitle().toStdString();
    ASSERT_TRUE(saveAsAndWait(win, dir + "/undo.stproj"));
    EXPECT_FALSE(win.isWindowModified());
    EXPECT_TRUE(win.undoStack()->isClean());

    auto* model = win.findChild<w::TagsPanel*>()->tableModel();
    auto* undo = win.findChild<QAction*>(QStringLiteral("editUndo"));
    auto* redo = win.findChild<QAction*>(QStringLiteral("editRedo"));
    ASSERT_TRUE(model && undo && redo);
    const int labelColumn = int(w::TagColumn::Label);
    ASSERT_TRUE(model->setData(model->index(0, labelColumn), QStringLiteral("north wall")));
    EXPECT_TRUE(win.isWindowModified());
    grab(win, "title-modified");
    undo->trigger();
    EXPECT_FALSE(win.isWindowModified());
    EXPECT_EQ(tags(win)->at(0).label, "W1");
    redo->trigger();
    EXPECT_TRUE(win.isWindowModified());
    EXPECT_EQ(tags(win)->at(0).label, "north wall");
    ASSERT_TRUE(model->setData(model->index(1, labelColumn), QStringLiteral("desk")));
    undo->trigger();
    undo->trigger();
    EXPECT_FALSE(win.isWindowModified()); // back at the saved state
    undo->trigger();                       // before the save: the tag import undone
    EXPECT_TRUE(win.isWindowModified());
    EXPECT_EQ(tags(win)->count(), 0);
    redo->trigger();
    EXPECT_FALSE(win.isWindowModified());
    redo->trigger();
    EXPECT_TRUE(win.isWindowModified());

    // Saving stores the history's names and position (the commands themselves cannot be stored).
    QSignalSpy saved(doc(win), &w::ProjectDocument::saved);
    win.projectActions()->saveAction()->trigger();
    ASSERT_TRUE(waitIdle(win));
    ASSERT_EQ(saved.count(), 1);
    EXPECT_FALSE(win.isWindowModified());
    auto c = scantag::project::loadProject((dir + "/undo.stproj").toStdString());
    ASSERT_TRUE(scantag::project::testing::isOk(c));
    ASSERT_EQ(c->undoCheckpoints.size(), 3u);
    EXPECT_EQ(QString::fromStdString(c->undoCheckpoints[0].label), win.undoStack()->text(0));
    EXPECT_EQ(c->undoCheckpoints[1].data, R"({"applied":true})");
    EXPECT_EQ(c->undoCheckpoints[2].data, R"({"applied":false})");
    EXPECT_EQ(c->metadata.at("undo.index"), "2");

    // Closing: Cancel keeps the window, Discard closes it.
    ASSERT_TRUE(model->setData(model->index(0, labelColumn), QStringLiteral("east wall")));
    int asked = 0;
    win.projectActions()->setAsker([&](const QString&) { return ++asked == 1 ? QMessageBox::Cancel : QMessageBox::Discard; });
    EXPECT_FALSE(win.close());
    EXPECT_TRUE(win.isVisible());
    EXPECT_TRUE(win.close());
    EXPECT_EQ(asked, 2);
}

TEST(GuiProjectFile, DamagedForeignAndNewerFilesAreRefusedUnchangedAndTheSessionStays) {
    const QString dir = scratchDir("project-corrupt");
    MainWindow win;
    win.show();
    openSession(win, dir);
    const QString good = dir + "/good.stproj";
    ASSERT_TRUE(saveAsAndWait(win, good));
    const std::string bytes = readAll(good.toStdString());

    struct Case { QString name; std::string content; QString expect; };
    std::string newer = bytes;
    newer[60] = 0, newer[61] = 0, newer[62] = 0, newer[63] = 99; // user_version 99, big-endian
    std::string flipped = bytes;
    for (std::size_t i = 65536; i < flipped.size() && i < 65536 + 4000; ++i) flipped[i] = char(~flipped[i]);
    const std::vector<Case> cases = {
        {"truncated.stproj", bytes.substr(0, bytes.size() / 3), "truncated.stproj"},
        {"text.stproj", "not a project at all\n", "not a SQLite database"},
        {"newer.stproj", newer, "newer ScanTag Studio"},
        {"flipped.stproj", flipped, "flipped.stproj"},
    };
    // A foreign SQLite database, not ScanTag's.
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open((dir + "/foreign.stproj").toUtf8().constData(), &db), SQLITE_OK);
        sqlite3_exec(db, "CREATE TABLE t(x); INSERT INTO t VALUES(1);", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    std::vector<std::pair<QString, QString>> all;
    for (const auto& c : cases) {
        QFile f(dir + "/" + c.name);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(c.content.data(), qint64(c.content.size()));
        all.push_back({dir + "/" + c.name, c.expect});
    }
    all.push_back({dir + "/foreign.stproj", "not a ScanTag project"});
    for (const auto& [path, expect] : all) {
        const std::string before = readAll(path.toStdString());
        QSignalSpy failed(doc(win), &w::ProjectDocument::failed);
        win.projectActions()->openProject(path);
        ASSERT_TRUE(waitIdle(win)) << path.toStdString();
        ASSERT_EQ(failed.count(), 1) << path.toStdString();
        const QString message = failed.front().at(1).toString();
        EXPECT_TRUE(message.contains(QFileInfo(path).fileName())) << message.toStdString();
        EXPECT_TRUE(message.contains(expect)) << path.toStdString() << ": " << message.toStdString();
        EXPECT_TRUE(win.messageBar()->isVisible());
        EXPECT_TRUE(win.messageBar()->text().contains(QFileInfo(path).fileName()));
        EXPECT_TRUE(readAll(path.toStdString()) == before) << path.toStdString() << " was modified";
        // The session is what it was.
        EXPECT_EQ(doc(win)->filePath(), good);
        EXPECT_EQ(win.scanCollection()->count(), 2);
        EXPECT_EQ(tags(win)->count(), 2);
        if (path.endsWith("truncated.stproj")) grab(win, "corrupt-error");
    }
    bool logged = false;
    for (int i = 0; i < win.logPanel()->entryCount(); ++i) logged = logged || win.logPanel()->entryText(i).contains("newer.stproj");
    EXPECT_TRUE(logged);
}

// A real crash: a saved project (two scans) is opened by a `scantag` child, which loads a third
// scan, autosaves it into the recovery folder and is killed with SIGKILL. `markers` gets the
// session markers it left.
void crashASession(const QString& dir, const QString& recoveryDir, const QString& file, QStringList& markers) {
    {
        MainWindow win;
        win.show();
        openSession(win, dir);
        ASSERT_TRUE(saveAsAndWait(win, file));
    } // a clean exit: no marker left
    EXPECT_TRUE(QDir(recoveryDir).entryList({"session-*.json"}, QDir::Files).isEmpty());
    writeAsciiPly(dir + "/extra.ply", 300);

    // The child opens the project, then a scan (a change, so it autosaves), and is killed.
    const std::string bin = SCANTAG_BIN_DIR "/scantag";
    const int pid = scantag::testing::startProcess(bin, {file.toStdString(), (dir + "/extra.ply").toStdString()},
                                                   (dir + "/child.log").toStdString());
    ASSERT_GT(pid, 0);
    QElapsedTimer t;
    t.start();
    while (markers.isEmpty() && t.elapsed() < 60000) {
        QTest::qWait(100);
        markers = QDir(recoveryDir).entryList({"session-*.json"}, QDir::Files);
    }
    const auto killed = scantag::testing::killAndReap(pid, SIGKILL);
    ASSERT_FALSE(markers.isEmpty()) << readAll((dir + "/child.log").toStdString());
    EXPECT_TRUE(killed.signalled);
    // The autosave went to the recovery file: the user's project still holds its two scans.
    auto userFile = scantag::project::loadProject(file.toStdString());
    ASSERT_TRUE(scantag::project::testing::isOk(userFile));
    EXPECT_EQ(userFile->scans.size(), 2u);
}

TEST(GuiProjectFile, AKilledSessionIsOfferedForRecoveryAndRecoversItsAutosavedState) {
    const QString dir = scratchDir("project-crash");
    const QString recoveryDir = dir + "/recovery";
    qputenv("SCANTAG_RECOVERY_DIR", recoveryDir.toLocal8Bit());
    qputenv("SCANTAG_AUTOSAVE_MS", "400");
    // The project the child opens, saved here first.
    const QString file = dir + "/crash.stproj";
    QStringList markers;
    ASSERT_NO_FATAL_FAILURE(crashASession(dir, recoveryDir, file, markers));

    MainWindow win;
    win.show();
    ASSERT_TRUE(win.messageBar()->isVisible());
    EXPECT_TRUE(win.messageBar()->text().contains("did not close properly")) << win.messageBar()->text().toStdString();
    const auto buttons = win.messageBar()->actionButtons();
    ASSERT_EQ(buttons.size(), 2);
    EXPECT_EQ(buttons[0]->text(), "Recover");
    EXPECT_EQ(buttons[1]->text(), "Discard");
    grab(win, "recovery-offer");
    // An offer is a question, not a problem: it must not wear the error colour.
    const QColor offerTone = win.messageBar()->palette().color(QPalette::Window);
    QSignalSpy opened(doc(win), &w::ProjectDocument::opened);
    buttons[0]->click();
    ASSERT_TRUE(waitIdle(win));
    ASSERT_EQ(opened.count(), 1);
    ASSERT_EQ(win.scanCollection()->count(), 3); // the project's two and the one loaded before the crash
    EXPECT_EQ(win.scanCollection()->scans()[2]->name, "extra");
    EXPECT_EQ(tags(win)->count(), 2);
    EXPECT_EQ(doc(win)->filePath(), file); // Save goes to the user's project, not the recovery file
    EXPECT_TRUE(doc(win)->isModified());
    EXPECT_TRUE(win.windowTitle().startsWith("crash[*]"));
    EXPECT_FALSE(QFileInfo::exists(recoveryDir + "/" + markers.front())); // the crashed session's files are gone
    win.messageBar()->showProblems(QStringLiteral("a problem"), {});
    EXPECT_NE(win.messageBar()->palette().color(QPalette::Window), offerTone);
    win.projectActions()->setAsker([](const QString&) { return QMessageBox::Discard; });
    qunsetenv("SCANTAG_RECOVERY_DIR");
    qunsetenv("SCANTAG_AUTOSAVE_MS");
}

// Discard throws the autosave away: the marker and the recovery file go, nothing is opened, the
// user's project keeps its two scans, and the next start offers nothing.
TEST(GuiProjectFile, DiscardingTheRecoveryOfferRemovesTheAutosaveAndOpensNothing) {
    const QString dir = scratchDir("project-crash-discard");
    const QString recoveryDir = dir + "/recovery";
    qputenv("SCANTAG_RECOVERY_DIR", recoveryDir.toLocal8Bit());
    qputenv("SCANTAG_AUTOSAVE_MS", "400");
    const QString file = dir + "/crash.stproj";
    QStringList markers;
    ASSERT_NO_FATAL_FAILURE(crashASession(dir, recoveryDir, file, markers));
    const auto sessions = w::recovery::leftBehind();
    ASSERT_EQ(sessions.size(), 1);
    const QString recoveryFile = sessions.front().recoveryFile;
    ASSERT_TRUE(QFileInfo::exists(recoveryFile));
    {
        MainWindow win;
        win.show();
        ASSERT_TRUE(win.messageBar()->isVisible());
        const auto buttons = win.messageBar()->actionButtons();
        ASSERT_EQ(buttons.size(), 2);
        ASSERT_EQ(buttons[1]->text(), "Discard");
        QSignalSpy opened(doc(win), &w::ProjectDocument::opened);
        buttons[1]->click();
        QTest::qWait(200);
        EXPECT_FALSE(win.messageBar()->isVisible());
        EXPECT_EQ(opened.count(), 0);
        EXPECT_EQ(win.scanCollection()->count(), 0);
        EXPECT_TRUE(doc(win)->filePath().isEmpty());
        EXPECT_FALSE(QFileInfo::exists(recoveryDir + "/" + markers.front()));
        EXPECT_FALSE(QFileInfo::exists(recoveryFile));
        bool logged = false;
        for (int i = 0; i < win.logPanel()->entryCount(); ++i) logged = logged || win.logPanel()->entryText(i).contains("Discarded");
        EXPECT_TRUE(logged);
    }
    EXPECT_TRUE(w::recovery::leftBehind().isEmpty());
    auto userFile = scantag::project::loadProject(file.toStdString());
    ASSERT_TRUE(scantag::project::testing::isOk(userFile));
    EXPECT_EQ(userFile->scans.size(), 2u);
    MainWindow again;
    again.show();
    EXPECT_FALSE(again.messageBar()->isVisible());
    qunsetenv("SCANTAG_RECOVERY_DIR");
    qunsetenv("SCANTAG_AUTOSAVE_MS");
}
