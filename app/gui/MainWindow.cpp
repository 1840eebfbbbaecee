#include "app/gui/MainWindow.h"

#include "app/gui/ProjectActions.h"
#include "app/gui/SampleProject.h"
#include "plugins/sdk/PluginHost.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/RegistrationPanel.h"
#include "widgets/panels/ReviewPanel.h"
#include "widgets/panels/ScansPanel.h"
#include "widgets/panels/StructurePanel.h"
#include "widgets/panels/StructureViewLink.h"
#include "widgets/panels/TagMarkerLink.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/panels/WelcomePanel.h"
#include "widgets/params/SessionParameters.h"
#include "widgets/shell/MessageBar.h"
#include "widgets/shell/PickCollection.h"
#include "widgets/shell/ProjectDocument.h"
#include "widgets/shell/RecentFiles.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/shell/ScanLoader.h"
#include "widgets/shell/StructureCollection.h"
#include "widgets/shell/TagCollection.h"
#include "widgets/shell/SceneStatusLabel.h"
#include "widgets/tasks/TaskRunner.h"
#include "widgets/tasks/TaskStatusWidget.h"
#include "widgets/view/PointCloudView.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#ifndef SCANTAG_VERSION
#define SCANTAG_VERSION "unknown"
#endif

namespace scantag::app {

using widgets::ColourMode;

namespace {

constexpr int kStateVersion = 1; // bump when the dock set changes, so old layouts are ignored
const QString kOrg = QStringLiteral("ScanTag");
const QString kApp = QStringLiteral("ScanTag Studio");

struct ColourChoice {
    ColourMode mode;
    const char* objectName;
    const char* label;
    const char* shortcut;
};
const ColourChoice kColourChoices[] = {
    {ColourMode::Intensity, "colourIntensity", QT_TRANSLATE_NOOP("MainWindow", "Colour by &Intensity"), "Ctrl+1"},
    {ColourMode::Rgb, "colourRgb", QT_TRANSLATE_NOOP("MainWindow", "Colour by &RGB"), "Ctrl+2"},
    {ColourMode::Scan, "colourScan", QT_TRANSLATE_NOOP("MainWindow", "Colour by &Scan"), "Ctrl+3"},
    {ColourMode::Height, "colourHeight", QT_TRANSLATE_NOOP("MainWindow", "Colour by &Height"), "Ctrl+4"},
};

QString colourModeName(ColourMode mode) {
    switch (mode) {
    case ColourMode::Intensity: return MainWindow::tr("Intensity");
    case ColourMode::Rgb: return MainWindow::tr("RGB");
    case ColourMode::Scan: return MainWindow::tr("Scan");
    case ColourMode::Height: return MainWindow::tr("Height");
    }
    return {};
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), runner_(std::make_unique<widgets::TaskRunner>()), undoStack_(new QUndoStack(this)),
      scans_(new widgets::ScanCollection(this)),
      recent_(new widgets::RecentFiles(this)) {
    setWindowTitle(kApp);
    setWindowIcon(QIcon(QStringLiteral(":/scantag/icons/scantag.svg")));
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    setAcceptDrops(true); // files and project folders dropped on the window are opened
    createCentral();
    createDocks();
    createMenus();
    createStatusBar();
    wireSession();
    restoreWindowState();
    logPlugins();
    project_->offerRecovery();
}

void MainWindow::logPlugins() {
    plugins::PluginScan scan;
    plugins::applicationImporters(&scan);
    QStringList names;
    for (const auto& p : scan.loaded) names << QString::fromStdString(p.name + " " + p.version);
    if (names.isEmpty())
        logPanel_->addMessage(LogLevel::Error, tr("Plugins"), tr("No importer plugins found: no scan file can be opened"));
    else
        logPanel_->addMessage(LogLevel::Info, tr("Plugins"), tr("Importers: %1").arg(names.join(QStringLiteral(", "))));
    for (const auto& why : scan.refused)
        logPanel_->addMessage(LogLevel::Warning, tr("Plugins"), tr("Refused %1").arg(QString::fromStdString(why)));
}

MainWindow::~MainWindow() {
    runner_.reset(); // cancel and wait before the panels the callbacks use are deleted
}

void MainWindow::createCentral() {
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    messageBar_ = new widgets::MessageBar(central);
    stack_ = new QStackedWidget(central);
    welcome_ = new widgets::WelcomePanel(stack_);
    view_ = new widgets::PointCloudView(stack_);
    stack_->addWidget(welcome_);
    stack_->addWidget(view_);
    layout->addWidget(messageBar_);
    layout->addWidget(stack_, 1);
    setCentralWidget(central);

    sampleDir_ = findSampleProject();
    welcome_->setSampleProject(sampleDir_, tr("No sample project found. Build the \"sample\" target, or set "
                                              "SCANTAG_SAMPLE_DIR to a folder with a model.json."));
    if (sampleDir_.isEmpty())
        welcome_->sampleButton()->setToolTip(tr("Looked in: %1").arg(sampleProjectCandidates().join(QStringLiteral(", "))));
    welcome_->setRecentFiles(recent_->files());
    connect(welcome_, &widgets::WelcomePanel::openSampleRequested, this, &MainWindow::openSampleProject);
    connect(welcome_, &widgets::WelcomePanel::openScansRequested, this, &MainWindow::chooseAndOpenScans);
    connect(welcome_, &widgets::WelcomePanel::openRecentRequested, this, [this](const QString& p) { openPaths({p}); });
}

QDockWidget* MainWindow::addPanelDock(QWidget* panel, const QString& title, const QString& objectName,
                                      Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName); // saveState keys docks by object name
    dock->setWidget(panel);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::createDocks() {
    scansPanel_ = new widgets::ScansPanel;
    {
        std::vector<ParameterSet> importerSets;
        for (const auto& imp : plugins::applicationImporters().importers())
            if (ParameterSet set = imp->parameters(); !set.specs().empty()) importerSets.push_back(std::move(set));
        importParams_ = new widgets::SessionParameters(std::move(importerSets), this);
        scansPanel_->setImportParameters(importParams_);
    }
    registrationPanel_ = new widgets::RegistrationPanel;
    structurePanel_ = new widgets::StructurePanel;
    tagsPanel_ = new widgets::TagsPanel;
    tagsPanel_->setUndoStack(undoStack_);
    reviewPanel_ = new widgets::ReviewPanel;
    logPanel_ = new widgets::LogPanel;
    QDockWidget* scans = addPanelDock(scansPanel_, tr("Scans"), QStringLiteral("scansDock"), Qt::LeftDockWidgetArea);
    QDockWidget* reg = addPanelDock(registrationPanel_, tr("Registration"), QStringLiteral("registrationDock"), Qt::LeftDockWidgetArea);
    QDockWidget* structure = addPanelDock(structurePanel_, tr("Structure"), QStringLiteral("structureDock"), Qt::LeftDockWidgetArea);
    QDockWidget* tags = addPanelDock(tagsPanel_, tr("Tags"), QStringLiteral("tagsDock"), Qt::RightDockWidgetArea);
    QDockWidget* review = addPanelDock(reviewPanel_, tr("Review"), QStringLiteral("reviewDock"), Qt::RightDockWidgetArea);
    logDock_ = addPanelDock(logPanel_, tr("Log"), QStringLiteral("logDock"), Qt::BottomDockWidgetArea);
    auto* history = new QUndoView(undoStack_);
    history->setObjectName(QStringLiteral("undoHistory"));
    history->setEmptyLabel(tr("<opened>"));
    QDockWidget* historyDock = addPanelDock(history, tr("Undo History"), QStringLiteral("undoHistoryDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(logDock_, historyDock);
    logDock_->raise();
    tabifyDockWidget(reg, structure);
    reg->raise();
    tabifyDockWidget(tags, review);
    tags->raise();
    resizeDocks({scans, reg}, {300, 200}, Qt::Vertical);
    resizeDocks({scans, tags}, {430, 400}, Qt::Horizontal);
    resizeDocks({logDock_}, {160}, Qt::Vertical);
}

void MainWindow::createMenus() {
    QStyle* s = style();
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open scans..."), this,
                                    &MainWindow::chooseAndOpenScans);
    open->setShortcut(QKeySequence::Open);
    file->addAction(s->standardIcon(QStyle::SP_DirOpenIcon), tr("Open project &folder..."), this,
                    &MainWindow::chooseAndOpenFolder)
        ->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    QAction* sample = file->addAction(tr("Open &sample project"), this, &MainWindow::openSampleProject);
    sample->setEnabled(!sampleDir_.isEmpty());
    recentMenu_ = file->addMenu(tr("&Recent files"));
    project_ = new ProjectActions(this, file, runner_.get(), undoStack_, messageBar_, logPanel_, recent_);
    project_->document()->addPart(scans_);
    project_->document()->addPart(tagsPanel_->collection());
    project_->document()->addPart(registrationPanel_->collection());
    project_->document()->addPart(structurePanel_->collection());
    // The parameter sets the results come from go into the project too; an edit is unsaved work.
    for (widgets::SessionParameters* params : {importParams_, registrationPanel_->parameters(), structurePanel_->parameters()}) {
        project_->document()->addPart(params);
        connect(params, &widgets::SessionParameters::changed, project_->document(), &widgets::ProjectDocument::markModified);
    }
    rebuildRecentMenu();
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence(tr("Ctrl+Q")));
    quit->setMenuRole(QAction::QuitRole);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("editUndo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("editRedo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
    edit->addAction(undo);
    edit->addAction(redo);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->addAction(tr("&Fit all"), view_, &widgets::PointCloudView::fitAll)->setShortcut(QKeySequence(tr("F")));
    viewMenu_->addAction(tr("&Top view"), view_, &widgets::PointCloudView::viewTop)->setShortcut(QKeySequence(tr("T")));
    viewMenu_->addAction(tr("F&ront view"), view_, &widgets::PointCloudView::viewFront)->setShortcut(QKeySequence(tr("1")));
    viewMenu_->addAction(tr("&Side view"), view_, &widgets::PointCloudView::viewSide)->setShortcut(QKeySequence(tr("3")));
    viewMenu_->addSeparator();
    colourGroup_ = new QActionGroup(this);
    colourGroup_->setExclusive(true);
    for (const ColourChoice& c : kColourChoices) {
        QAction* a = viewMenu_->addAction(tr(c.label));
        a->setObjectName(QString::fromLatin1(c.objectName));
        a->setShortcut(QKeySequence(QString::fromLatin1(c.shortcut)));
        a->setCheckable(true);
        a->setChecked(view_->colourMode() == c.mode);
        colourGroup_->addAction(a);
        const ColourMode mode = c.mode;
        connect(a, &QAction::triggered, view_, [this, mode] { view_->setColourMode(mode); });
    }
    viewMenu_->addSeparator();
    QAction* pick = viewMenu_->addAction(tr("&Pick points"));
    pick->setObjectName(QStringLiteral("pickPoints"));
    pick->setCheckable(true);
    pick->setShortcut(QKeySequence(tr("P")));
    pick->setToolTip(tr("Click a point in the view to log its scan, index and world coordinates"));
    connect(pick, &QAction::toggled, view_, &widgets::PointCloudView::setPickMode);
    viewMenu_->addSeparator();
    panelsMenu_ = viewMenu_->addMenu(tr("&Panels"));
    for (QDockWidget* dock : findChildren<QDockWidget*>()) panelsMenu_->addAction(dock->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About ScanTag Studio"), this, &MainWindow::showAbout)->setMenuRole(QAction::AboutRole);
}

void MainWindow::createStatusBar() {
    sceneStatus_ = new widgets::SceneStatusLabel(this);
    sceneStatus_->setColourModeName(colourModeName(view_->colourMode()));
    statusBar()->addWidget(new widgets::TaskStatusWidget(runner_.get(), this));
    statusBar()->addPermanentWidget(sceneStatus_);
}

void MainWindow::wireSession() {
    connect(scans_, &widgets::ScanCollection::changed, this, [this] {
        view_->setScans(scans_->scans());
        scansPanel_->setScans(scans_->scans());
        registrationPanel_->setScanCount(scans_->count());
        structurePanel_->setScanCount(scans_->count());
        tagsPanel_->setScanCount(scans_->count());
        reviewPanel_->setScanCount(scans_->count());
        sceneStatus_->setCounts(scans_->count(), scans_->totalPoints());
        stack_->setCurrentWidget(scans_->empty() ? static_cast<QWidget*>(welcome_) : view_);
    });
    connect(scansPanel_, &widgets::ScansPanel::removeRequested, scans_, &widgets::ScanCollection::remove);
    // Scans come and go outside the undo stack (loads are tasks), so they mark the project modified.
    connect(scans_, &widgets::ScanCollection::changed, project_->document(), &widgets::ProjectDocument::markModified);
    connect(scansPanel_, &widgets::ScansPanel::visibilityToggled, view_,
            [this](int row, bool visible) { view_->setScanVisible(std::size_t(row), visible); });
    connect(view_, &widgets::PointCloudView::colourModeChanged, this, [this](ColourMode mode) {
        for (const ColourChoice& c : kColourChoices)
            if (c.mode == mode) colourAction(QString::fromLatin1(c.objectName))->setChecked(true);
        sceneStatus_->setColourModeName(colourModeName(mode));
    });
    connect(view_, &widgets::PointCloudView::pointPicked, this, [this](const widgets::PickResult& pick) {
        const auto& all = scans_->scans();
        const QString scanName = pick.scanIndex >= 0 && pick.scanIndex < int(all.size())
                                     ? QString::fromStdString(all[std::size_t(pick.scanIndex)]->name)
                                     : tr("scan %1").arg(pick.scanIndex);
        logPanel_->addMessage(LogLevel::Info, tr("Pick"),
                              tr("%1, point %2 at (%3, %4, %5) m")
                                  .arg(scanName)
                                  .arg(qulonglong(pick.pointIndex))
                                  .arg(pick.world.x(), 0, 'f', 3)
                                  .arg(pick.world.y(), 0, 'f', 3)
                                  .arg(pick.world.z(), 0, 'f', 3));
    });
    connect(runner_.get(), &widgets::TaskRunner::logMessage, logPanel_, &widgets::LogPanel::addMessage);
    connect(tagsPanel_, &widgets::TagsPanel::logMessage, logPanel_, &widgets::LogPanel::addMessage);
    new widgets::TagMarkerLink(tagsPanel_, view_); // owned by the panel: tag markers, selection, fly-to
    registrationPanel_->attach(scans_, view_, undoStack_, runner_.get());
    connect(registrationPanel_, &widgets::RegistrationPanel::logMessage, logPanel_, &widgets::LogPanel::addMessage);
    structurePanel_->attach(runner_.get(), undoStack_, scans_, tagsPanel_->collection());
    new widgets::StructureViewLink(structurePanel_, view_, tagsPanel_); // owned by the panel: overlays, selection
    connect(structurePanel_, &widgets::StructurePanel::logMessage, logPanel_, &widgets::LogPanel::addMessage);
    connect(scans_, &widgets::ScanCollection::poseChanged, this, [this] { scansPanel_->setScans(scans_->scans()); });
    connect(runner_.get(), &widgets::TaskRunner::taskFinished, this,
            [this](widgets::TaskRunner::TaskId, const QString& name, bool ok, bool cancelled, const QString& message) {
                if (cancelled)
                    logPanel_->addMessage(LogLevel::Info, name, tr("Cancelled"));
                else if (!ok)
                    logPanel_->addMessage(LogLevel::Error, name, message);
            });
    connect(recent_, &widgets::RecentFiles::changed, this, [this] {
        rebuildRecentMenu();
        welcome_->setRecentFiles(recent_->files());
    });
    connect(messageBar_, &widgets::MessageBar::showLogRequested, this, [this] {
        logDock_->show();
        logDock_->raise();
    });
}

void MainWindow::openPaths(const QStringList& all) {
    const QStringList paths = project_->takeProjects(all);
    if (paths.isEmpty()) return;
    std::vector<std::filesystem::path> inputs;
    for (const QString& p : paths) inputs.emplace_back(p.toStdString());
    const QString name = paths.size() == 1 ? tr("Opening %1").arg(QFileInfo(paths.front()).fileName())
                                           : tr("Opening %n inputs", nullptr, int(paths.size()));
    logPanel_->addMessage(LogLevel::Info, tr("Open"), paths.join(QStringLiteral(", ")));
    runner_->run(
        name,
        [inputs, params = importParams_->sets()](const TaskContext& ctx) {
            return widgets::loadScanInputs(inputs, plugins::applicationImporters(), ctx, params);
        },
        [this](Result<widgets::LoadedScans> result) {
            if (!result) return; // the runner's taskFinished already logged the error or the cancel
            QStringList problems;
            for (const Error& e : result->problems) {
                logPanel_->addMessage(LogLevel::Error, tr("Open"), QString::fromStdString(e.describe()));
                problems << QString::fromStdString(e.message);
            }
            if (!problems.isEmpty())
                messageBar_->showProblems(
                    result->scans.empty()
                        ? tr("Nothing could be opened (%n problem(s)).", nullptr, int(problems.size()))
                        : tr("%n problem(s) while opening; the other files were opened.", nullptr, int(problems.size())),
                    problems);
            for (const auto& p : result->openedInputs) recent_->add(QString::fromStdString(p.string()));
            scans_->add(std::move(result->scans));
            for (auto& table : result->tagTables)
                tagsPanel_->addTags(std::move(table.tags), tr("Load tags from %1").arg(QString::fromStdString(table.file.string())));
            for (auto& s : result->structures) structurePanel_->loadFromModel(s.section, s.modelFile);
            // A model.json with a room in it was opened for that room: show its list.
            if (!result->structures.empty())
                if (auto* dock = findChild<QDockWidget*>(QStringLiteral("structureDock"))) {
                    dock->show(); // the operator may have closed it
                    dock->raise();
                }
        });
}

void MainWindow::openSampleProject() {
    if (sampleDir_.isEmpty()) {
        logPanel_->addMessage(LogLevel::Error, tr("Sample project"),
                              tr("not found; looked in %1").arg(sampleProjectCandidates().join(QStringLiteral(", "))));
        return;
    }
    openPaths({sampleDir_});
}

void MainWindow::chooseAndOpenScans() {
    const QStringList files = QFileDialog::getOpenFileNames(
        this, tr("Open scans"), QString(),
        QString::fromStdString(plugins::applicationImporters().fileDialogFilter()) + tr(";;Project (model.json)"));
    openPaths(files);
}

void MainWindow::chooseAndOpenFolder() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open project folder"));
    if (!dir.isEmpty()) openPaths({dir});
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recent_->files();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openPaths({f}); })->setToolTip(f);
    if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear recent files"), recent_, &widgets::RecentFiles::clear)->setEnabled(!files.isEmpty());
}

QAction* MainWindow::colourAction(const QString& objectName) const {
    for (QAction* a : colourGroup_->actions())
        if (a->objectName() == objectName) return a;
    return nullptr;
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About ScanTag Studio"),
                       tr("<b>ScanTag Studio %1</b><p>RFID-assisted semantic modelling of scanned rooms.</p>"
                          "<p>Built with Qt %2 and VTK.</p>")
                           .arg(QStringLiteral(SCANTAG_VERSION), QString::fromLatin1(qVersion())));
}

void MainWindow::saveWindowState() const {
    QSettings settings(kOrg, kApp);
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState(kStateVersion));
}

void MainWindow::restoreWindowState() {
    QSettings settings(kOrg, kApp);
    const QByteArray geometry = settings.value(QStringLiteral("mainWindow/geometry")).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) resize(1600, 1000);
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray(), kStateVersion);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!project_->confirmClose(event)) return;
    saveWindowState();
    runner_->cancelAll(); // a load in flight should not keep the window's owner waiting long
    QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    openPaths(paths);
    event->acceptProposedAction();
}

} // namespace scantag::app
