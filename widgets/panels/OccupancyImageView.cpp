#include "widgets/panels/OccupancyImageView.h"

#include "widgets/panels/StructureColours.h"

#include <QPainter>

#include <cmath>

namespace scantag::widgets {

using structure::CellLabel;

namespace {
constexpr int kLegendPx = 22, kCaptionPx = 18, kMarginPx = 6;
}

OccupancyImageView::OccupancyImageView(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void OccupancyImageView::setWall(const structure::Wall& wall, const std::vector<structure::Opening>& openings) {
    wallId_ = QString::fromStdString(wall.id);
    lengthM_ = (wall.end - wall.start).norm();
    heightM_ = wall.heightM;
    const structure::LabelImage& l = wall.labels;
    cellM_ = l.cellM > 0 ? l.cellM : 0.02;
    image_ = QImage();
    counts_.assign(4, 0);
    if (!l.cells.empty()) {
        image_ = QImage(l.cols, l.rows, QImage::Format_RGB32);
        for (int r = 0; r < l.rows; ++r) {
            auto* line = reinterpret_cast<QRgb*>(image_.scanLine(l.rows - 1 - r));
            for (int c = 0; c < l.cols; ++c) {
                const CellLabel v = l.at(c, r);
                line[c] = structure_colours::label(v).rgb();
                ++counts_[std::size_t(v)];
            }
        }
    }
    openings_.clear();
    for (const auto& o : openings)
        if (o.wall == wall.id) openings_.push_back(o);
    update();
}

void OccupancyImageView::clear() {
    wallId_.clear();
    image_ = QImage();
    openings_.clear();
    counts_.assign(4, 0);
    update();
}

void OccupancyImageView::setSelectedOpening(const QString& id) {
    selected_ = id;
    update();
}

std::size_t OccupancyImageView::count(CellLabel l) const { return counts_[std::size_t(l)]; }

QRectF OccupancyImageView::imageRect() const {
    if (image_.isNull()) return {};
    const QRectF area(kMarginPx, kMarginPx + kCaptionPx, width() - 2 * kMarginPx, height() - 2 * kMarginPx - kCaptionPx - kLegendPx);
    if (area.width() <= 0 || area.height() <= 0) return {};
    // Square cells: the wall keeps its proportions.
    const double s = std::min(area.width() / image_.width(), area.height() / image_.height());
    const QSizeF size(image_.width() * s, image_.height() * s);
    return QRectF(area.center() - QPointF(size.width() / 2, size.height() / 2), size);
}

void OccupancyImageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    p.setPen(palette().windowText().color());
    const QRect caption(kMarginPx, kMarginPx, width() - 2 * kMarginPx, kCaptionPx);
    if (wallId_.isEmpty()) {
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Select a wall or an opening to see the wall's occupancy image."));
        return;
    }
    if (image_.isNull()) {
        p.drawText(caption, Qt::AlignLeft | Qt::AlignVCenter, tr("Wall %1").arg(wallId_));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Wall %1 has no occupancy image.").arg(wallId_));
        return;
    }
    p.drawText(caption, Qt::AlignLeft | Qt::AlignVCenter,
               tr("Wall %1: %2 x %3 m, %4 x %5 cells of %6 cm")
                   .arg(wallId_)
                   .arg(lengthM_, 0, 'f', 2)
                   .arg(heightM_, 0, 'f', 2)
                   .arg(image_.width())
                   .arg(image_.height())
                   .arg(cellM_ * 100, 0, 'f', 0));
    const QRectF target = imageRect();
    p.drawImage(target, image_); // nearest: cells stay cells
    const double s = target.width() / image_.width();
    for (const auto& o : openings_) {
        // Cell coordinates: u along the wall from its start, v up from the floor (bottom row).
        const QRectF r(target.left() + o.u0 / cellM_ * s, target.bottom() - o.z1 / cellM_ * s, o.widthM() / cellM_ * s,
                       o.heightM() / cellM_ * s);
        const bool sel = QString::fromStdString(o.id) == selected_;
        QPen pen(sel ? structure_colours::kHighlight : structure_colours::opening(o.kind), sel ? 3.0 : 2.0);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawRect(r);
        p.drawText(r.adjusted(3, 2, 0, 0), Qt::AlignLeft | Qt::AlignTop, QString::fromStdString(o.id));
    }
    // Legend.
    struct Item { QColor c; QString t; };
    const Item items[] = {{structure_colours::label(CellLabel::Empty), tr("empty")},
                          {structure_colours::label(CellLabel::Occupied), tr("occupied")},
                          {structure_colours::label(CellLabel::Occluded), tr("occluded")},
                          {structure_colours::label(CellLabel::Unseen), tr("unseen")},
                          {structure_colours::opening(structure::OpeningKind::Door), tr("door")},
                          {structure_colours::opening(structure::OpeningKind::Window), tr("window")},
                          {structure_colours::opening(structure::OpeningKind::Hole), tr("hole")}};
    int x = kMarginPx;
    const int y = height() - kLegendPx + 4;
    const QFontMetrics fm(font());
    for (const auto& it : items) {
        p.setPen(palette().mid().color());
        p.setBrush(it.c);
        p.drawRect(x, y + 2, 10, 10);
        p.setPen(palette().windowText().color());
        p.drawText(x + 14, y + 11, it.t);
        x += 14 + fm.horizontalAdvance(it.t) + 10;
    }
}

} // namespace scantag::widgets
