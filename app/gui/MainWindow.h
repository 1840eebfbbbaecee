#pragma once
// MainWindow: wires the parts together and holds no algorithms. Central area: a message bar over
// the welcome page (while nothing is open) or the PointCloudView. Docks: Scans, Registration,
// Structure, Tags, Review, Log. Loading runs through the TaskRunner; its problems go to the Log and
// the message bar, never to a modal dialog.
// Window geometry and dock layout are saved to QSettings("ScanTag", "ScanTag Studio") on close and
// restored on construction. Destruction cancels and waits for running tasks first.
#include <QMainWindow>

#include <memory>

class QAction;
class QActionGroup;
class QDockWidget;
class QMenu;
class QStackedWidget;
class QUndoStack;

namespace scantag::widgets {
class LogPanel;
class MessageBar;
class PointCloudView;
class RecentFiles;
class RegistrationPanel;
class ReviewPanel;
class ScanCollection;
class ScansPanel;
class SessionParameters;
class SceneStatusLabel;
class StructurePanel;
class TagsPanel;
class TaskRunner;
class WelcomePanel;
} // namespace scantag::widgets

namespace scantag::app {

class ProjectActions;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Queues one load task for the inputs (scan files, folders, model.json); returns immediately.
    void openPaths(const QStringList& paths);
    void openSampleProject();

    // Saves geometry and dock layout now (closeEvent does this too).
    void saveWindowState() const;

    widgets::PointCloudView* view() const { return view_; }
    widgets::TaskRunner* taskRunner() const { return runner_.get(); }
    widgets::LogPanel* logPanel() const { return logPanel_; }
    widgets::ScansPanel* scansPanel() const { return scansPanel_; }
    widgets::RegistrationPanel* registrationPanel() const { return registrationPanel_; }
    widgets::ScanCollection* scanCollection() const { return scans_; }
    // The project file: File menu entries, title, autosave and recovery (app/gui/ProjectActions.h).
    ProjectActions* projectActions() const { return project_; }
    widgets::MessageBar* messageBar() const { return messageBar_; }
    widgets::WelcomePanel* welcomePanel() const { return welcome_; }
    QStackedWidget* centralStack() const { return stack_; }
    // The one undo stack of the session: every panel's edits go here (Edit menu, Undo History dock).
    QUndoStack* undoStack() const { return undoStack_; }
    // objectName: one of "colourIntensity", "colourRgb", "colourScan", "colourHeight".
    QAction* colourAction(const QString& objectName) const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void logPlugins();
    void createCentral();
    QDockWidget* addPanelDock(QWidget* panel, const QString& title, const QString& objectName, Qt::DockWidgetArea area);
    void createDocks();
    void createMenus();
    void createStatusBar();
    void wireSession();
    void restoreWindowState();
    void rebuildRecentMenu();
    void chooseAndOpenScans();
    void chooseAndOpenFolder();
    void showAbout();

    // Owned here, not as a QObject child, so it is destroyed (cancelling and waiting for the worker)
    // in ~MainWindow, before QWidget deletes the child panels a late callback could touch.
    std::unique_ptr<widgets::TaskRunner> runner_;
    QUndoStack* undoStack_ = nullptr;
    widgets::ScanCollection* scans_ = nullptr;
    widgets::RecentFiles* recent_ = nullptr;
    ProjectActions* project_ = nullptr;
    widgets::PointCloudView* view_ = nullptr;
    widgets::WelcomePanel* welcome_ = nullptr;
    widgets::MessageBar* messageBar_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    widgets::ScansPanel* scansPanel_ = nullptr;
    widgets::SessionParameters* importParams_ = nullptr; // the importers' parameter sets
    widgets::RegistrationPanel* registrationPanel_ = nullptr;
    widgets::StructurePanel* structurePanel_ = nullptr;
    widgets::TagsPanel* tagsPanel_ = nullptr;
    widgets::ReviewPanel* reviewPanel_ = nullptr;
    widgets::LogPanel* logPanel_ = nullptr;
    widgets::SceneStatusLabel* sceneStatus_ = nullptr;
    QDockWidget* logDock_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* panelsMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QActionGroup* colourGroup_ = nullptr;
    QString sampleDir_;
};

} // namespace scantag::app
