// The Registration panel's layout and its views of the state; what the buttons do is in
// RegistrationActions.cpp.
#include "widgets/panels/RegistrationPanel.h"

#include "widgets/panels/CorrespondenceModel.h"
#include "widgets/params/ParameterForm.h"
#include "widgets/params/SessionParameters.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/view/PointCloudView.h"

#include "core/registration/Registration.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace scantag::widgets {

namespace {

QString mmText(double m, int decimals = 1) { return QString::number(m * 1000.0, 'f', decimals); }

QString setTitle(const std::string& name) {
    if (name == "target_fit") return RegistrationPanel::tr("Target fit");
    if (name == "sphere_proposals") return RegistrationPanel::tr("Sphere proposals");
    if (name == "network_adjustment") return RegistrationPanel::tr("Network adjustment");
    if (name == "target_qa") return RegistrationPanel::tr("Leave-one-out check");
    if (name == "icp") return RegistrationPanel::tr("ICP refinement");
    return QString::fromStdString(name);
}

QTableWidgetItem* item(const QString& text, bool right = true) {
    auto* it = new QTableWidgetItem(text);
    it->setTextAlignment(right ? (Qt::AlignRight | Qt::AlignVCenter) : (Qt::AlignLeft | Qt::AlignVCenter));
    it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return it;
}

} // namespace

RegistrationPanel::RegistrationPanel(QWidget* parent)
    : QWidget(parent), picks_(new PickCollection(this)), model_(new CorrespondenceModel(picks_, this)),
      ownStack_(new QUndoStack(this)),
      params_(new SessionParameters({registration::targetFitParameters(), registration::proposalParameters(),
                                     registration::adjustParameters(), registration::qaParameters(),
                                     registration::icpParameters()},
                                    this)),
      stack_(ownStack_) {
    buildUi();
    connect(picks_, &PickCollection::changed, this, [this] {
        refreshTargets();
        refreshResults();
        refreshGlyphs();
        refreshButtons();
    });
    connect(model_, &CorrespondenceModel::renameRequested, this, [this](const QString& id, const QString& name) { renameTarget(id, name); });
    connect(model_, &CorrespondenceModel::editRefused, this, [this](const QString& why) { showMessage(LogLevel::Warning, why); });
    refreshScans();
    refreshTargets();
    refreshResults();
    refreshButtons();
}

RegistrationPanel::~RegistrationPanel() = default;

