#include "widgets/panels/TagTableModel.h"

#include "widgets/panels/TagCommands.h"
#include "widgets/shell/TagCollection.h"

#include <QBrush>
#include <QColor>
#include <QPixmap>
#include <QUndoStack>

namespace scantag::widgets {

TagTableModel::TagTableModel(TagCollection* tags, QObject* parent) : QAbstractTableModel(parent), tags_(tags) {
    connect(tags_, &TagCollection::tagChanged, this,
            [this](int row) { emit dataChanged(index(row, 0), index(row, kTagColumnCount - 1)); });
    connect(tags_, &TagCollection::reset, this, [this] {
        beginResetModel();
        endResetModel();
    });
    connect(tags_, &TagCollection::matchesChanged, this, [this] {
        if (rowCount() > 0) emit dataChanged(index(0, int(TagColumn::Status)), index(rowCount() - 1, int(TagColumn::Status)));
    });
}

int TagTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : tags_->count(); }
int TagTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kTagColumnCount; }

QString TagTableModel::statusText(int row) const {
    if (!tags_->hasMatches()) return tr("not matched (no detection run)");
    const model::TagMatch* m = tags_->matchFor(tags_->at(row).epc);
    if (!m) return tr("unmatched");
    switch (m->status) {
    case model::TagMatchStatus::Matched: return tr("matched (%1)").arg(QString::fromStdString(m->elementId));
    case model::TagMatchStatus::Unmatched: return tr("unmatched");
    case model::TagMatchStatus::Conflict: {
        QStringList ids;
        for (const auto& id : m->candidateIds) ids << QString::fromStdString(id);
        return ids.isEmpty() ? tr("conflict") : tr("conflict (%1)").arg(ids.join(QStringLiteral(", ")));
    }
    case model::TagMatchStatus::Decoy: return tr("decoy");
    }
    return {};
}

QVariant TagTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= tags_->count()) return {};
    const rfid::TagRecord& t = tags_->at(index.row());
    const auto col = TagColumn(index.column());
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        return col == TagColumn::Status ? statusText(index.row()) : tagCellText(t, col);
    case kSortRole: return col == TagColumn::Status ? QVariant(statusText(index.row())) : tagSortKey(t, col);
    case kEpcRole: return QString::fromStdString(t.epc);
    case Qt::DecorationRole:
        if (col == TagColumn::Colour && t.colour) {
            QPixmap swatch(12, 12);
            swatch.fill(QColor(t.colour->r, t.colour->g, t.colour->b));
            return swatch;
        }
        return {};
    case Qt::ToolTipRole:
        if (const auto issue = tagIssue(t)) return tr("Incomplete: %1").arg(*issue);
        if (col == TagColumn::Status) {
            if (const model::TagMatch* m = tags_->matchFor(t.epc); m && !m->note.empty()) return QString::fromStdString(m->note);
        }
        return {};
    case Qt::BackgroundRole:
        if (tagIssue(t)) return QBrush(QColor(255, 200, 120, 90));
        return {};
    default: return {};
    }
}

QVariant TagTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation == Qt::Vertical) return role == Qt::DisplayRole ? QVariant(section + 1) : QVariant();
    if (section < 0 || section >= kTagColumnCount) return {};
    if (role == Qt::DisplayRole) return tagColumnHeader(TagColumn(section));
    if (role == Qt::ToolTipRole) {
        const QString name = tagColumnName(TagColumn(section));
        return name.isEmpty() ? tr("From the structure stage's matches") : tr("Tag table column \"%1\"").arg(name);
    }
    return {};
}

Qt::ItemFlags TagTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    if (isTagColumnEditable(TagColumn(index.column()))) f |= Qt::ItemIsEditable;
    return f;
}

bool TagTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid()) return false;
    if (!stack_) {
        emit editRefused(tr("no undo stack: edits are off"));
        return false;
    }
    TagEdit edit = applyTagEdit(*tags_, index.row(), TagColumn(index.column()), value.toString());
    if (!edit.record) {
        if (!edit.error.isEmpty())
            emit editRefused(tr("Tag %1: %2").arg(shortEpc(tags_->at(index.row()).epc), edit.error));
        return false;
    }
    stack_->push(new SetTagCommand(tags_, index.row(), tags_->at(index.row()), std::move(*edit.record), edit.commandText));
    return true;
}

TagFilterModel::TagFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
    setFilterCaseSensitivity(Qt::CaseInsensitive);
    setFilterKeyColumn(-1);
    setSortRole(TagTableModel::kSortRole);
}

bool TagFilterModel::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    const QVariant a = left.data(TagTableModel::kSortRole), b = right.data(TagTableModel::kSortRole);
    // Empty cells sort after filled ones whichever way the column is sorted.
    const bool descending = sortOrder() == Qt::DescendingOrder;
    if (!a.isValid() || !b.isValid()) return a.isValid() != b.isValid() && (a.isValid() != descending);
    if (a.typeId() == QMetaType::Double && b.typeId() == QMetaType::Double) return a.toDouble() < b.toDouble();
    return QString::compare(a.toString(), b.toString(), Qt::CaseInsensitive) < 0;
}

} // namespace scantag::widgets
