#include "widgets/panels/StructureViewLink.h"

#include "widgets/panels/StructureColours.h"
#include "widgets/panels/StructurePanel.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/shell/StructureCollection.h"
#include "widgets/view/PointCloudView.h"

#include <QMouseEvent>
#include <QPolygonF>

#include <cmath>

namespace scantag::widgets {

namespace {

constexpr int kClickSlopPx = 4;        // as the view's own click
constexpr double kFrameInsetM = 0.02;  // frames sit this far into the room, clear of the wall's points

std::array<double, 3> rgbOf(const QColor& c) { return {c.redF(), c.greenF(), c.blueF()}; }

// What a click picks when shapes overlap: the small things standing on a wall before the wall.
int rankOf(const QString& id, const model::StructureSection& s) {
    if (findOpening(s, id.toStdString())) return 0;
    if (findMolding(s, id.toStdString())) return 1;
    if (id.startsWith(QLatin1Char('C'))) return 2;
    return 3;
}

} // namespace

StructureViewLink::StructureViewLink(StructurePanel* panel, PointCloudView* view, TagsPanel* tags)
    : QObject(panel), panel_(panel), view_(view) {
    connect(panel->collection(), &StructureCollection::changed, this, &StructureViewLink::rebuild);
    connect(panel, &StructurePanel::elementSelected, this, [this](const QString& id) {
        if (view_) view_->setHighlightedStructure(id);
    });
    if (tags)
        connect(tags, &TagsPanel::tagSelected, this, [this](const QString& epc) {
            if (!panel_ || epc.isEmpty()) return;
            const QString id = elementOfTag(panel_->collection()->current(), epc);
            if (!id.isEmpty()) panel_->selectElement(id); // highlights it in the view through elementSelected
        });
    view->installEventFilter(this);
    rebuild();
}

StructureScene StructureViewLink::sceneFor(const model::StructureSection& s) {
    namespace sc = structure_colours;
    StructureScene scene;
    using Style = StructureShape::Style;
    const double zf = s.floor.z, zc = s.ceiling.z;
    if (s.polygon.size() >= 3) {
        StructureShape floor{QStringLiteral("FLOOR"), Style::Patch, {}, rgbOf(sc::kFloor), 0.30};
        StructureShape ceiling{QStringLiteral("CEILING"), Style::Patch, {}, rgbOf(sc::kCeiling), 0.10};
        for (const auto& v : s.polygon) {
            floor.outline.emplace_back(v.x(), v.y(), zf);
            ceiling.outline.emplace_back(v.x(), v.y(), zc);
        }
        scene.shapes.push_back(std::move(floor));
        scene.shapes.push_back(std::move(ceiling));
    }
    for (const auto& w : s.walls) {
        const double top = zf + w.heightM;
        scene.shapes.push_back({QString::fromStdString(w.id), Style::Patch,
                                {{w.start.x(), w.start.y(), zf}, {w.end.x(), w.end.y(), zf}, {w.end.x(), w.end.y(), top},
                                 {w.start.x(), w.start.y(), top}},
                                rgbOf(sc::kWall), 0.22});
    }
    // A point of wall w's plane, `inset` into the room: u along the wall, z above the floor.
    auto onWall = [zf](const structure::Wall& w, double inset) {
        const Eigen::Vector2d d = (w.end - w.start).normalized(), n(-d.y(), d.x()), a = w.start;
        return [=](double u, double z) {
            const Eigen::Vector2d p = a + d * u + n * inset;
            return Eigen::Vector3d(p.x(), p.y(), zf + z);
        };
    };
    for (const auto& o : s.openings) {
        const structure::Wall* w = findWall(s, o.wall);
        if (!w) continue;
        const auto at = onWall(*w, kFrameInsetM);
        scene.shapes.push_back({QString::fromStdString(o.id), Style::Frame,
                                {at(o.u0, o.z0), at(o.u1, o.z0), at(o.u1, o.z1), at(o.u0, o.z1)}, rgbOf(sc::opening(o.kind)), 1.0});
    }
    for (const auto& m : s.moldings) {
        const structure::Wall* w = findWall(s, m.wall);
        if (!w) continue;
        const auto at = onWall(*w, m.depthM); // on the molding's face, in front of the wall's patch
        auto strip = [&](double u0, double u1, double z0, double z1) {
            if (u1 - u0 <= 0 || z1 - z0 <= 0) return;
            scene.shapes.push_back({QString::fromStdString(m.id), Style::Patch, {at(u0, z0), at(u1, z0), at(u1, z1), at(u0, z1)},
                                    rgbOf(sc::kMolding), 0.6});
        };
        const structure::Opening* o = m.opening.empty() ? nullptr : findOpening(s, m.opening);
        if (!o) { strip(m.u0, m.u1, m.z0, m.z1); continue; }
        // An architrave is its jambs, head and (windows) the strip under the sill.
        strip(m.u0, o->u0, m.z0, m.z1);
        strip(o->u1, m.u1, m.z0, m.z1);
        strip(o->u0, o->u1, o->z1, m.z1);
        strip(o->u0, o->u1, m.z0, o->z0);
    }
    for (const auto& c : s.columns) {
        // One patch per side face: a prism of 16 sides for a cylinder, 4 for a square.
        const int sides = c.kind == structure::ColumnKind::Cylinder ? 16 : 4;
        const double r = c.kind == structure::ColumnKind::Cylinder ? c.sizeM / 2 : c.sizeM / std::sqrt(2.0);
        const double a0 = c.kind == structure::ColumnKind::Square ? c.yawDeg * M_PI / 180 + M_PI / 4 : 0.0;
        for (int k = 0; k < sides; ++k) {
            const double a = a0 + 2 * M_PI * k / sides, b = a0 + 2 * M_PI * (k + 1) / sides;
            const Eigen::Vector2d p = c.centre + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            const Eigen::Vector2d q = c.centre + r * Eigen::Vector2d(std::cos(b), std::sin(b));
            scene.shapes.push_back({QString::fromStdString(c.id), Style::Patch,
                                    {{p.x(), p.y(), zf}, {q.x(), q.y(), zf}, {q.x(), q.y(), zc}, {p.x(), p.y(), zc}},
                                    rgbOf(sc::kColumn), 0.35});
        }
    }
    return scene;
}

QString StructureViewLink::elementOfTag(const model::StructureSection& s, const QString& epc) {
    auto same = [&](const std::string& t) { return !t.empty() && epc.compare(QString::fromStdString(t), Qt::CaseInsensitive) == 0; };
    for (const auto& o : s.openings)
        if (same(o.tag)) return QString::fromStdString(o.id);
    for (const auto& w : s.walls)
        if (same(w.tag)) return QString::fromStdString(w.id);
    for (const auto& m : s.moldings)
        if (same(m.tag)) return QString::fromStdString(m.id);
    for (const auto& c : s.columns)
        if (same(c.tag)) return QString::fromStdString(c.id);
    if (same(s.floor.tag)) return QStringLiteral("FLOOR");
    if (same(s.ceiling.tag)) return QStringLiteral("CEILING");
    return {};
}

void StructureViewLink::rebuild() {
    if (!panel_ || !view_) return;
    scene_ = panel_->collection()->hasStructure() ? sceneFor(panel_->collection()->current()) : StructureScene{};
    view_->setStructureScene(scene_);
    view_->setHighlightedStructure(panel_->selectedElement());
}

QString StructureViewLink::elementAt(QPoint widgetPixel) const {
    if (!view_ || !panel_) return {};
    const QPointF click(widgetPixel.x() + 0.5, widgetPixel.y() + 0.5);
    QString best;
    int bestRank = 99;
    double bestArea = 1e300;
    for (const auto& shape : scene_.shapes) {
        if (shape.id == QLatin1String("FLOOR") || shape.id == QLatin1String("CEILING")) continue;
        QPolygonF poly;
        bool onScreen = true;
        for (const auto& p : shape.outline) {
            const auto q = view_->projectToWidget(p);
            if (!q) { onScreen = false; break; }
            poly << *q;
        }
        if (!onScreen || poly.size() < 3) continue;
        // A frame is clicked near its outline or inside; a wall seen edge-on is a line, so grow it.
        const QRectF box = poly.boundingRect().adjusted(-3, -3, 3, 3);
        if (!box.contains(click)) continue;
        if (!poly.containsPoint(click, Qt::OddEvenFill) && std::min(poly.boundingRect().width(), poly.boundingRect().height()) > 6)
            continue;
        int rank = rankOf(shape.id, panel_->collection()->current());
        // A molding seen edge-on (from above, say) is a line along its wall's line, and then the
        // wall is what was meant.
        if (rank == 1 && std::min(poly.boundingRect().width(), poly.boundingRect().height()) <= 6) rank = 4;
        const double area = box.width() * box.height();
        if (rank < bestRank || (rank == bestRank && area < bestArea)) {
            best = shape.id;
            bestRank = rank;
            bestArea = area;
        }
    }
    return best;
}

bool StructureViewLink::eventFilter(QObject* watched, QEvent* e) {
    if (watched == view_ && view_) {
        if (e->type() == QEvent::MouseButtonPress) {
            auto* m = static_cast<QMouseEvent*>(e);
            pressed_ = m->button() == Qt::LeftButton;
            pressPos_ = m->position().toPoint();
        } else if (e->type() == QEvent::MouseButtonRelease && pressed_) {
            auto* m = static_cast<QMouseEvent*>(e);
            pressed_ = false;
            const QPoint pos = m->position().toPoint();
            // A click, not a drag, and not on a marker (markers win, as in the view) nor in pick mode.
            if (m->button() == Qt::LeftButton && (pos - pressPos_).manhattanLength() <= kClickSlopPx && !view_->pickMode() &&
                !view_->markerAt(pos) && panel_) {
                const QString id = elementAt(pos);
                if (!id.isEmpty()) panel_->selectElement(id);
            }
        }
    }
    return QObject::eventFilter(watched, e);
}

} // namespace scantag::widgets
