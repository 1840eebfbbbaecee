#include "widgets/panels/CorrespondenceModel.h"

#include "widgets/shell/PickCollection.h"

#include <QBrush>
#include <QColor>

#include <algorithm>
#include <cmath>

namespace scantag::widgets {

namespace {

using Col = CorrespondenceColumn;

QVariant mm(double m, int decimals = 1) {
    if (!std::isfinite(m)) return {};
    return QString::number(m * 1000.0, 'f', decimals);
}

const registration::ResidualRow* residualOf(const PickCollection& c, const TargetPick& p) {
    const auto& solve = c.lastSolve();
    if (!solve) return nullptr;
    for (const auto& r : solve->result.residuals)
        if (r.target == p.target && r.scan < solve->scanOrder.size() && solve->scanOrder[r.scan] == p.scan) return &r;
    return nullptr;
}

} // namespace

CorrespondenceModel::CorrespondenceModel(PickCollection* picks, QObject* parent) : QAbstractTableModel(parent), picks_(picks) {
    connect(picks_, &PickCollection::changed, this, &CorrespondenceModel::rebuild);
    rebuild();
}

void CorrespondenceModel::rebuild() {
    beginResetModel();
    order_.clear();
    const auto& all = picks_->picks();
    for (std::size_t i = 0; i < all.size(); ++i) order_.push_back(int(i));
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
        const auto &pa = all[std::size_t(a)], &pb = all[std::size_t(b)];
        if (pa.target != pb.target) return targetIdLess(pa.target, pb.target);
        return pa.scan < pb.scan;
    });
    endResetModel();
}

int CorrespondenceModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(order_.size()); }

int CorrespondenceModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(Col::Count); }

int CorrespondenceModel::pickOfRow(int row) const { return row >= 0 && row < int(order_.size()) ? order_[std::size_t(row)] : -1; }

int CorrespondenceModel::rowOf(const std::string& target, const std::string& scan) const {
    const int pick = picks_->pickIndex(target, scan);
    const auto it = std::find(order_.begin(), order_.end(), pick);
    return pick < 0 || it == order_.end() ? -1 : int(it - order_.begin());
}

QVariant CorrespondenceModel::data(const QModelIndex& index, int role) const {
    const int pi = pickOfRow(index.row());
    if (pi < 0) return {};
    const TargetPick& p = picks_->picks()[std::size_t(pi)];
    const auto* res = residualOf(*picks_, p);
    const bool excluded = picks_->isExcluded(p.target, p.scan);
    const bool flagged = res && res->flagged;
    const auto col = Col(index.column());
    if (role == kTargetIdRole) return QString::fromStdString(p.target);
    if (role == kScanRole) return QString::fromStdString(p.scan);
    if (role == kFlaggedRole) return flagged;
    if (role == Qt::TextAlignmentRole)
        return col == Col::Target || col == Col::Scan || col == Col::Status ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                                                            : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ForegroundRole && excluded) return QBrush(QColor(140, 140, 140));
    if (role == Qt::BackgroundRole && flagged && !excluded) return QBrush(QColor(255, 215, 210));
    if (role == Qt::ForegroundRole && flagged && !excluded) return QBrush(QColor(20, 20, 20));
    if (role == Qt::ToolTipRole) {
        if (col == Col::Target && picks_->displayName(p.target) != p.target)
            return tr("Target id %1").arg(QString::fromStdString(p.target));
        if (col == Col::LooMm) return tr("Leave-one-out residual: this observation against the pose solved without it");
        if (col == Col::FitRmsMm && !p.fit) return tr("Loaded from a project: the fit figures are not stored");
        return {};
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    switch (col) {
    case Col::Target: return QString::fromStdString(picks_->displayName(p.target));
    case Col::Scan: return QString::fromStdString(p.scan);
    case Col::FitRmsMm: return p.fit ? mm(p.fit->rmsM, 2) : QVariant();
    case Col::Points: return p.fit ? QVariant(qulonglong(p.fit->pointsUsed)) : QVariant();
    case Col::ShiftMm: return p.fit ? mm(p.fit->shiftM) : QVariant();
    case Col::DxMm: return res ? mm(res->dM.x()) : QVariant();
    case Col::DyMm: return res ? mm(res->dM.y()) : QVariant();
    case Col::DzMm: return res ? mm(res->dM.z()) : QVariant();
    case Col::DMm: return res ? mm(res->dM.norm()) : QVariant();
    case Col::LooMm: return res && res->looM ? mm(*res->looM) : QVariant();
    case Col::Status: {
        QStringList s;
        if (flagged) s << tr("outlier");
        if (excluded) s << tr("excluded");
        if (s.isEmpty()) s << (res ? tr("ok") : tr("not solved"));
        return s.join(QStringLiteral(", "));
    }
    case Col::Count: break;
    }
    return {};
}

QVariant CorrespondenceModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) return {};
    if (role == Qt::ToolTipRole) {
        switch (Col(section)) {
        case Col::FitRmsMm: return tr("RMS of the target fit's residuals");
        case Col::Points: return tr("Points used by the target fit");
        case Col::ShiftMm: return tr("Distance from the click to the fitted centre");
        case Col::DxMm:
        case Col::DyMm:
        case Col::DzMm:
        case Col::DMm: return tr("World offset of this observation from the target's adjusted position");
        case Col::LooMm: return tr("Leave-one-out residual: the observation against a solve without it");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole) return {};
    switch (Col(section)) {
    case Col::Target: return tr("Target");
    case Col::Scan: return tr("Scan");
    case Col::FitRmsMm: return tr("Fit RMS (mm)");
    case Col::Points: return tr("Points");
    case Col::ShiftMm: return tr("Shift (mm)");
    case Col::DxMm: return tr("dX (mm)");
    case Col::DyMm: return tr("dY (mm)");
    case Col::DzMm: return tr("dZ (mm)");
    case Col::DMm: return tr("|d| (mm)");
    case Col::LooMm: return tr("LOO (mm)");
    case Col::Status: return tr("Status");
    case Col::Count: break;
    }
    return {};
}

Qt::ItemFlags CorrespondenceModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (Col(index.column()) == Col::Target) f |= Qt::ItemIsEditable;
    return f;
}

bool CorrespondenceModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || Col(index.column()) != Col::Target) return false;
    const int pi = pickOfRow(index.row());
    if (pi < 0) return false;
    const std::string id = picks_->picks()[std::size_t(pi)].target;
    const QString name = value.toString().trimmed();
    if (name.isEmpty()) {
        emit editRefused(tr("A target needs a name"));
        return false;
    }
    if (name.toStdString() == picks_->displayName(id)) return false;
    for (const auto& t : picks_->targets())
        if (t.id != id && (picks_->displayName(t.id) == name.toStdString() || t.id == name.toStdString())) {
            emit editRefused(tr("Another target is already called %1").arg(name));
            return false;
        }
    emit renameRequested(QString::fromStdString(id), name);
    return true;
}

} // namespace scantag::widgets
