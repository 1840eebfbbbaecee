#pragma once
// CorrespondenceModel: the Registration panel's correspondences table, one row per pick (target x
// scan), grouped by target in name order. Shows the fit (RMS, points, how far the centre is from the
// click) and, after a solve, the world residual dX dY dZ |d| and the leave-one-out residual with its
// flag. The Target column is editable: an edit asks for a rename through renameRequested (the panel
// turns it into an undo command); empty or duplicate names are refused with editRefused.
// GUI thread only.
#include <QAbstractTableModel>

#include <string>
#include <vector>

namespace scantag::widgets {

class PickCollection;
struct TargetPick;

enum class CorrespondenceColumn { Target, Scan, FitRmsMm, Points, ShiftMm, DxMm, DyMm, DzMm, DMm, LooMm, Status, Count };

class CorrespondenceModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kTargetIdRole = Qt::UserRole + 1; // the pick's target id (QString)
    static constexpr int kScanRole = Qt::UserRole + 2;     // the pick's scan name (QString)
    static constexpr int kFlaggedRole = Qt::UserRole + 3;  // bool

    explicit CorrespondenceModel(PickCollection* picks, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    // Index into PickCollection::picks() of a row, or -1.
    int pickOfRow(int row) const;
    int rowOf(const std::string& target, const std::string& scan) const;

signals:
    void renameRequested(QString targetId, QString newName);
    void editRefused(QString why);

private:
    void rebuild();

    PickCollection* picks_;
    std::vector<int> order_; // row -> pick index
};

} // namespace scantag::widgets
