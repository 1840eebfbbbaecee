#pragma once
// ProjectDocument: the session as one .stproj project (docs/formats/project.md). It knows the
// current file and a list of SessionParts, never a panel: Save asks every part to write itself into
// one ProjectContent, Open hands the loaded content to every part.
//
// Contract:
// - save / saveAs / open / autosaveNow queue one task on the TaskRunner (progress, cancel) and
//   return at once; the result comes as saved / opened / failed. A cancelled or failed save leaves
//   the target file as it was (a new file or Save As is written beside it and renamed into place).
// - Saves are incremental: a scan this document already wrote to (or read from) the same file, as
//   the same immutable object, keeps its stored points; only its row (pose, order) is rewritten.
// - Modified = the undo stack is not clean, or a part called markModified() since the last save
//   (e.g. scans loaded by a task). A successful save calls QUndoStack::setClean() if no edit came
//   in while it ran. Opening clears the undo stack: commands cannot be stored, only their names
//   (the undo_checkpoints table: command text per step, and metadata "undo.index").
// - Autosave: every autosaveIntervalMs() (QSettings "project/autosaveMinutes", default 5;
//   $SCANTAG_AUTOSAVE_MS overrides, for tests) and after each completed task, if modified since
//   the last save or autosave, into a recovery file with a session marker (ProjectRecovery.h),
//   never into the user's file. Destruction (a clean exit) removes both.
// - A file that is corrupt, truncated, foreign or newer fails with the core's message and is
//   never written. GUI thread only.
#include "core/project/ProjectTypes.h"
#include "widgets/shell/ProjectRecovery.h"

#include <QObject>
#include <QPointer>
#include <QString>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QTimer;
class QUndoStack;

namespace scantag::widgets {

class SessionPart;
class TaskRunner;

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    ProjectDocument(TaskRunner* runner, QUndoStack* undo, QObject* parent = nullptr);
    ~ProjectDocument() override;

    // Parts are saved and loaded in the order added; they must outlive the document's tasks.
    void addPart(SessionPart* part);

    QString filePath() const { return file_; } // empty: not saved yet
    QString displayName() const;               // the file's base name, or "Untitled"
    bool isModified() const;
    bool isBusy() const { return busy_ > 0; }  // a save, open or autosave of ours is queued or running
    // A part changed outside the undo stack. Ignored while the document itself loads the parts.
    void markModified();

    // Save to filePath(); false (nothing queued) if there is none yet: use saveAs.
    bool save();
    void saveAs(const QString& file);
    // Replaces the session with the project in `file` (the caller asked about unsaved changes).
    void open(const QString& file);
    // An empty, untitled session: every part cleared, the undo stack cleared.
    void newProject();

    int autosaveIntervalMs() const;
    void setAutosaveIntervalMs(int ms); // 0: only after tasks
    // Autosaves now if modified since the last save or autosave; returns whether one was queued.
    bool autosaveNow();
    QString recoveryFile() const { return recoveryFile_; }
    QString markerFile() const { return markerFile_; }

    // Opens an autosaved session: the parts get its state, the document its original file path,
    // and it counts as modified. The crashed session's files are removed once loaded.
    void recover(const RecoverySession& session);

    // The content as the parts have it now, with the undo checkpoints: what a save writes.
    project::ProjectContent snapshot() const;

signals:
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& file);
    void saved(const QString& file);
    void opened(const QString& file);
    void autosaved(const QString& recoveryFile);
    // `what` is e.g. "Could not open x.stproj"; `message` the core's error naming file and problem.
    void failed(const QString& what, const QString& message);

private:
    struct Written { // the scans a file holds as this document last wrote or read them
        QString file;
        std::map<std::string, std::weak_ptr<const Scan>> scans;
    };
    enum class Purpose { Save, SaveAs, Autosave };
    void startSave(const QString& file, Purpose purpose);
    void loadInto(const QString& file, bool recovering, const RecoverySession& session);
    void restoreParts(const project::ProjectContent& content);
    void setFile(const QString& file);
    void emitModified();
    void onTaskFinished(bool ours);
    static Written writtenFrom(const QString& file, const project::ProjectContent& content);

    QPointer<TaskRunner> runner_;
    QPointer<QUndoStack> undo_;
    std::vector<SessionPart*> parts_;
    QString file_;
    Written written_, autosaved_;
    bool dirty_ = false, restoring_ = false, lastModified_ = false;
    quint64 changeGen_ = 0, autosavedGen_ = 0;
    int busy_ = 0;
    int number_ = 0;
    QString recoveryFile_, markerFile_;
    QTimer* autosaveTimer_ = nullptr;
};

} // namespace scantag::widgets
