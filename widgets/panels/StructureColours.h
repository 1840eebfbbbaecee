#pragma once
// The structure's colours, one set for the 3D view's overlays and the occupancy image viewer, so
// a door is the same green in both.
#include "core/structure/StructureTypes.h"

#include <QColor>

namespace scantag::widgets::structure_colours {

inline QColor opening(structure::OpeningKind k) {
    switch (k) {
    case structure::OpeningKind::Door: return QColor(40, 200, 80);    // green
    case structure::OpeningKind::Window: return QColor(50, 150, 255); // blue
    case structure::OpeningKind::Hole: return QColor(255, 200, 30);   // yellow
    }
    return Qt::white;
}
inline QColor label(structure::CellLabel l) {
    switch (l) {
    case structure::CellLabel::Empty: return QColor(245, 245, 245);
    case structure::CellLabel::Occupied: return QColor(125, 125, 135);
    case structure::CellLabel::Occluded: return QColor(215, 60, 50);
    case structure::CellLabel::Unseen: return QColor(20, 20, 24);
    }
    return Qt::black;
}
inline const QColor kFloor(200, 170, 120);   // warm sand
inline const QColor kCeiling(180, 180, 200); // pale
inline const QColor kWall(120, 170, 230);    // light blue
inline const QColor kColumn(230, 120, 200);  // pink
inline const QColor kMolding(250, 140, 40);  // orange
inline const QColor kHighlight(255, 0, 255); // magenta, as the highlighted marker

} // namespace scantag::widgets::structure_colours
