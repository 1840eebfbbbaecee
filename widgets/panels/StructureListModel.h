#pragma once
// StructureListModel: the Structure panel's results list over a StructureCollection's current
// structure. One row per element (floor, ceiling, walls with length x height, openings with type
// and size, moldings with profile x depth, columns), then one row per tag that matched nothing (or whose element a correction
// removed). Columns: element, size, and what the tags did to it ("width 0.842 -> 0.850 m").
// Read only; rebuilt on every change of the collection. GUI thread only.
#include "core/structure/StructureTypes.h"

#include <QAbstractTableModel>
#include <QPointer>

#include <string>
#include <vector>

namespace scantag::widgets {

class StructureCollection;

// What is not known about an opening's size, for the list and the edit box: its edges that stop at
// something standing in front of the wall (a curtain, furniture) rather than at wall surface, and
// the range the true width or height lies in (between what was seen through and the box grown
// over the occlusion). Empty when every edge is measured, or a tag has set the size.
QString openingUncertainty(const structure::Opening& o);

enum class StructureColumn { Element = 0, Size, Tags, Count };
enum class StructureRowKind { Floor, Ceiling, Wall, Opening, Molding, Column, UnmatchedTag };

class StructureListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kIdRole = Qt::UserRole + 1;   // element id (W1, O2, FLOOR, ...) or the tag's EPC
    static constexpr int kKindRole = Qt::UserRole + 2; // int(StructureRowKind)

    explicit StructureListModel(StructureCollection* structure, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

    // Row of an element id, or -1.
    int rowOf(const QString& id) const;
    QString idAt(int row) const;
    StructureRowKind kindAt(int row) const;
    int countOf(StructureRowKind kind) const;

private:
    struct Row {
        StructureRowKind kind;
        QString id, element, size, tags, tooltip;
    };
    void rebuild();

    QPointer<StructureCollection> structure_;
    std::vector<Row> rows_;
};

} // namespace scantag::widgets
