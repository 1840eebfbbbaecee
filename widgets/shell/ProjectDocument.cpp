#include "widgets/shell/ProjectDocument.h"

#include "core/project/ProjectStore.h"
#include "widgets/shell/SessionPart.h"
#include "widgets/tasks/TaskRunner.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>

#include <filesystem>

namespace scantag::widgets {

namespace fs = std::filesystem;

namespace {

int nextDocumentNumber() {
    static int n = 0;
    return ++n;
}

// Writes `content` to `target`: in place (incremental, one transaction) when the file exists and
// `fresh` is false; otherwise as a new file renamed into place once complete (writeNew), so a
// cancel, failure or crash never leaves a half-written target.
Status writeProject(const fs::path& target, bool fresh, const project::ProjectContent& content,
                    const project::SaveOptions& options, const TaskContext& ctx) {
    std::error_code ec;
    if (fresh || !fs::exists(target, ec)) return project::ProjectStore::writeNew(target, content, ctx);
    auto store = project::ProjectStore::open(target, project::Access::ReadWrite);
    if (!store) return store.error();
    return (*store)->saveAll(content, ctx, options);
}

} // namespace

ProjectDocument::ProjectDocument(TaskRunner* runner, QUndoStack* undo, QObject* parent)
    : QObject(parent), runner_(runner), undo_(undo), number_(nextDocumentNumber()), autosaveTimer_(new QTimer(this)) {
    markerFile_ = recovery::markerPath(number_);
    connect(undo, &QUndoStack::indexChanged, this, [this] {
        ++changeGen_;
        emitModified();
    });
    connect(undo, &QUndoStack::cleanChanged, this, [this] { emitModified(); });
    connect(runner, &TaskRunner::taskFinished, this,
            [this](TaskRunner::TaskId, const QString&, bool ok, bool, const QString&) {
                // Deferred: the task's own result is handed over after this signal.
                if (ok) QTimer::singleShot(0, this, [this] { autosaveNow(); });
            });
    connect(autosaveTimer_, &QTimer::timeout, this, [this] { autosaveNow(); });
    int ms = QSettings().value(QStringLiteral("project/autosaveMinutes"), 5).toInt() * 60 * 1000;
    bool ok = false;
    const int envMs = qEnvironmentVariable("SCANTAG_AUTOSAVE_MS").toInt(&ok);
    if (ok && envMs >= 0) ms = envMs;
    setAutosaveIntervalMs(ms);
}

ProjectDocument::~ProjectDocument() {
    // A clean exit: nothing to recover. (The runner was cancelled and joined before this.)
    recovery::removeProjectFiles(recoveryFile_);
    QFile::remove(markerFile_);
}

void ProjectDocument::addPart(SessionPart* part) {
    if (part) parts_.push_back(part);
}

QString ProjectDocument::displayName() const {
    return file_.isEmpty() ? tr("Untitled") : QFileInfo(file_).completeBaseName();
}

bool ProjectDocument::isModified() const { return dirty_ || (undo_ && !undo_->isClean()); }

void ProjectDocument::markModified() {
    if (restoring_) return;
    dirty_ = true;
    ++changeGen_;
    emitModified();
}

void ProjectDocument::emitModified() {
    const bool m = isModified();
    if (m == lastModified_) return;
    lastModified_ = m;
    emit modifiedChanged(m);
}

void ProjectDocument::setFile(const QString& file) {
    const QString abs = file.isEmpty() ? QString() : QFileInfo(file).absoluteFilePath();
    if (abs == file_) return;
    file_ = abs;
    emit filePathChanged(file_);
}

int ProjectDocument::autosaveIntervalMs() const { return autosaveTimer_->isActive() ? autosaveTimer_->interval() : 0; }

void ProjectDocument::setAutosaveIntervalMs(int ms) {
    if (ms <= 0) {
        autosaveTimer_->stop();
        return;
    }
    autosaveTimer_->start(ms);
}

project::ProjectContent ProjectDocument::snapshot() const {
    project::ProjectContent c;
    for (const SessionPart* p : parts_) p->saveTo(c);
    c.metadata["name"] = displayName().toStdString();
    c.metadata["written_by"] = (QStringLiteral("ScanTag Studio ") + QCoreApplication::applicationVersion()).toStdString();
    c.metadata["saved_at"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    if (undo_) {
        // Commands are code and cannot be stored: each step's name and whether it was applied.
        for (int i = 0; i < undo_->count(); ++i) {
            const QJsonObject data{{"applied", i < undo_->index()}};
            c.undoCheckpoints.push_back({i + 1, undo_->text(i).toStdString(),
                                         QJsonDocument(data).toJson(QJsonDocument::Compact).toStdString()});
        }
        c.metadata["undo.index"] = std::to_string(undo_->index());
    }
    return c;
}

ProjectDocument::Written ProjectDocument::writtenFrom(const QString& file, const project::ProjectContent& content) {
    Written w;
    w.file = file;
    for (const auto& s : content.scans) w.scans[s->name] = s;
    return w;
}

bool ProjectDocument::save() {
    if (file_.isEmpty()) return false;
    startSave(file_, Purpose::Save);
    return true;
}

void ProjectDocument::saveAs(const QString& file) { startSave(QFileInfo(file).absoluteFilePath(), Purpose::SaveAs); }

bool ProjectDocument::autosaveNow() {
    if (!isModified() || changeGen_ == autosavedGen_ || busy_ > 0 || !runner_) return false;
    if (recoveryFile_.isEmpty()) recoveryFile_ = recovery::recoveryPath(number_, displayName());
    QDir().mkpath(QFileInfo(recoveryFile_).absolutePath());
    startSave(recoveryFile_, Purpose::Autosave);
    return true;
}

void ProjectDocument::startSave(const QString& file, Purpose purpose) {
    if (!runner_) return;
    const bool autosave = purpose == Purpose::Autosave;
    auto content = std::make_shared<project::ProjectContent>(snapshot());
    if (!autosave) content->metadata["name"] = QFileInfo(file).completeBaseName().toStdString();
    const Written& known = autosave ? autosaved_ : written_;
    project::SaveOptions options;
    if (purpose != Purpose::SaveAs && known.file == file)
        for (const auto& s : content->scans) {
            const auto it = known.scans.find(s->name);
            if (it != known.scans.end() && it->second.lock() == s) options.pointsUnchanged.insert(s->name);
        }
    // Save As always writes a fresh file; a save or autosave updates the file in place.
    const bool fresh = purpose == Purpose::SaveAs;
    const int undoIndex = undo_ ? undo_->index() : 0;
    const quint64 gen = changeGen_;
    const fs::path target = file.toStdString();
    ++busy_;
    const QString title = autosave ? tr("Autosaving %1").arg(displayName())
                                   : tr("Saving %1").arg(QFileInfo(file).fileName());
    runner_->run(
        title,
        [target, fresh, content, options](const TaskContext& ctx) -> Status {
            return writeProject(target, fresh, *content, options, ctx);
        },
        [this, file, content, undoIndex, gen, autosave](Status st) {
            --busy_;
            if (!st) {
                if (st.error().code != ErrorCode::Cancelled)
                    emit failed(autosave ? tr("Autosave failed") : tr("Could not save %1").arg(QFileInfo(file).fileName()),
                                QString::fromStdString(st.error().message));
                return;
            }
            if (autosave) {
                autosaved_ = writtenFrom(file, *content);
                autosavedGen_ = gen;
                RecoverySession s{markerFile_, recoveryFile_, file_, displayName(), QDateTime::currentDateTimeUtc(),
                                  QCoreApplication::applicationPid()};
                QString error;
                if (!recovery::writeMarker(s, &error)) emit failed(tr("Autosave failed"), error);
                else emit autosaved(file);
                return;
            }
            written_ = writtenFrom(file, *content);
            setFile(file);
            // Edits made while the save ran are not in the file: then the session stays modified.
            if (changeGen_ == gen) {
                dirty_ = false;
                autosavedGen_ = gen; // nothing newer than the file to autosave
                if (undo_ && undo_->index() == undoIndex) undo_->setClean();
            }
            emitModified();
            emit saved(file);
        });
}

void ProjectDocument::open(const QString& file) { loadInto(QFileInfo(file).absoluteFilePath(), false, {}); }

void ProjectDocument::recover(const RecoverySession& session) { loadInto(session.recoveryFile, true, session); }

void ProjectDocument::loadInto(const QString& file, bool recovering, const RecoverySession& session) {
    if (!runner_) return;
    ++busy_;
    const fs::path path = file.toStdString();
    const QString title = recovering ? tr("Recovering %1").arg(session.name) : tr("Opening %1").arg(QFileInfo(file).fileName());
    runner_->run(
        title, [path](const TaskContext& ctx) { return project::loadProject(path, ctx); },
        [this, file, recovering, session](Result<project::ProjectContent> r) {
            --busy_;
            if (!r) {
                if (r.error().code != ErrorCode::Cancelled)
                    emit failed(recovering ? tr("Could not recover %1").arg(session.name)
                                           : tr("Could not open %1").arg(QFileInfo(file).fileName()),
                                QString::fromStdString(r.error().message));
                return;
            }
            restoreParts(*r);
            if (recovering) {
                // The recovered state is newer than the user's file: it needs saving there.
                written_ = {};
                setFile(session.projectFile);
                dirty_ = true;
                ++changeGen_;
                recovery::discard(session);
            } else {
                written_ = writtenFrom(file, *r);
                setFile(file);
                dirty_ = false;
            }
            autosaved_ = {};
            autosavedGen_ = recovering ? 0 : changeGen_;
            emitModified();
            emit opened(file);
        });
}

void ProjectDocument::restoreParts(const project::ProjectContent& content) {
    restoring_ = true;
    for (SessionPart* p : parts_) p->loadFrom(content);
    if (undo_) undo_->clear();
    restoring_ = false;
}

void ProjectDocument::newProject() {
    restoreParts({});
    written_ = {};
    autosaved_ = {};
    setFile({});
    dirty_ = false;
    autosavedGen_ = changeGen_;
    emitModified();
}

} // namespace scantag::widgets
