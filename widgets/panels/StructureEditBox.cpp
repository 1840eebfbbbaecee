#include "widgets/panels/StructureEditBox.h"

#include "widgets/panels/StructureListModel.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace scantag::widgets {

namespace {
QDoubleSpinBox* metresBox(QWidget* parent) {
    auto* b = new QDoubleSpinBox(parent);
    b->setDecimals(3);
    b->setSingleStep(0.01);
    b->setSuffix(QStringLiteral(" m"));
    b->setRange(0, 100);
    b->setKeyboardTracking(false);
    return b;
}
} // namespace

StructureEditBox::StructureEditBox(QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    hint_ = new QLabel(this);
    hint_->setWordWrap(true);
    hint_->setForegroundRole(QPalette::PlaceholderText);
    // A wrapped label reports the height of one line to the layout, which then squeezes a hint of
    // two or three lines (an opening with a hidden edge) into the rows around it.
    hint_->setMinimumHeight(3 * hint_->fontMetrics().lineSpacing());
    hint_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    v->addWidget(hint_);

    auto* buttons = new QHBoxLayout;
    delete_ = new QPushButton(tr("Delete"), this);
    delete_->setToolTip(tr("Delete the selected false wall or opening (Del)"));
    delete_->setShortcut(QKeySequence::Delete);
    merge_ = new QPushButton(tr("Merge walls"), this);
    merge_->setToolTip(tr("Merge the two selected walls into one"));
    buttons->addWidget(delete_);
    buttons->addWidget(merge_);
    buttons->addStretch(1);
    v->addLayout(buttons);

    splitRow_ = new QWidget(this);
    auto* sr = new QHBoxLayout(splitRow_);
    sr->setContentsMargins(0, 0, 0, 0);
    sr->addWidget(new QLabel(tr("Split at"), splitRow_));
    splitAt_ = metresBox(splitRow_);
    splitAt_->setToolTip(tr("Distance from the wall's start"));
    sr->addWidget(splitAt_);
    split_ = new QPushButton(tr("Split wall"), splitRow_);
    sr->addWidget(split_);
    sr->addStretch(1);
    v->addWidget(splitRow_);

    rectRow_ = new QWidget(this);
    auto* g = new QGridLayout(rectRow_);
    g->setContentsMargins(0, 0, 0, 0);
    const QString names[4] = {tr("From"), tr("To"), tr("Sill"), tr("Top")};
    const QString tips[4] = {tr("Left edge, along the wall from its start"), tr("Right edge, along the wall from its start"),
                             tr("Bottom edge above the floor (0 for a door)"), tr("Top edge above the floor")};
    for (int i = 0; i < 4; ++i) {
        rect_[i] = metresBox(rectRow_);
        rect_[i]->setToolTip(tips[i]);
        g->addWidget(new QLabel(names[i], rectRow_), i / 2, (i % 2) * 2);
        g->addWidget(rect_[i], i / 2, (i % 2) * 2 + 1);
    }
    applyRect_ = new QPushButton(tr("Set rectangle"), rectRow_);
    g->addWidget(applyRect_, 2, 0, 1, 4, Qt::AlignLeft);
    v->addWidget(rectRow_);

    connect(delete_, &QPushButton::clicked, this, &StructureEditBox::deleteRequested);
    connect(merge_, &QPushButton::clicked, this, &StructureEditBox::mergeRequested);
    connect(split_, &QPushButton::clicked, this, [this] { emit splitRequested(splitAt_->value()); });
    connect(applyRect_, &QPushButton::clicked, this,
            [this] { emit rectRequested(rect_[0]->value(), rect_[1]->value(), rect_[2]->value(), rect_[3]->value()); });
    setSelection({}, nullptr, nullptr);
}

void StructureEditBox::setSelection(const std::vector<const structure::Wall*>& walls, const structure::Opening* opening,
                                    const structure::Wall* openingWall, const structure::Molding* molding) {
    const bool oneWall = walls.size() == 1 && !opening && !molding, twoWalls = walls.size() == 2 && !opening && !molding;
    delete_->setEnabled(int(walls.size()) + bool(opening) + bool(molding) == 1);
    merge_->setEnabled(twoWalls);
    splitRow_->setVisible(oneWall);
    rectRow_->setVisible(opening && walls.empty());
    if (oneWall) {
        const double len = (walls[0]->end - walls[0]->start).norm();
        splitAt_->setRange(0, len);
        splitAt_->setValue(len / 2);
    }
    if (opening && walls.empty()) {
        const double len = openingWall ? (openingWall->end - openingWall->start).norm() : 100.0;
        const double h = openingWall ? openingWall->heightM : 100.0;
        const double values[4] = {opening->u0, opening->u1, opening->z0, opening->z1};
        for (int i = 0; i < 4; ++i) {
            rect_[i]->setRange(0, i < 2 ? len : h);
            rect_[i]->setValue(values[i]);
        }
    }
    if (twoWalls)
        hint_->setText(tr("Merge %1 and %2 into one wall.").arg(QString::fromStdString(walls[0]->id), QString::fromStdString(walls[1]->id)));
    else if (oneWall)
        hint_->setText(tr("Wall %1: delete it, or split it. Ctrl+click a second wall to merge.").arg(QString::fromStdString(walls[0]->id)));
    else if (opening && walls.empty())
    {
        // A hidden edge is the one the operator most likely has to set (or a tag will).
        const QString u = openingUncertainty(*opening);
        hint_->setText(u.isEmpty() ? tr("Opening %1: delete it, or set its rectangle.").arg(QString::fromStdString(opening->id))
                                   : tr("Opening %1 (%2): delete it, or set its rectangle.").arg(QString::fromStdString(opening->id), u));
    }
    else if (molding && walls.empty() && !opening)
        hint_->setText(tr("Molding %1 (%2): delete it if it is not one.")
                           .arg(QString::fromStdString(molding->id), QString::fromUtf8(structure::toString(molding->kind).data())));
    else
        hint_->setText(tr("Select a wall, an opening or a molding to correct it."));
}

QString StructureEditBox::hintText() const { return hint_->text(); }

} // namespace scantag::widgets
