#pragma once
// StructurePanel: the dock for the room model. Parameters (a form over the "structure" parameter
// set, defaults that work on the sample), Run / Cancel of structure detection on the session's
// scans as they are registered, refined by the session's tags (through the TaskRunner, with
// progress), the results list (StructureListModel: floor, ceiling height, walls, openings,
// columns, and what each tag changed or that it matched nothing), the manual corrections
// (StructureEditBox) and the selected wall's occupancy image (OccupancyImageView).
//
// Every change is an undo step on the session's stack: a detection run ("Detect structure (4
// walls, 3 openings)"), opening a model.json's structure, each correction. Problems go to the
// panel's message line and to logMessage, never to a dialog. GUI thread only.
#include "core/base/Result.h"
#include "core/model/StructureSection.h"
#include "core/params/ParameterSet.h"
#include "core/model/Corrections.h"
#include "widgets/tasks/TaskRunner.h"

#include <QPointer>
#include <QWidget>

#include <filesystem>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;
class QUndoStack;

namespace scantag::widgets {

class OccupancyImageView;
class ParameterForm;
class ScanCollection;
class SessionParameters;
class StructureCollection;
class StructureEditBox;
class StructureListModel;
class TagCollection;

class StructurePanel : public QWidget {
    Q_OBJECT
public:
    explicit StructurePanel(QWidget* parent = nullptr);

    // The session: where detection runs, what it reads, where its steps go. All may be null
    // (then Run stays disabled); the panel does not own them.
    void attach(TaskRunner* runner, QUndoStack* stack, ScanCollection* scans, TagCollection* tags);
    // The number of scans open (kept for the shell's status wiring; Run needs at least one).
    void setScanCount(int scans);

    StructureCollection* collection() const { return structure_; }

    // Queues a detection run with the form's parameters; false if one is running or no input.
    bool run();
    void cancel();
    bool isRunning() const { return task_ != 0; }

    // A model.json's structure section (from File > Open), as one undo step.
    void loadFromModel(const model::StructureSection& section, const std::filesystem::path& modelFile);

    // Selection in the results list (element ids; W1, O2, FLOOR, ...). selectElement clears the
    // rest; empty clears all. Emits elementSelected with the current element.
    void selectElement(const QString& id);
    void selectElements(const QStringList& ids);
    QString selectedElement() const;
    QStringList selectedElements() const;

    // The corrections, as the edit box's buttons do them: each one undo step, or an error naming
    // the element (shown on the message line too).
    Status deleteSelected();
    Status mergeSelectedWalls();
    Status splitSelectedWall(double atM);
    Status setSelectedOpeningRect(double u0, double u1, double z0, double z1);

    QString messageText() const;
    ParameterForm* parameterForm() const { return form_; }
    // The "structure" set as the session holds it (a SessionPart: saved with the project).
    SessionParameters* parameters() const { return params_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }
    QTableView* list() const { return list_; }
    StructureListModel* listModel() const { return model_; }
    StructureEditBox* editBox() const { return edit_; }
    OccupancyImageView* imageView() const { return image_; }

signals:
    void elementSelected(QString id); // empty when the selection is cleared
    void detectionFinished(bool ok);
    void logMessage(scantag::LogLevel level, const QString& source, const QString& text);

private:
    void showMessage(scantag::LogLevel level, const QString& text);
    void refreshRunState();
    void onSelectionChanged();
    void onStructureChanged();
    Status push(const model::Correction& c);
    bool started_ = false;
    QStringList keepSelection_;

    QPointer<TaskRunner> runner_;
    QPointer<QUndoStack> stack_;
    QPointer<ScanCollection> scans_;
    QPointer<TagCollection> tags_;
    StructureCollection* structure_;
    SessionParameters* params_;
    ParameterForm* form_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* summary_;
    QTableView* list_;
    StructureListModel* model_;
    StructureEditBox* edit_;
    OccupancyImageView* image_;
    QLabel* message_;
    TaskRunner::TaskId task_ = 0;
    int scanCount_ = 0;
};

} // namespace scantag::widgets
