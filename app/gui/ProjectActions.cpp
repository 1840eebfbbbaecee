#include "app/gui/ProjectActions.h"

#include "widgets/panels/LogPanel.h"
#include "widgets/shell/MessageBar.h"
#include "widgets/shell/ProjectDocument.h"
#include "widgets/shell/ProjectRecovery.h"
#include "widgets/shell/RecentFiles.h"

#include <QAction>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QSettings>
#include <QStyle>
#include <QTimer>

namespace scantag::app {

using widgets::ProjectDocument;

namespace {
const QString kFilter = QObject::tr("ScanTag project (*.stproj)");
}

ProjectActions::ProjectActions(QMainWindow* window, QMenu* fileMenu, widgets::TaskRunner* runner, QUndoStack* undo,
                               widgets::MessageBar* messageBar, widgets::LogPanel* log, widgets::RecentFiles* recent)
    : QObject(window), window_(window), doc_(new ProjectDocument(runner, undo, this)), messageBar_(messageBar), log_(log),
      recent_(recent) {
    QStyle* s = window->style();
    new_ = new QAction(tr("&New project"), this);
    new_->setObjectName(QStringLiteral("projectNew"));
    new_->setShortcut(QKeySequence::New);
    open_ = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("Open &project..."), this);
    open_->setObjectName(QStringLiteral("projectOpen"));
    open_->setShortcut(QKeySequence(tr("Ctrl+Alt+O")));
    save_ = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
    save_->setObjectName(QStringLiteral("projectSave"));
    save_->setShortcut(QKeySequence::Save);
    saveAs_ = new QAction(tr("Save &As..."), this);
    saveAs_->setObjectName(QStringLiteral("projectSaveAs"));
    saveAs_->setShortcut(QKeySequence::SaveAs);
    auto* autosave = new QAction(tr("Autosave &interval..."), this);
    autosave->setObjectName(QStringLiteral("projectAutosaveInterval"));
    QAction* first = fileMenu->actions().isEmpty() ? nullptr : fileMenu->actions().first();
    fileMenu->insertActions(first, {new_, open_, save_, saveAs_, autosave});
    fileMenu->insertSeparator(first);

