#include "widgets/panels/StructureListModel.h"

#include "widgets/shell/StructureCollection.h"

#include <QBrush>
#include <QColor>

#include <set>

namespace scantag::widgets {

namespace {

QString metres(double v) { return QString::number(v, 'f', 2); }

QString shortEpc(const std::string& epc) {
    const QString e = QString::fromStdString(epc);
    return e.size() <= 8 ? e : QChar(0x2026) + e.right(6);
}

} // namespace

QString openingUncertainty(const structure::Opening& o) {
    if (!o.tag.empty()) return {};
    QStringList edges, ranges;
    if (!o.firmLeft) edges << QObject::tr("left");
    if (!o.firmRight) edges << QObject::tr("right");
    // A door's bottom is the floor, whatever stood in front of it.
    const bool bottomHidden = !o.firmBottom && o.kind != structure::OpeningKind::Door;
    if (bottomHidden) edges << QObject::tr("bottom");
    if (!o.firmTop) edges << QObject::tr("top");
    if (edges.isEmpty()) return {};
    const QChar dash(0x2013);
    if (!o.firmLeft || !o.firmRight)
        ranges << QObject::tr("width %1%2%3 m").arg(metres(o.seenU1 - o.seenU0), dash, metres(o.widthM()));
    if (bottomHidden || !o.firmTop)
        ranges << QObject::tr("height %1%2%3 m").arg(metres(o.seenZ1 - o.seenZ0), dash, metres(o.heightM()));
    const QString what = edges.size() == 1 ? QObject::tr("%1 edge hidden: %2") : QObject::tr("%1 edges hidden: %2");
    return what.arg(edges.join(QStringLiteral(", ")), ranges.join(QStringLiteral(", ")));
}

StructureListModel::StructureListModel(StructureCollection* structure, QObject* parent)
    : QAbstractTableModel(parent), structure_(structure) {
    connect(structure, &StructureCollection::changed, this, &StructureListModel::rebuild);
    rebuild();
}

void StructureListModel::rebuild() {
    beginResetModel();
    rows_.clear();
    if (structure_ && structure_->hasStructure()) {
        const model::StructureSection& s = structure_->current();
        std::set<std::string> ids{"FLOOR", "CEILING"};
        for (const auto& w : s.walls) ids.insert(w.id);
        for (const auto& o : s.openings) ids.insert(o.id);
        for (const auto& m : s.moldings) ids.insert(m.id);
        for (const auto& c : s.columns) ids.insert(c.id);
        // What the tags did, per element; a tag whose element is gone counts as unmatched.
        auto tagsOf = [&](const std::string& id, QString* tip) {
            QStringList parts, tips;
            for (const auto& t : s.tags) {
                if (t.matched != id) continue;
                const QString what = t.status == "matched" ? (t.change.empty() ? QObject::tr("confirmed") : QString::fromStdString(t.change))
                                                           : QString::fromStdString(t.status + (t.change.empty() ? "" : ": " + t.change));
                parts << shortEpc(t.epc) + QStringLiteral(": ") + what;
                tips << QString::fromStdString(t.epc) + QStringLiteral(": ") + what;
            }
            if (tip) *tip = tips.join(QLatin1Char('\n'));
            return parts.join(QStringLiteral("; "));
        };
        auto add = [&](StructureRowKind k, const std::string& id, QString element, QString size) {
            Row r{k, QString::fromStdString(id), std::move(element), std::move(size), {}, {}};
            r.tags = tagsOf(id, &r.tooltip);
            rows_.push_back(std::move(r));
        };
        add(StructureRowKind::Floor, "FLOOR", tr("Floor"), tr("z %1 m").arg(s.floor.z, 0, 'f', 3));
        add(StructureRowKind::Ceiling, "CEILING", tr("Ceiling"), tr("height %1 m").arg(s.ceiling.z - s.floor.z, 0, 'f', 3));
        for (const auto& w : s.walls)
            add(StructureRowKind::Wall, w.id, tr("Wall %1").arg(QString::fromStdString(w.id)),
                tr("%1 x %2 m").arg(metres(wallLengthM(w)), metres(w.heightM)));
        for (const auto& o : s.openings) {
            QString size = tr("%1 x %2 m").arg(metres(o.widthM()), metres(o.heightM()));
            if (o.kind != structure::OpeningKind::Door) size += tr(", sill %1 m").arg(metres(o.z0));
            const QString unsure = openingUncertainty(o);
            if (!unsure.isEmpty()) size += QStringLiteral("; ") + unsure;
            add(StructureRowKind::Opening, o.id,
                tr("%1 %2 on %3").arg(QString::fromStdString(o.id), QString::fromUtf8(structure::toString(o.kind).data()),
                                      QString::fromStdString(o.wall)),
                size);
            if (!unsure.isEmpty()) {
                QString& tip = rows_.back().tooltip;
                tip = tr("Something in front of the wall (a curtain, furniture) hides an edge of %1 from every scanner: its %2. "
                         "A matching tag sets the size; so does Set rectangle.")
                          .arg(QString::fromStdString(o.id), unsure) +
                      (tip.isEmpty() ? QString() : QStringLiteral("\n") + tip);
            }
        }
        for (const auto& m : s.moldings) {
            QString element = tr("%1 %2 on %3").arg(QString::fromStdString(m.id), QString::fromUtf8(structure::toString(m.kind).data()),
                                                    QString::fromStdString(m.wall));
            if (!m.opening.empty()) element += tr(" around %1").arg(QString::fromStdString(m.opening));
            // Profile x depth in millimetres, as a joiner would order it; then the run.
            add(StructureRowKind::Molding, m.id, element,
                tr("%1 x %2 mm, %3 m").arg(QString::number(m.profileM * 1000, 'f', 0), QString::number(m.depthM * 1000, 'f', 0),
                                           metres(m.lengthM)));
        }
        for (const auto& c : s.columns)
            add(StructureRowKind::Column, c.id,
                tr("Column %1 (%2)").arg(QString::fromStdString(c.id), QString::fromUtf8(structure::toString(c.kind).data())),
                tr("%1 %2 m").arg(c.kind == structure::ColumnKind::Cylinder ? QStringLiteral("\u00d8") : tr("side"), metres(c.sizeM)));
        for (const auto& t : s.tags) {
            const bool gone = !t.matched.empty() && !ids.count(t.matched);
            if (t.status != "unmatched" && !gone) continue;
            Row r{StructureRowKind::UnmatchedTag, QString::fromStdString(t.epc),
                  tr("Tag %1 (%2)").arg(shortEpc(t.epc), QString::fromStdString(t.element)), tr("matched nothing"), {}, {}};
            r.tags = gone ? tr("its element %1 was removed by a correction").arg(QString::fromStdString(t.matched))
                          : QString::fromStdString(t.change);
            r.tooltip = QString::fromStdString(t.epc) + QStringLiteral(": ") + r.tags;
            rows_.push_back(std::move(r));
        }
    }
    endResetModel();
}

int StructureListModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(rows_.size()); }
int StructureListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(StructureColumn::Count); }

