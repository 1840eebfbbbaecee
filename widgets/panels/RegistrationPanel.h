#pragma once
// RegistrationPanel: the dock for registering scans by fiducial targets (issue 4, "Picking").
//  - Scans: the reference (UCS; it keeps its pose, default scan 0) and the scans to register.
//  - Picking: in pick mode a click in the 3D view is snapped by the core target fit (sphere of known
//    radius, or planar disc) on the points around it, synchronously: the fit reads only the local
//    neighbourhood. The fitted centre, RMS and point count are shown; a clearly wrong fit is refused
//    with the core's reason and nothing is added. Targets are named T1, T2, ... (editable).
//  - Proposals: automatic sphere candidates (worker), shown in a list and in the view; each is
//    confirmed (snapped and added as a pick) or dismissed, never added by itself.
//  - Solve (worker, progress and cancel in the status bar; optional ICP): registerScans on the
//    reference and the chosen scans; the poses are written into the ScanCollection, the view redraws,
//    and the RMS, per-scan uncertainty, ICP figures and warnings are shown.
//  - Exclusions (flagged observations, or one chosen), the HTML report and the CSV exports
//    (core/registration/RegistrationReport.h).
//  - Parameters: a form for each registration set (target_fit, sphere_proposals,
//    network_adjustment, target_qa, icp), all read by picking, proposing and solving. The radius
//    beside the target type is target_fit's sphere or disc radius, the same parameter. The sets
//    are a SessionPart (parameters()): saved with the project and restored on opening.
// Every edit (pick, re-pick, rename, delete, exclusion, solve) is one command on the undo stack.
// Problems go to the panel's message line and to logMessage, never to a dialog. GUI thread only.
#include "widgets/shell/PickCollection.h"
#include "widgets/tasks/TaskRunner.h"

#include "core/registration/SphereProposals.h"

#include <QPointer>
#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableView;
class QTableWidget;
class QTabWidget;
class QUndoStack;

namespace scantag::widgets {

class CorrespondenceModel;
class ParameterForm;
class PointCloudView;
class ScanCollection;
class SessionParameters;

struct ProposalItem {
    std::string scan; // scan name
    registration::SphereProposal proposal;
};

class RegistrationPanel : public QWidget {
    Q_OBJECT
public:
    explicit RegistrationPanel(QWidget* parent = nullptr);
    ~RegistrationPanel() override;

    // Wires the panel to the session. Any argument may be null until there is one; the panel then
    // keeps its own undo stack and refuses to pick or solve.
    void attach(ScanCollection* scans, PointCloudView* view, QUndoStack* stack, TaskRunner* runner);
    // Kept for the main window's scan-count hook: refreshes the scan choices.
    void setScanCount(int scans);

    PickCollection* collection() const { return picks_; }
    SessionParameters* parameters() const { return params_; }
    CorrespondenceModel* correspondenceModel() const { return model_; }

    // --- scans
    void setReferenceScan(int index);
    int referenceScan() const;
    void setScanSelected(int index, bool selected); // the reference is always part of a solve
    bool isScanSelected(int index) const;

    // --- picking
    void setPickMode(bool on);
    bool pickMode() const;
    void setTargetKind(TargetKind kind);
    TargetKind targetKind() const;
    // target_fit.target_radius_m (the fits' and the proposals' sphere radius).
    void setSphereRadiusM(double radiusM);
    double sphereRadiusM() const;
    // The target the next pick is of: an existing id, or empty for a new one (T<n+1>).
    void setNextTarget(const QString& id);
    QString nextTarget() const;
    // What a click on point `pointIndex` of scan `scanIndex` does (PointCloudView::pointPicked):
    // fits, and adds or replaces the pick of the next target in that scan as one undo step. Returns
    // false (with the reason in snapText()) when the fit is refused or nothing is open.
    bool pickPoint(int scanIndex, std::size_t pointIndex);
    bool pickLocal(int scanIndex, const Eigen::Vector3d& localClick, const QString& how = {});
    QString snapText() const; // the last fit's figures, or the refusal

