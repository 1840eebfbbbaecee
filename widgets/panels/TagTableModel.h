#pragma once
// TagTableModel: the session's tags (TagCollection) as a Qt table, one row per tag, columns as in
// TagFields.h (units in the headers) plus a status column: "matched (element id)", "unmatched",
// "conflict (...)", "decoy", or "not matched (no detection run)" until the structure stage has
// given its matches. setData validates (applyTagEdit) and pushes an undoable SetTagCommand; a
// refused edit changes nothing and emits editRefused with the reason. Incomplete records (see
// TagFields.h) show their issue as a tooltip and a warning tint. GUI thread only.
//
// TagFilterModel sorts by tagSortKey (numbers as numbers, empty cells last in either order) and
// filters on a case-insensitive substring of any cell.
#include "widgets/panels/TagFields.h"

#include <QAbstractTableModel>
#include <QPointer>
#include <QSortFilterProxyModel>
#include <QUndoStack>


namespace scantag::widgets {

class TagCollection;

class TagTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kSortRole = Qt::UserRole + 1;
    static constexpr int kEpcRole = Qt::UserRole + 2; // the row's EPC, whatever the column

    TagTableModel(TagCollection* tags, QObject* parent = nullptr);

    // Edits are pushed here; without a stack, setData refuses edits.
    void setUndoStack(QUndoStack* stack) { stack_ = stack; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    QString statusText(int row) const;

signals:
    void editRefused(const QString& reason);

private:
    TagCollection* tags_;
    QPointer<QUndoStack> stack_;
};

class TagFilterModel : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit TagFilterModel(QObject* parent = nullptr);

protected:
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;
};

} // namespace scantag::widgets