QVariant StructureListModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= int(rows_.size())) return {};
    const Row& r = rows_[std::size_t(index.row())];
    const auto col = StructureColumn(index.column());
    switch (role) {
    case Qt::DisplayRole:
        return col == StructureColumn::Element ? r.element : col == StructureColumn::Size ? r.size : r.tags;
    case Qt::ToolTipRole: return r.tooltip.isEmpty() ? QVariant() : r.tooltip;
    case Qt::ForegroundRole:
        if (r.kind == StructureRowKind::UnmatchedTag) return QBrush(QColor(200, 90, 0));
        return {};
    case kIdRole: return r.id;
    case kKindRole: return int(r.kind);
    default: return {};
    }
}

QVariant StructureListModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (StructureColumn(section)) {
    case StructureColumn::Element: return tr("Element");
    case StructureColumn::Size: return tr("Size");
    case StructureColumn::Tags: return tr("Tags");
    default: return {};
    }
}

int StructureListModel::rowOf(const QString& id) const {
    for (std::size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].kind != StructureRowKind::UnmatchedTag && rows_[i].id == id) return int(i);
    return -1;
}

QString StructureListModel::idAt(int row) const { return row >= 0 && row < int(rows_.size()) ? rows_[std::size_t(row)].id : QString(); }

StructureRowKind StructureListModel::kindAt(int row) const {
    return row >= 0 && row < int(rows_.size()) ? rows_[std::size_t(row)].kind : StructureRowKind::UnmatchedTag;
}

int StructureListModel::countOf(StructureRowKind kind) const {
    int n = 0;
    for (const auto& r : rows_) n += r.kind == kind;
    return n;
}

} // namespace scantag::widgets