    ask_ = [this](const QString& question) {
        return QMessageBox::question(window_, tr("Unsaved changes"), question,
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    };
    chooseSaveAs_ = [this] {
        QString f = QFileDialog::getSaveFileName(window_, tr("Save project as"), doc_->filePath(), kFilter);
        if (!f.isEmpty() && !f.endsWith(QStringLiteral(".stproj"))) f += QStringLiteral(".stproj");
        return f;
    };

    connect(new_, &QAction::triggered, this, [this] { whenSettled([this] { doc_->newProject(); }); });
    connect(open_, &QAction::triggered, this, [this] {
        const QString f = QFileDialog::getOpenFileName(window_, tr("Open project"), QString(), kFilter);
        if (!f.isEmpty()) openProject(f);
    });
    connect(save_, &QAction::triggered, this, [this] { saveThen({}); });
    connect(saveAs_, &QAction::triggered, this, [this] {
        const QString f = chooseSaveAs_();
        if (!f.isEmpty()) doc_->saveAs(f);
    });
    connect(autosave, &QAction::triggered, this, &ProjectActions::chooseAutosaveInterval);

    connect(doc_, &ProjectDocument::modifiedChanged, this, &ProjectActions::updateTitle);
    connect(doc_, &ProjectDocument::filePathChanged, this, &ProjectActions::updateTitle);
    connect(doc_, &ProjectDocument::failed, this, [this](const QString& what, const QString& message) {
        log_->addMessage(LogLevel::Error, tr("Project"), what + QStringLiteral(": ") + message);
        messageBar_->showProblems(what, {message});
    });
    connect(doc_, &ProjectDocument::saved, this, [this](const QString& f) {
        recent_->add(f);
        log_->addMessage(LogLevel::Info, tr("Project"), tr("Saved %1").arg(f));
    });
    connect(doc_, &ProjectDocument::opened, this, [this](const QString& f) {
        if (isProjectFile(f) && f == doc_->filePath()) recent_->add(f);
        log_->addMessage(LogLevel::Info, tr("Project"), tr("Opened %1").arg(f));
    });
    connect(doc_, &ProjectDocument::autosaved, this, [this](const QString& f) {
        log_->addMessage(LogLevel::Debug, tr("Project"), tr("Autosaved to %1").arg(f));
    });
    updateTitle();
}

bool ProjectActions::isProjectFile(const QString& path) {
    return path.endsWith(QStringLiteral(".stproj"), Qt::CaseInsensitive);
}

QStringList ProjectActions::takeProjects(const QStringList& paths) {
    QStringList rest;
    QString project;
    for (const QString& p : paths) {
        if (!isProjectFile(p)) rest << p;
        else if (project.isEmpty()) project = p;
        else log_->addMessage(LogLevel::Warning, tr("Project"), tr("One project at a time: %1 not opened").arg(p));
    }
    if (!project.isEmpty()) openProject(project);
    return rest;
}

void ProjectActions::openProject(const QString& file) {
    whenSettled([this, file] { doc_->open(file); });
}

void ProjectActions::whenSettled(const std::function<void()>& then) {
    if (!doc_->isModified()) {
        then();
        return;
    }
    switch (ask_(tr("%1 has unsaved changes. Save them first?").arg(doc_->displayName()))) {
    case QMessageBox::Save: saveThen(then); break;
    case QMessageBox::Discard: then(); break;
    default: break;
    }
}

void ProjectActions::saveThen(const std::function<void()>& then) {
    if (doc_->filePath().isEmpty()) {
        const QString f = chooseSaveAs_();
        if (f.isEmpty()) return;
        doc_->saveAs(f);
    } else {
        doc_->save();
    }
    if (!then) return;
    // Once: after our save succeeds. A failed or cancelled save runs nothing (the work stays).
    auto* once = new QObject(this);
    connect(doc_, &ProjectDocument::saved, once, [once, then] {
        once->deleteLater();
        then();
    });
    connect(doc_, &ProjectDocument::failed, once, [once] { once->deleteLater(); });
}

bool ProjectActions::confirmClose(QCloseEvent* event) {
    if (closing_ || !doc_->isModified()) return true;
    switch (ask_(tr("%1 has unsaved changes. Save them before closing?").arg(doc_->displayName()))) {
    case QMessageBox::Discard: return true;
    case QMessageBox::Save:
        saveThen([this] {
            closing_ = true;
            QTimer::singleShot(0, window_, &QWidget::close);
        });
        break;
    default: break;
    }
    event->ignore();
    return false;
}

void ProjectActions::offerRecovery() {
    const auto sessions = widgets::recovery::leftBehind();
    if (sessions.isEmpty()) return;
    const widgets::RecoverySession s = sessions.front();
    const QString name = s.name.isEmpty() ? tr("Untitled") : s.name;
    QStringList details{tr("ScanTag Studio did not close properly. Its last autosave of %1 is from %2.")
                            .arg(name, s.savedAt.toLocalTime().toString(Qt::TextDate))};
    if (!s.projectFile.isEmpty()) details << tr("Project file: %1 (not changed by the autosave)").arg(s.projectFile);
    if (sessions.size() > 1) details << tr("%n more unrecovered session(s) are kept for later.", nullptr, int(sessions.size() - 1));
    log_->addMessage(LogLevel::Warning, tr("Project"), tr("Unrecovered session found: %1").arg(s.recoveryFile));
    messageBar_->showOffer(tr("Recover the unsaved work on %1?").arg(name), details,
                           {{tr("Recover"), [this, s] { whenSettled([this, s] { doc_->recover(s); }); }},
                            {tr("Discard"), [this, s] {
                                 widgets::recovery::discard(s);
                                 log_->addMessage(LogLevel::Info, tr("Project"), tr("Discarded %1").arg(s.recoveryFile));
                             }}});
}

void ProjectActions::updateTitle() {
    window_->setWindowTitle(doc_->displayName() + QStringLiteral("[*] \u2014 ScanTag Studio"));
    window_->setWindowModified(doc_->isModified());
}

void ProjectActions::chooseAutosaveInterval() {
    QSettings settings;
    bool ok = false;
    const int minutes = QInputDialog::getInt(window_, tr("Autosave"), tr("Autosave every (minutes, 0 = only after tasks):"),
                                             settings.value(QStringLiteral("project/autosaveMinutes"), 5).toInt(), 0,
                                             240, 1, &ok);
    if (!ok) return;
    settings.setValue(QStringLiteral("project/autosaveMinutes"), minutes);
    doc_->setAutosaveIntervalMs(minutes * 60 * 1000);
}

} // namespace scantag::app
