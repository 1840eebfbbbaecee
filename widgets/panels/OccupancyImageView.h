#pragma once
// OccupancyImageView: one wall's occupancy label image (Adan & Huber's labelling: empty, occupied,
// occluded; unseen where no ray reached), floor row at the bottom, scaled to fit with square cells,
// with the wall's openings outlined in their type's colour (the selected one thicker, in magenta)
// and a legend. Read only. GUI thread only.
#include "core/structure/StructureTypes.h"

#include <QImage>
#include <QWidget>

#include <vector>

namespace scantag::widgets {

class OccupancyImageView : public QWidget {
    Q_OBJECT
public:
    explicit OccupancyImageView(QWidget* parent = nullptr);

    // Shows `wall`'s image and the openings on it (others are ignored). No labels: says so.
    void setWall(const structure::Wall& wall, const std::vector<structure::Opening>& openings);
    void clear();
    void setSelectedOpening(const QString& id);

    QString wallId() const { return wallId_; }
    // The label image in the viewer's colours, one pixel per cell (floor row at the bottom).
    const QImage& labelImage() const { return image_; }
    // Cell counts of the shown image, for the caption and tests.
    std::size_t count(structure::CellLabel l) const;
    // Where the image is drawn inside the widget (after the last paint or resize).
    QRectF imageRect() const;

    QSize sizeHint() const override { return {320, 200}; }

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    QString wallId_;
    double lengthM_ = 0, heightM_ = 0, cellM_ = 0.02;
    QImage image_;
    std::vector<std::size_t> counts_ = std::vector<std::size_t>(4, 0);
    std::vector<structure::Opening> openings_;
    QString selected_;
};

} // namespace scantag::widgets