void RegistrationPanel::buildUi() {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(6);

    auto* scansBox = new QGroupBox(tr("Scans"), this);
    auto* scansForm = new QFormLayout(scansBox);
    scansForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    reference_ = new QComboBox(scansBox);
    reference_->setObjectName(QStringLiteral("registrationReference"));
    reference_->setToolTip(tr("The universal coordinate system: this scan keeps its pose, the others are solved into its frame"));
    scanList_ = new QListWidget(scansBox);
    scanList_->setObjectName(QStringLiteral("registrationScans"));
    scanList_->setToolTip(tr("Scans solved together with the reference; unticked scans keep their poses"));
    scanList_->setMaximumHeight(scanList_->fontMetrics().height() * 5 + 8);
    scansForm->addRow(tr("Reference (UCS):"), reference_);
    scansForm->addRow(tr("Register:"), scanList_);
    layout->addWidget(scansBox);

    auto* pickBox = new QGroupBox(tr("Targets"), this);
    auto* pickLayout = new QVBoxLayout(pickBox);
    auto* pickForm = new QFormLayout;
    pickForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto* typeRow = new QHBoxLayout;
    kind_ = new QComboBox(pickBox);
    kind_->addItem(tr("Sphere"), int(TargetKind::Sphere));
    kind_->addItem(tr("Disc (planar)"), int(TargetKind::Disc));
    // The chosen type's radius: target_fit's own parameter, shown here too because an operator
    // changes it with the type (its editor comes from the declaration like every other).
    radius_ = new ParameterForm(pickBox);
    radius_->setObjectName(QStringLiteral("registrationRadius"));
    radius_->layout()->setContentsMargins(0, 0, 0, 0);
    typeRow->addWidget(kind_, 1);
    typeRow->addWidget(radius_);
    pickForm->addRow(tr("Type:"), typeRow);
    next_ = new QComboBox(pickBox);
    next_->setObjectName(QStringLiteral("registrationNextTarget"));
    next_->setToolTip(tr("Which target the next click (or confirmed proposal) is"));
    pickForm->addRow(tr("Next pick:"), next_);
    pickLayout->addLayout(pickForm);
    auto* pickButtons = new QHBoxLayout;
    pick_ = new QPushButton(tr("Pick targets"), pickBox);
    pick_->setObjectName(QStringLiteral("registrationPick"));
    pick_->setCheckable(true);
    pick_->setToolTip(tr("Click targets in the 3D view; each click is snapped to the fitted target centre"));
    propose_ = new QPushButton(tr("Propose spheres"), pickBox);
    propose_->setToolTip(tr("Search the scans for spheres of this radius; you confirm or dismiss each candidate"));
    pickButtons->addWidget(pick_, 1);
    pickButtons->addWidget(propose_, 1);
    pickLayout->addLayout(pickButtons);
    snap_ = new QLabel(pickBox);
    snap_->setObjectName(QStringLiteral("registrationSnap"));
    snap_->setWordWrap(true);
    snap_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    snap_->setText(tr("No pick yet."));
    pickLayout->addWidget(snap_);
    layout->addWidget(pickBox);

    tabs_ = new QTabWidget(this);
    // Correspondences.
    auto* corrPage = new QWidget(tabs_);
    auto* corrLayout = new QVBoxLayout(corrPage);
    corrLayout->setContentsMargins(4, 4, 4, 4);
    table_ = new QTableView(corrPage);
    table_->setObjectName(QStringLiteral("registrationCorrespondences"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    corrLayout->addWidget(table_, 1);
    auto* corrButtons = new QHBoxLayout;
    delete_ = new QPushButton(tr("Delete pick"), corrPage);
    exclude_ = new QPushButton(tr("Exclude"), corrPage);
    exclude_->setToolTip(tr("Leave the selected observation out of the solve (or take it back in)"));
    excludeFlagged_ = new QPushButton(tr("Exclude flagged"), corrPage);
    excludeFlagged_->setToolTip(tr("Leave out every observation the last solve flagged as an outlier; then solve again"));
    corrButtons->addWidget(delete_);
    corrButtons->addWidget(exclude_);
    corrButtons->addStretch(1);
    corrButtons->addWidget(excludeFlagged_);
    corrLayout->addLayout(corrButtons);
    tabs_->addTab(corrPage, tr("Correspondences"));
    // Proposals.
    auto* propPage = new QWidget(tabs_);
    auto* propLayout = new QVBoxLayout(propPage);
    propLayout->setContentsMargins(4, 4, 4, 4);
    proposalList_ = new QListWidget(propPage);
    proposalList_->setObjectName(QStringLiteral("registrationProposals"));
    propLayout->addWidget(proposalList_, 1);
    auto* propButtons = new QHBoxLayout;
    confirm_ = new QPushButton(tr("Confirm as next pick"), propPage);
    dismiss_ = new QPushButton(tr("Dismiss"), propPage);
    propButtons->addWidget(confirm_);
    propButtons->addWidget(dismiss_);
    propButtons->addStretch(1);
    propLayout->addLayout(propButtons);
    tabs_->addTab(propPage, tr("Proposals"));
    // Results.
    auto* resPage = new QWidget(tabs_);
    auto* resLayout = new QVBoxLayout(resPage);
    resLayout->setContentsMargins(4, 4, 4, 4);
    summary_ = new QLabel(resPage);
    summary_->setObjectName(QStringLiteral("registrationSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    resLayout->addWidget(summary_);
    scanResults_ = new QTableWidget(0, 7, resPage);
    scanResults_->setObjectName(QStringLiteral("registrationScanResults"));
    scanResults_->setHorizontalHeaderLabels({tr("Scan"), tr("Status"), tr("σ pos (mm)"), tr("σ rot (mdeg)"), tr("ICP overlap"),
                                             tr("ICP RMSE (mm)"), tr("ICP shift (mm)")});
    scanResults_->verticalHeader()->hide();
    scanResults_->verticalHeader()->setDefaultSectionSize(scanResults_->fontMetrics().height() + 6);
    scanResults_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    scanResults_->horizontalHeader()->setStretchLastSection(true);
    scanResults_->setAlternatingRowColors(true);
    resLayout->addWidget(scanResults_, 1);
    warnings_ = new QLabel(resPage);
    warnings_->setObjectName(QStringLiteral("registrationWarnings"));
    warnings_->setWordWrap(true);
    warnings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    resLayout->addWidget(warnings_);
    auto* exportRow = new QHBoxLayout;
    report_ = new QPushButton(tr("Export report…"), resPage);
    report_->setToolTip(tr("Write report.html, topview.png, picks.csv and residuals.csv into a folder"));
    csv_ = new QPushButton(tr("Export CSV…"), resPage);
    csv_->setToolTip(tr("Write the picks (raw and snapped) and the residuals as CSV"));
    exportRow->addWidget(report_);
    exportRow->addWidget(csv_);
    exportRow->addStretch(1);
    resLayout->addLayout(exportRow);
    tabs_->addTab(resPage, tr("Results"));
    // Parameters: every set's form, from the sets' declarations.
    auto* paramScroll = new QScrollArea(tabs_);
    paramScroll->setObjectName(QStringLiteral("registrationParameters"));
    paramScroll->setWidgetResizable(true);
    auto* paramPage = new QWidget(paramScroll);
    auto* paramLayout = new QVBoxLayout(paramPage);
    paramLayout->setContentsMargins(4, 4, 4, 4);
    for (const ParameterSet& set : params_->sets()) {
        auto* box = new QGroupBox(setTitle(set.name()), paramPage);
        auto* form = new ParameterForm(box);
        form->setObjectName(QStringLiteral("registrationParams_") + QString::fromStdString(set.name()));
        form->setParameters(set);
        (new QVBoxLayout(box))->addWidget(form);
        paramLayout->addWidget(box);
        forms_.push_back(form);
    }
    paramLayout->addStretch(1);
    paramScroll->setWidget(paramPage);
    tabs_->addTab(paramScroll, tr("Parameters"));
    layout->addWidget(tabs_, 1);

    auto* solveRow = new QHBoxLayout;
    icp_ = new QCheckBox(tr("Refine with ICP"), this);
    icp_->setToolTip(tr("After the target solution, point-to-plane ICP on the overlap; warns when it moves a pose more "
                        "than the target solution's uncertainty"));
    solve_ = new QPushButton(tr("Solve"), this);
    solve_->setObjectName(QStringLiteral("registrationSolve"));
    solve_->setDefault(true);
    solve_->setToolTip(tr("Network adjustment of the reference and the ticked scans from all target observations"));
    solveRow->addWidget(icp_);
    solveRow->addStretch(1);
    solveRow->addWidget(solve_);
    layout->addLayout(solveRow);

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("registrationMessage"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->hide();
    layout->addWidget(message_);

    connect(reference_, &QComboBox::currentIndexChanged, this, [this] {
        refreshScans();
        refreshButtons();
    });
    connect(scanList_, &QListWidget::itemChanged, this, [this](QListWidgetItem* it) {
        const int i = it->data(Qt::UserRole).toInt();
        if (i >= 0 && i < int(selected_.size())) selected_[std::size_t(i)] = it->checkState() == Qt::Checked;
        refreshButtons();
    });
    connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
        refreshRadiusEditor();
        propose_->setEnabled(targetKind() == TargetKind::Sphere && !busy_);
    });
    // Every form writes through params_, and every form showing that set follows it (the editor
    // that made the change only gets its own value back).
    for (ParameterForm* form : forms_)
        connect(form, &ParameterForm::parameterChanged, this, [this, form] { params_->set(form->parameters()); });
    connect(radius_, &ParameterForm::parameterChanged, this, [this] { params_->set(radius_->parameters()); });
    connect(params_, &SessionParameters::changed, this, [this](const QString& name) {
        for (ParameterForm* form : forms_)
            if (form->parameters().name() == name.toStdString()) form->showValues(params_->get(name.toStdString()));
        if (name == QLatin1String("target_fit")) radius_->showValues(params_->get("target_fit"));
    });
    connect(params_, &SessionParameters::restored, this, [this] {
        for (ParameterForm* form : forms_) form->showValues(params_->get(form->parameters().name()));
        radius_->showValues(params_->get("target_fit"));
    });
    connect(params_, &SessionParameters::restoreProblem, this,
            [this](const QString& why) { showMessage(LogLevel::Warning, tr("Parameters kept at their defaults: %1").arg(why)); });
    refreshRadiusEditor();
    connect(pick_, &QPushButton::toggled, this, &RegistrationPanel::setPickMode);
    connect(propose_, &QPushButton::clicked, this, &RegistrationPanel::proposeTargets);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] { refreshButtons(); });
    connect(delete_, &QPushButton::clicked, this, [this] {
        const QModelIndex cur = table_->currentIndex();
        if (!cur.isValid()) return;
        deletePick(cur.data(CorrespondenceModel::kTargetIdRole).toString(), cur.data(CorrespondenceModel::kScanRole).toString());
    });
    connect(exclude_, &QPushButton::clicked, this, [this] {
        const QModelIndex cur = table_->currentIndex();
        if (!cur.isValid()) return;
        const QString id = cur.data(CorrespondenceModel::kTargetIdRole).toString(), scan = cur.data(CorrespondenceModel::kScanRole).toString();
        setObservationExcluded(id, scan, !picks_->isExcluded(id.toStdString(), scan.toStdString()));
    });
    connect(excludeFlagged_, &QPushButton::clicked, this, &RegistrationPanel::excludeFlagged);
    connect(confirm_, &QPushButton::clicked, this, [this] { confirmProposal(proposalList_->currentRow()); });
    connect(dismiss_, &QPushButton::clicked, this, [this] { dismissProposal(proposalList_->currentRow()); });
    connect(proposalList_, &QListWidget::currentRowChanged, this, [this] { refreshButtons(); });
    connect(solve_, &QPushButton::clicked, this, &RegistrationPanel::solve);
    connect(report_, &QPushButton::clicked, this, &RegistrationPanel::chooseReportDir);
    connect(csv_, &QPushButton::clicked, this, &RegistrationPanel::chooseCsvFile);
}

void RegistrationPanel::setScanCount(int) {
    refreshScans();
    refreshGlyphs();
    refreshButtons();
}

QString RegistrationPanel::scanName(int index) const {
    if (!scans_ || index < 0 || index >= scans_->count()) return {};
    return QString::fromStdString(scans_->scans()[std::size_t(index)]->name);
}

void RegistrationPanel::refreshScans() {
    const int n = scans_ ? scans_->count() : 0;
    if (int(selected_.size()) != n) selected_.assign(std::size_t(n), true); // a new scan set: all of them
    const QSignalBlocker block(reference_);
    const QString ref = reference_->currentText();
    reference_->clear();
    for (int i = 0; i < n; ++i) reference_->addItem(scanName(i), i);
    const int keep = reference_->findText(ref);
    reference_->setCurrentIndex(keep >= 0 ? keep : (n > 0 ? 0 : -1));
    const QSignalBlocker blockList(scanList_);
    scanList_->clear();
    const int r = referenceScan();
    for (int i = 0; i < n; ++i) {
        if (i == r) continue;
        auto* it = new QListWidgetItem(scanName(i), scanList_);
        it->setData(Qt::UserRole, i);
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        it->setCheckState(selected_[std::size_t(i)] ? Qt::Checked : Qt::Unchecked);
    }
}

void RegistrationPanel::refreshTargets() {
    const QString keep = nextTarget();
    const QSignalBlocker block(next_);
    next_->clear();
    next_->addItem(tr("New target (%1)").arg(QString::fromStdString(picks_->nextTargetId())), QString());
    for (const auto& id : picks_->targetIds()) {
        const std::string name = picks_->displayName(id);
        next_->addItem(name == id ? QString::fromStdString(id) : QStringLiteral("%1 (%2)").arg(QString::fromStdString(name),
                                                                                              QString::fromStdString(id)),
                       QString::fromStdString(id));
    }
    const int i = next_->findData(keep);
    next_->setCurrentIndex(i >= 0 ? i : 0);
}

void RegistrationPanel::refreshResults() {
    const auto& solve = picks_->lastSolve();
    scanResults_->setRowCount(0);
    if (!solve) {
        const auto& records = picks_->state().records;
        summary_->setText(records.empty() ? tr("Not solved yet. Pick at least 3 targets in the reference and in each scan, then Solve.")
                                          : tr("Last solve (from the project): %1, RMS %2 mm. Solve again for the residuals.")
                                                .arg(QString::fromStdString(records.back().label), mmText(records.back().rmsM, 2)));
        warnings_->clear();
        return;
    }
    const auto& r = solve->result;
    int registered = 0; // besides the reference
    for (std::size_t i = 1; i < r.scans.size(); ++i) registered += r.scans[i].registered;
    summary_->setText(tr("<b>RMS %1 mm</b> over the targets; %2 of %3 scans registered into %4 (%5, redundancy %6).")
                          .arg(mmText(r.rmsM, 2))
                          .arg(registered)
                          .arg(r.scans.size() - 1)
                          .arg(QString::fromStdString(solve->scanOrder.front()))
                          .arg(r.adjusted ? tr("network adjustment") : tr("pairwise chaining"))
                          .arg(r.degreesOfFreedom));
    constexpr double kMdeg = 180.0 / std::numbers::pi * 1000.0;
    for (const auto& s : r.scans) {
        const int row = scanResults_->rowCount();
        scanResults_->insertRow(row);
        scanResults_->setItem(row, 0, item(QString::fromStdString(s.name), false));
        auto* status = item(s.registered ? (s.name == solve->scanOrder.front() ? tr("reference") : tr("registered"))
                                         : tr("not registered"), false);
        if (!s.registered) status->setToolTip(QString::fromStdString(s.reason));
        scanResults_->setItem(row, 1, status);
        if (s.sigma.known && s.name != solve->scanOrder.front()) {
            scanResults_->setItem(row, 2, item(mmText(s.sigma.translationNormM(), 2)));
            scanResults_->setItem(row, 3, item(QString::number(s.sigma.rotationNormRad() * kMdeg, 'f', 1)));
        }
        if (s.icp) {
            scanResults_->setItem(row, 4, item(QStringLiteral("%1 %").arg(s.icp->fitness * 100.0, 0, 'f', 0)));
            scanResults_->setItem(row, 5, item(mmText(s.icp->inlierRmseM, 2)));
            scanResults_->setItem(row, 6, item(mmText((s.worldFromScan.translation() - s.targetPose.translation()).norm(), 1)));
        }
    }
    QStringList lines;
    for (const auto& w : r.warnings) lines << QString::fromStdString(w).toHtmlEscaped();
    warnings_->setText(lines.isEmpty() ? tr("No warnings.")
                                       : QStringLiteral("<span style=\"color:#c0392b\"><b>%1</b></span><br>%2")
                                             .arg(tr("%n warning(s):", nullptr, int(lines.size())), lines.join(QStringLiteral("<br>"))));
}

void RegistrationPanel::refreshGlyphs() {
    if (!view_ || !scans_) return;
    std::vector<TargetGlyph> glyphs;
    const auto& solve = picks_->lastSolve();
    for (const auto& p : picks_->picks()) {
        const int si = scans_->indexOf(p.scan);
        if (si < 0) continue;
        bool flagged = false;
        if (solve)
            for (const auto& r : solve->result.residuals)
                if (r.target == p.target && solve->scanOrder[r.scan] == p.scan) flagged = r.flagged && !r.excluded;
        glyphs.push_back({scans_->scans()[std::size_t(si)]->worldFromScan * p.centre,
                          QString::fromStdString(picks_->displayName(p.target)),
                          flagged ? TargetGlyph::Kind::Flagged : TargetGlyph::Kind::Target});
    }
    for (std::size_t i = 0; i < proposals_.size(); ++i) {
        const int si = scans_->indexOf(proposals_[i].scan);
        if (si < 0) continue;
        glyphs.push_back({scans_->scans()[std::size_t(si)]->worldFromScan * proposals_[i].proposal.centre,
                          QStringLiteral("P%1?").arg(i + 1), TargetGlyph::Kind::Proposal});
    }
    view_->setTargetGlyphs(std::move(glyphs));
}

void RegistrationPanel::refreshProposals() {
    proposalList_->clear();
    for (std::size_t i = 0; i < proposals_.size(); ++i) {
        const auto& p = proposals_[i];
        proposalList_->addItem(tr("P%1  %2  score %3, %4 points, RMS %5 mm")
                                   .arg(i + 1)
                                   .arg(QString::fromStdString(p.scan))
                                   .arg(p.proposal.score, 0, 'f', 2)
                                   .arg(qulonglong(p.proposal.support))
                                   .arg(mmText(p.proposal.rmsM, 2)));
    }
    tabs_->setTabText(1, proposals_.empty() ? tr("Proposals") : tr("Proposals (%1)").arg(proposals_.size()));
    refreshGlyphs();
    refreshButtons();
}

void RegistrationPanel::refreshButtons() {
    const bool haveScans = scans_ && !scans_->empty();
    const bool canWork = haveScans && runner_ && !busy_;
    pick_->setEnabled(haveScans);
    propose_->setEnabled(canWork && targetKind() == TargetKind::Sphere);
    solve_->setEnabled(canWork && solveScans().size() >= 2 && !picks_->picks().empty());
    const bool row = table_->currentIndex().isValid();
    delete_->setEnabled(row);
    exclude_->setEnabled(row);
    if (row) {
        const QModelIndex cur = table_->currentIndex();
        exclude_->setText(picks_->isExcluded(cur.data(CorrespondenceModel::kTargetIdRole).toString().toStdString(),
                                             cur.data(CorrespondenceModel::kScanRole).toString().toStdString())
                              ? tr("Include")
                              : tr("Exclude"));
    }
    bool anyFlagged = false;
    if (const auto& s = picks_->lastSolve())
        for (const auto& r : s->result.residuals)
            anyFlagged = anyFlagged || (r.flagged && !picks_->isExcluded(r.target, s->scanOrder[r.scan]));
    excludeFlagged_->setEnabled(anyFlagged);
    const bool proposal = proposalList_->currentRow() >= 0;
    confirm_->setEnabled(proposal);
    dismiss_->setEnabled(proposal);
    report_->setEnabled(picks_->lastSolve().has_value());
    csv_->setEnabled(picks_->lastSolve().has_value());
}

void RegistrationPanel::showMessage(LogLevel level, const QString& text) {
    message_->setText(text);
    message_->setStyleSheet(level >= LogLevel::Warning ? QStringLiteral("color:#c0392b") : QString());
    message_->setVisible(!text.isEmpty());
    if (!text.isEmpty()) emit logMessage(level, tr("Registration"), text);
}

void RegistrationPanel::showSnap(bool ok, const QString& text) {
    snap_->setText(text);
    snap_->setStyleSheet(ok ? QStringLiteral("color:#1e8449") : QStringLiteral("color:#c0392b"));
    emit logMessage(ok ? LogLevel::Info : LogLevel::Warning, tr("Registration"), text);
}

QString RegistrationPanel::snapText() const { return snap_->text(); }
QString RegistrationPanel::resultText() const { return summary_->text(); }
QString RegistrationPanel::messageText() const { return message_->text(); }

QStringList RegistrationPanel::warnings() const {
    QStringList out;
    if (const auto& s = picks_->lastSolve())
        for (const auto& w : s->result.warnings) out << QString::fromStdString(w);
    return out;
}

} // namespace scantag::widgets