    // --- edits (each one undo step; false when there is nothing to do)
    bool renameTarget(const QString& id, const QString& name);
    bool deletePick(const QString& id, const QString& scan);
    bool setObservationExcluded(const QString& id, const QString& scan, bool excluded);
    bool setTargetExcluded(const QString& id, bool excluded);
    bool excludeFlagged(); // every observation the last solve flagged

    // --- proposals
    void proposeTargets(); // on the reference and the selected scans, through the runner
    const std::vector<ProposalItem>& proposals() const { return proposals_; }
    bool confirmProposal(int index); // snaps at the candidate and adds it as a pick of nextTarget()
    void dismissProposal(int index);

    // --- solve and results
    void setIcpEnabled(bool on);
    void solve();
    QString resultText() const; // the solve summary line
    QStringList warnings() const;
    // Report folder (report.html, topview.png, picks.csv, residuals.csv) / the two CSVs: `file` and
    // `file` with "_residuals" before the extension. Need a solve. Return success.
    bool exportReport(const QString& dir);
    bool exportCsv(const QString& file);
    QString messageText() const;

    QTableView* correspondenceTable() const { return table_; }
    QTableWidget* scanResultsTable() const { return scanResults_; }
    QListWidget* proposalList() const { return proposalList_; }
    QTabWidget* tabs() const { return tabs_; }

signals:
    void logMessage(scantag::LogLevel level, const QString& source, const QString& text);
    void solveFinished(bool ok);
    void proposalsFinished(bool ok);

private:
    void buildUi();
    void refreshScans();
    void refreshTargets();
    void refreshResults();
    void refreshGlyphs();
    void refreshButtons();
    void refreshProposals();
    void refreshRadiusEditor(); // the radius of the chosen target type
    void showMessage(scantag::LogLevel level, const QString& text);
    void showSnap(bool ok, const QString& text);
    void push(PickCollection::State after, const QString& text);
    void onSolved(Result<registration::RegistrationResult> result, std::vector<std::string> order,
                  Eigen::Isometry3d worldFromReference);
    std::vector<int> solveScans() const; // reference first
    QString scanName(int index) const;
    void chooseReportDir();
    void chooseCsvFile();

    PickCollection* picks_;
    CorrespondenceModel* model_;
    QUndoStack* ownStack_;
    SessionParameters* params_;
    QPointer<QUndoStack> stack_;
    QPointer<ScanCollection> scans_;
    QPointer<PointCloudView> view_;
    QPointer<TaskRunner> runner_;
    std::vector<ProposalItem> proposals_;
    std::vector<bool> selected_; // per scan index
    bool busy_ = false;

    QComboBox* reference_ = nullptr;
    QListWidget* scanList_ = nullptr;
    QComboBox* kind_ = nullptr;
    ParameterForm* radius_ = nullptr;
    std::vector<ParameterForm*> forms_; // the Parameters tab, one per set
    QComboBox* next_ = nullptr;
    QPushButton* pick_ = nullptr;
    QPushButton* propose_ = nullptr;
    QLabel* snap_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QTableView* table_ = nullptr;
    QPushButton* delete_ = nullptr;
    QPushButton* exclude_ = nullptr;
    QPushButton* excludeFlagged_ = nullptr;
    QListWidget* proposalList_ = nullptr;
    QPushButton* confirm_ = nullptr;
    QPushButton* dismiss_ = nullptr;
    QCheckBox* icp_ = nullptr;
    QPushButton* solve_ = nullptr;
    QLabel* summary_ = nullptr;
    QTableWidget* scanResults_ = nullptr;
    QLabel* warnings_ = nullptr;
    QPushButton* report_ = nullptr;
    QPushButton* csv_ = nullptr;
    QLabel* message_ = nullptr;
};

} // namespace scantag::widgets
