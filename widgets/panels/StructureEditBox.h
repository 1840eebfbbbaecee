#pragma once
// StructureEditBox: the Structure panel's manual corrections for the selected elements: delete a
// wall or an opening, merge two selected walls, split a wall at a distance from its start, and
// set an opening's rectangle numerically (along the wall, and above the floor). It only asks;
// the panel turns each request into an undo step. GUI thread only.
#include "core/structure/StructureTypes.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace scantag::widgets {

class StructureEditBox : public QWidget {
    Q_OBJECT
public:
    explicit StructureEditBox(QWidget* parent = nullptr);

    // The selection: nothing, one wall, two walls, one opening or one molding (others: only Delete
    // where it applies).
    void setSelection(const std::vector<const structure::Wall*>& walls, const structure::Opening* opening,
                      const structure::Wall* openingWall, const structure::Molding* molding = nullptr);

    QPushButton* deleteButton() const { return delete_; }
    QPushButton* mergeButton() const { return merge_; }
    QPushButton* splitButton() const { return split_; }
    QDoubleSpinBox* splitAt() const { return splitAt_; }
    QDoubleSpinBox* rectEdit(int i) const { return rect_[i]; } // 0 u0, 1 u1, 2 sill z0, 3 top z1
    QPushButton* applyRectButton() const { return applyRect_; }
    QString hintText() const; // what the box says about the selection

signals:
    void deleteRequested();
    void mergeRequested();
    void splitRequested(double atM);
    void rectRequested(double u0, double u1, double z0, double z1);

private:
    QLabel* hint_;
    QPushButton* delete_;
    QPushButton* merge_;
    QPushButton* split_;
    QDoubleSpinBox* splitAt_;
    QDoubleSpinBox* rect_[4];
    QPushButton* applyRect_;
    QWidget* splitRow_;
    QWidget* rectRow_;
};

} // namespace scantag::widgets
