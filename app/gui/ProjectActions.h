#pragma once
// ProjectActions: the File menu's project entries (New project, Open project..., Save, Save As...,
// autosave interval) around one ProjectDocument, and what the window shows of it: the title
// ("name[*] — ScanTag Studio", '*' while modified), the question on closing or replacing unsaved
// work (Save / Discard / Cancel), errors in the message bar and the Log, .stproj files in the
// recent files, and the offer to recover a crashed session (message bar: Recover / Discard).
// Kept out of MainWindow so the window only routes to it. GUI thread only.
#include <QMessageBox>
#include <QObject>
#include <QStringList>

#include <functional>

class QAction;
class QCloseEvent;
class QMainWindow;
class QMenu;
class QUndoStack;

namespace scantag::widgets {
class LogPanel;
class MessageBar;
class ProjectDocument;
class RecentFiles;
class TaskRunner;
} // namespace scantag::widgets

namespace scantag::app {

class ProjectActions : public QObject {
    Q_OBJECT
public:
    // Adds the actions at the top of `fileMenu`.
    ProjectActions(QMainWindow* window, QMenu* fileMenu, widgets::TaskRunner* runner, QUndoStack* undo,
                   widgets::MessageBar* messageBar, widgets::LogPanel* log, widgets::RecentFiles* recent);

    widgets::ProjectDocument* document() const { return doc_; }

    static bool isProjectFile(const QString& path);
    // Opens the first .stproj among `paths` (asking about unsaved work first) and returns the
    // other paths, for the scan loader.
    QStringList takeProjects(const QStringList& paths);
    // Asks about unsaved work, then opens `file`.
    void openProject(const QString& file);
    // For closeEvent: true if the window may close now. Choosing Save starts the save, refuses
    // this close and closes the window once the save has succeeded.
    bool confirmClose(QCloseEvent* event);
    // Looks for sessions left by a crash and offers the newest in the message bar.
    void offerRecovery();

    // Test seams: the Save / Discard / Cancel question and the Save As file dialog.
    void setAsker(std::function<QMessageBox::StandardButton(const QString& question)> ask) { ask_ = std::move(ask); }
    void setSaveAsChooser(std::function<QString()> choose) { chooseSaveAs_ = std::move(choose); }

    QAction* saveAction() const { return save_; }
    QAction* saveAsAction() const { return saveAs_; }
    QAction* openAction() const { return open_; }
    QAction* newAction() const { return new_; }

private:
    // Unsaved work: asks; Save runs `then` after the save succeeded; Discard runs it now.
    void whenSettled(const std::function<void()>& then);
    void saveThen(const std::function<void()>& then);
    void updateTitle();
    void chooseAutosaveInterval();

    QMainWindow* window_;
    widgets::ProjectDocument* doc_;
    widgets::MessageBar* messageBar_;
    widgets::LogPanel* log_;
    widgets::RecentFiles* recent_;
    QAction *new_, *open_, *save_, *saveAs_;
    std::function<QMessageBox::StandardButton(const QString&)> ask_;
    std::function<QString()> chooseSaveAs_;
    bool closing_ = false;
};

} // namespace scantag::app
