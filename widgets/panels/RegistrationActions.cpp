// What the Registration panel's controls do: picking with snapping, the edits (as undo commands),
// proposals and the solve on the task runner, exports. The layout is in RegistrationPanel.cpp.
#include "widgets/panels/CorrespondenceModel.h"
#include "widgets/panels/RegistrationCommands.h"
#include "widgets/panels/RegistrationPanel.h"
#include "widgets/params/ParameterForm.h"
#include "widgets/params/SessionParameters.h"
#include "widgets/shell/ScanCollection.h"
#include "widgets/view/PointCloudView.h"

#include "core/registration/RegistrationReport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>

#include <algorithm>

namespace scantag::widgets {

namespace {

QString mm(double m, int decimals = 1) { return QString::number(m * 1000.0, 'f', decimals); }

std::vector<Scan> copies(const std::vector<std::shared_ptr<const Scan>>& scans) {
    std::vector<Scan> out;
    out.reserve(scans.size());
    for (const auto& s : scans) out.push_back(*s);
    return out;
}

} // namespace

void RegistrationPanel::attach(ScanCollection* scans, PointCloudView* view, QUndoStack* stack, TaskRunner* runner) {
    if (scans_) disconnect(scans_, nullptr, this, nullptr);
    if (view_) disconnect(view_, nullptr, this, nullptr);
    if (runner_) disconnect(runner_, nullptr, this, nullptr);
    scans_ = scans;
    view_ = view;
    runner_ = runner;
    stack_ = stack ? stack : ownStack_;
    if (scans_) {
        connect(scans_, &ScanCollection::changed, this, [this] { setScanCount(scans_->count()); });
        connect(scans_, &ScanCollection::poseChanged, this, [this](int i) {
            if (view_) view_->setScanPose(std::size_t(i), scans_->scans()[std::size_t(i)]->worldFromScan);
            refreshGlyphs();
        });
    }
    if (view_)
        connect(view_, &PointCloudView::pointPicked, this, [this](const PickResult& r) {
            if (pickMode()) pickPoint(r.scanIndex, r.pointIndex);
        });
    if (runner_) connect(runner_, &TaskRunner::busyChanged, this, [this] { refreshButtons(); });
    setScanCount(scans_ ? scans_->count() : 0);
}

// --- scans

void RegistrationPanel::setReferenceScan(int index) {
    const int i = reference_->findData(index);
    if (i >= 0) reference_->setCurrentIndex(i);
}

int RegistrationPanel::referenceScan() const { return reference_->currentIndex() >= 0 ? reference_->currentData().toInt() : -1; }

void RegistrationPanel::setScanSelected(int index, bool selected) {
    if (index < 0 || index >= int(selected_.size())) return;
    selected_[std::size_t(index)] = selected;
    refreshScans();
    refreshButtons();
}

bool RegistrationPanel::isScanSelected(int index) const {
    return index == referenceScan() || (index >= 0 && index < int(selected_.size()) && selected_[std::size_t(index)]);
}

std::vector<int> RegistrationPanel::solveScans() const {
    std::vector<int> out;
    const int r = referenceScan();
    if (r < 0) return out;
    out.push_back(r);
    for (int i = 0; i < int(selected_.size()); ++i)
        if (i != r && selected_[std::size_t(i)]) out.push_back(i);
    return out;
}

// --- picking

void RegistrationPanel::setPickMode(bool on) {
    if (pick_->isChecked() != on) pick_->setChecked(on); // re-enters through toggled
    if (view_) view_->setPickMode(on);
    if (on) snap_->setText(tr("Pick mode: click a target in the 3D view (next: %1).").arg(next_->currentText()));
}

bool RegistrationPanel::pickMode() const { return pick_->isChecked(); }

void RegistrationPanel::setTargetKind(TargetKind kind) { kind_->setCurrentIndex(kind_->findData(int(kind))); }

TargetKind RegistrationPanel::targetKind() const { return TargetKind(kind_->currentData().toInt()); }

void RegistrationPanel::setSphereRadiusM(double radiusM) {
    ParameterSet fit = params_->get("target_fit");
    if (fit.set("target_radius_m", radiusM).ok()) params_->set(fit);
}

double RegistrationPanel::sphereRadiusM() const { return params_->get("target_fit").getDouble("target_radius_m"); }

void RegistrationPanel::refreshRadiusEditor() {
    radius_->setParameters(params_->get("target_fit"),
                           {targetKind() == TargetKind::Sphere ? "target_radius_m" : "disc_radius_m"});
}

void RegistrationPanel::setNextTarget(const QString& id) {
    const int i = next_->findData(id);
    next_->setCurrentIndex(i >= 0 ? i : 0);
}

QString RegistrationPanel::nextTarget() const { return next_->currentData().toString(); }

bool RegistrationPanel::pickPoint(int scanIndex, std::size_t pointIndex) {
    if (!scans_ || scanIndex < 0 || scanIndex >= scans_->count()) return false;
    const Scan& scan = *scans_->scans()[std::size_t(scanIndex)];
    if (pointIndex >= scan.cloud.size()) return false;
    return pickLocal(scanIndex, scan.cloud.pointD(pointIndex));
}

bool RegistrationPanel::pickLocal(int scanIndex, const Eigen::Vector3d& click, const QString& how) {
    if (!scans_ || scanIndex < 0 || scanIndex >= scans_->count()) {
        showSnap(false, tr("Refused: no scan to pick in."));
        return false;
    }
    const Scan& scan = *scans_->scans()[std::size_t(scanIndex)];
    const std::string id = nextTarget().isEmpty() ? picks_->nextTargetId() : nextTarget().toStdString();
    const std::string name = picks_->displayName(id);
    const std::string subject = name + " in " + scan.name;
    const TargetKind kind = targetKind();
    Result<registration::TargetFit> fit = makeError(ErrorCode::Internal, "no fit");
    const ParameterSet& fitSet = params_->get("target_fit");
    if (kind == TargetKind::Sphere) {
        fit = registration::fitSphereTarget(scan.cloud, click, scan.scannerOrigin, registration::sphereFitOptionsFrom(fitSet),
                                            subject);
    } else {
        registration::DiscFitOptions o = registration::discFitOptionsFrom(fitSet);
        o.neighbourhoodM = std::max(o.neighbourhoodM, 2.5 * o.discRadiusM);
        fit = registration::fitDiscTarget(scan.cloud, click, scan.scannerOrigin, o, subject);
    }
    if (!fit) {
        showSnap(false, tr("Refused, nothing added: %1").arg(QString::fromStdString(fit.error().message)));
        return false;
    }
    const Eigen::Vector3d world = scan.worldFromScan * fit->centre;
    showSnap(true, tr("%1: centre (%2, %3, %4) m, fit RMS %5 mm, %6 points, %7 mm from the click.")
                       .arg(QString::fromStdString(subject))
                       .arg(world.x(), 0, 'f', 3)
                       .arg(world.y(), 0, 'f', 3)
                       .arg(world.z(), 0, 'f', 3)
                       .arg(mm(fit->rmsM, 2))
                       .arg(qulonglong(fit->pointsUsed))
                       .arg(mm(fit->shiftM)));
    PickCollection::State s = picks_->state();
    TargetPick p{id, scan.name, kind, click, fit->centre, *fit};
    const int existing = picks_->pickIndex(id, scan.name);
    if (existing >= 0) s.picks[std::size_t(existing)] = p;
    else s.picks.push_back(p);
    push(std::move(s), (existing >= 0 ? tr("Re-pick %1 in %2") : tr("Pick %1 in %2"))
                           .arg(QString::fromStdString(name), QString::fromStdString(scan.name)) + how);
    // Advance to the next target this scan still lacks, so a round of clicks in one scan needs no
    // choosing; after a new target the next click starts another one.
    if (!nextTarget().isEmpty()) {
        QString advance;
        for (const auto& t : picks_->targetIds())
            if (picks_->pickIndex(t, scan.name) < 0) {
                advance = QString::fromStdString(t);
                break;
            }
        setNextTarget(advance);
    }
    return true;
}

// --- edits

void RegistrationPanel::push(PickCollection::State after, const QString& text) {
    stack_->push(new PickStateCommand(picks_, std::move(after), text));
    showMessage(LogLevel::Info, {});
}

bool RegistrationPanel::renameTarget(const QString& id, const QString& name) {
    PickCollection::State s = picks_->state();
    const auto it = std::find_if(s.targets.begin(), s.targets.end(), [&](const auto& t) { return t.id == id.toStdString(); });
    if (it == s.targets.end() || name.trimmed().isEmpty()) return false;
    const QString before = QString::fromStdString(picks_->displayName(it->id));
    const std::string wanted = name.trimmed().toStdString();
    const std::string stored = wanted == it->id ? std::string() : wanted; // back to the id: no display name
    if (stored == it->displayName) return false;
    it->displayName = stored;
    push(std::move(s), tr("Rename target %1 to %2").arg(before, name.trimmed()));
    return true;
}

bool RegistrationPanel::deletePick(const QString& id, const QString& scan) {
    const int i = picks_->pickIndex(id.toStdString(), scan.toStdString());
    if (i < 0) return false;
    PickCollection::State s = picks_->state();
    s.picks.erase(s.picks.begin() + i);
    push(std::move(s), tr("Delete pick %1 in %2").arg(QString::fromStdString(picks_->displayName(id.toStdString())), scan));
    return true;
}

bool RegistrationPanel::setObservationExcluded(const QString& id, const QString& scan, bool excluded) {
    if (picks_->pickIndex(id.toStdString(), scan.toStdString()) < 0) return false;
    PickCollection::State s = picks_->state();
    const std::string key = observationKey(id.toStdString(), scan.toStdString());
    if (excluded == (s.excludedObservations.count(key) > 0)) return false;
    if (excluded) s.excludedObservations.insert(key);
    else s.excludedObservations.erase(key);
    const QString name = QString::fromStdString(picks_->displayName(id.toStdString()));
    push(std::move(s), (excluded ? tr("Exclude %1 in %2") : tr("Include %1 in %2")).arg(name, scan));
    return true;
}

bool RegistrationPanel::setTargetExcluded(const QString& id, bool excluded) {
    PickCollection::State s = picks_->state();
    const auto it = std::find_if(s.targets.begin(), s.targets.end(), [&](const auto& t) { return t.id == id.toStdString(); });
    if (it == s.targets.end() || it->excluded == excluded) return false;
    it->excluded = excluded;
    const QString name = QString::fromStdString(picks_->displayName(id.toStdString()));
    push(std::move(s), (excluded ? tr("Exclude target %1") : tr("Include target %1")).arg(name));
    return true;
}

bool RegistrationPanel::excludeFlagged() {
    const auto& solve = picks_->lastSolve();
    if (!solve) return false;
    PickCollection::State s = picks_->state();
    QStringList names;
    for (const auto& r : solve->result.residuals) {
        const std::string& scan = solve->scanOrder[r.scan];
        if (!r.flagged || picks_->isExcluded(r.target, scan) || picks_->pickIndex(r.target, scan) < 0) continue;
        s.excludedObservations.insert(observationKey(r.target, scan));
        names << QStringLiteral("%1 in %2").arg(QString::fromStdString(picks_->displayName(r.target)), QString::fromStdString(scan));
    }
    if (names.isEmpty()) return false;
    push(std::move(s), tr("Exclude flagged %1").arg(names.join(QStringLiteral(", "))));
    showMessage(LogLevel::Info, tr("Excluded %1; solve again to see the effect.").arg(names.join(QStringLiteral(", "))));
    return true;
}

// --- proposals

void RegistrationPanel::proposeTargets() {
    if (!scans_ || !runner_ || busy_) return;
    std::vector<std::shared_ptr<const Scan>> scans;
    for (int i : solveScans()) scans.push_back(scans_->scans()[std::size_t(i)]);
    const registration::ProposalOptions o =
        registration::proposalOptionsFrom(params_->get("sphere_proposals"), params_->get("target_fit"));
    busy_ = true;
    refreshButtons();
    runner_->run(
        tr("Propose sphere targets"),
        [scans, o](const TaskContext& ctx) -> Result<std::vector<ProposalItem>> {
            std::vector<ProposalItem> out;
            for (std::size_t i = 0; i < scans.size(); ++i) {
                auto found = registration::proposeSphereTargets(*scans[i], o,
                                                               ctx.sub(double(i) / scans.size(), double(i + 1) / scans.size()));
                if (!found) return found.error();
                for (const auto& p : *found) out.push_back({scans[i]->name, p});
            }
            return out;
        },
        [this, o](Result<std::vector<ProposalItem>> result) {
            busy_ = false;
            if (!result) {
                showMessage(LogLevel::Warning, tr("Proposals: %1").arg(QString::fromStdString(result.error().message)));
                refreshButtons();
                emit proposalsFinished(false);
                return;
            }
            // A candidate where a target is already picked in that scan is no news.
            std::erase_if(*result, [&](const ProposalItem& c) {
                return std::any_of(picks_->picks().begin(), picks_->picks().end(), [&](const TargetPick& p) {
                    return p.scan == c.scan && (p.centre - c.proposal.centre).norm() < o.radiusM;
                });
            });
            proposals_ = std::move(*result);
            refreshProposals();
            tabs_->setCurrentIndex(1);
            showMessage(LogLevel::Info, tr("%n sphere candidate(s) found; confirm or dismiss each.", nullptr, int(proposals_.size())));
            emit proposalsFinished(true);
        });
}

bool RegistrationPanel::confirmProposal(int index) {
    if (index < 0 || index >= int(proposals_.size()) || !scans_) return false;
    const ProposalItem c = proposals_[std::size_t(index)];
    const int si = scans_->indexOf(c.scan);
    const TargetKind kind = targetKind();
    setTargetKind(TargetKind::Sphere); // proposals are spheres whatever the type chosen for clicks
    const bool ok = si >= 0 && pickLocal(si, c.proposal.centre, tr(" (proposal)"));
    setTargetKind(kind);
    if (ok) {
        proposals_.erase(proposals_.begin() + index);
        refreshProposals();
    }
    return ok;
}

void RegistrationPanel::dismissProposal(int index) {
    if (index < 0 || index >= int(proposals_.size())) return;
    proposals_.erase(proposals_.begin() + index);
    refreshProposals();
}

// --- solve

void RegistrationPanel::setIcpEnabled(bool on) { icp_->setChecked(on); }

void RegistrationPanel::solve() {
    if (!scans_ || !runner_ || busy_) return;
    const std::vector<int> order = solveScans();
    if (order.size() < 2) {
        showMessage(LogLevel::Warning, tr("Solve: choose at least one scan to register besides the reference."));
        return;
    }
    std::vector<std::shared_ptr<const Scan>> scans;
    std::vector<std::string> names;
    for (int i : order) {
        scans.push_back(scans_->scans()[std::size_t(i)]);
        names.push_back(scans.back()->name);
    }
    std::vector<registration::Pick> picks;
    for (const auto& p : picks_->corePicks())
        if (std::find(names.begin(), names.end(), p.scan) != names.end()) picks.push_back(p);
    registration::RegistrationOptions o;
    o.snap = false; // the picks are already the fitted centres
    const ParameterSet& fitSet = params_->get("target_fit");
    o.sphere = registration::sphereFitOptionsFrom(fitSet);
    o.disc = registration::discFitOptionsFrom(fitSet);
    o.checker = registration::checkerFitOptionsFrom(fitSet);
    o.adjustment = registration::adjustOptionsFrom(params_->get("network_adjustment"));
    o.qa = registration::qaOptionsFrom(params_->get("target_qa"));
    o.icpOptions = registration::icpOptionsFrom(params_->get("icp"));
    o.exclude = picks_->exclusions();
    o.icp = icp_->isChecked();
    const Eigen::Isometry3d worldFromReference = scans.front()->worldFromScan;
    busy_ = true;
    refreshButtons();
    runner_->run(
        o.icp ? tr("Solve registration with ICP") : tr("Solve registration"),
        [scans, picks, o](const TaskContext& ctx) { return registration::registerScans(copies(scans), picks, o, ctx); },
        [this, names, worldFromReference](Result<registration::RegistrationResult> result) {
            onSolved(std::move(result), names, worldFromReference);
        });
}

void RegistrationPanel::onSolved(Result<registration::RegistrationResult> result, std::vector<std::string> order,
                                 Eigen::Isometry3d worldFromReference) {
    busy_ = false;
    refreshButtons();
    if (!result) {
        showMessage(result.error().code == ErrorCode::Cancelled ? LogLevel::Info : LogLevel::Error,
                    result.error().code == ErrorCode::Cancelled ? tr("Solve cancelled; nothing changed.")
                                                                : tr("Solve failed, nothing changed: %1")
                                                                      .arg(QString::fromStdString(result.error().message)));
        emit solveFinished(false);
        return;
    }
    registration::RegistrationResult r = std::move(result).value();
    // The core saw centres only; the report should show the clicks and fits the panel made.
    for (auto& out : r.picks) {
        const int i = picks_->pickIndex(out.target, order[out.scan]);
        if (i < 0) continue;
        const TargetPick& p = picks_->picks()[std::size_t(i)];
        out.raw = p.raw;
        out.fit = p.fit;
    }
    SolveCommand::Poses poses;
    project::RegistrationRecord record;
    const bool icp = std::any_of(r.scans.begin(), r.scans.end(), [](const auto& s) { return s.icp.has_value(); });
    record.label = "targets, " + std::to_string(order.size()) + " scans" + (icp ? ", ICP" : "");
    record.method = std::string(r.adjusted ? "network-adjustment" : "pick-chain") + (icp ? "+icp" : "");
    record.rmsM = r.rmsM;
    int registered = 0;
    for (std::size_t i = 0; i < r.scans.size(); ++i) {
        const auto& s = r.scans[i];
        project::RegisteredPose rp{order[i], std::nullopt, s.reason};
        if (s.registered) {
            rp.worldFromScan = worldFromReference * s.worldFromScan;
            poses[order[i]] = *rp.worldFromScan;
            registered += i > 0;
        }
        record.poses.push_back(rp);
    }
    for (const auto& t : r.targets) record.targets.push_back({t.id, t.observations, t.rmsM});
    PickCollection::State s = picks_->state();
    s.records.push_back(record);
    s.solve = SolveRecord{std::move(r), order};
    const QString text = tr("Solve registration (RMS %1 mm)").arg(mm(s.solve->result.rmsM));
    const auto warnings = s.solve->result.warnings;
    stack_->push(new SolveCommand(picks_, scans_, std::move(s), std::move(poses), text));
    tabs_->setCurrentIndex(2);
    showMessage(warnings.empty() ? LogLevel::Info : LogLevel::Warning,
                tr("%1: %2 of %3 scans registered%4.")
                    .arg(text)
                    .arg(registered)
                    .arg(order.size() - 1)
                    .arg(warnings.empty() ? QString() : tr(", %n warning(s) (see Results)", nullptr, int(warnings.size()))));
    emit solveFinished(true);
}

// --- exports

bool RegistrationPanel::exportReport(const QString& dir) {
    const auto& solve = picks_->lastSolve();
    if (!solve || !scans_) return false;
    std::vector<std::shared_ptr<const Scan>> scans;
    for (const auto& name : solve->scanOrder) {
        const int i = scans_->indexOf(name);
        if (i < 0) {
            showMessage(LogLevel::Error, tr("Export report: scan %1 of the solve is no longer open").arg(QString::fromStdString(name)));
            return false;
        }
        scans.push_back(scans_->scans()[std::size_t(i)]);
    }
    const auto st = registration::writeRegistrationReport(dir.toStdString(), copies(scans), solve->result);
    if (!st) {
        showMessage(LogLevel::Error, QString::fromStdString(st.error().message));
        return false;
    }
    showMessage(LogLevel::Info, tr("Report written to %1").arg(QDir(dir).filePath(QStringLiteral("report.html"))));
    return true;
}

bool RegistrationPanel::exportCsv(const QString& file) {
    const auto& solve = picks_->lastSolve();
    if (!solve || !scans_) return false;
    // The CSV writers only read the scans' names.
    std::vector<Scan> named(solve->scanOrder.size());
    for (std::size_t i = 0; i < named.size(); ++i) named[i].name = solve->scanOrder[i];
    const QFileInfo fi(file);
    const QString residuals = fi.dir().filePath(fi.completeBaseName() + QStringLiteral("_residuals.") +
                                                (fi.suffix().isEmpty() ? QStringLiteral("csv") : fi.suffix()));
    for (const auto& [path, text] : {std::pair{file, registration::picksExportCsv(named, solve->result)},
                                     std::pair{residuals, registration::residualsCsv(named, solve->result)}}) {
        const auto st = registration::writeTextFile(path.toStdString(), text, "registration CSV");
        if (!st) {
            showMessage(LogLevel::Error, QString::fromStdString(st.error().message));
            return false;
        }
    }
    showMessage(LogLevel::Info, tr("Picks written to %1, residuals to %2").arg(file, residuals));
    return true;
}

void RegistrationPanel::chooseReportDir() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Registration report folder"));
    if (!dir.isEmpty()) exportReport(dir);
}

void RegistrationPanel::chooseCsvFile() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export picks and residuals"), QStringLiteral("picks.csv"),
                                                      tr("CSV (*.csv)"));
    if (!file.isEmpty()) exportCsv(file);
}

} // namespace scantag::widgets
