#pragma once
// StructureViewLink: keeps the 3D view's structure overlays in step with the Structure panel.
// Floor, ceiling, walls and columns become translucent patches, openings coloured frames (door,
// window, hole: StructureColours); the element selected in the list is highlighted in the view; a
// click on an element in the view (not on a marker) selects it in the list; and a tag selected in
// the Tags panel highlights the element that carries its EPC (the stage's tag refinement stores
// it), selecting it in the list too. Owned by the panel (a child QObject); GUI thread only.
#include "core/model/StructureSection.h"
#include "widgets/view/StructureScene.h"

#include <QObject>
#include <QPoint>
#include <QPointer>

namespace scantag::widgets {

class PointCloudView;
class StructurePanel;
class TagsPanel;

class StructureViewLink : public QObject {
    Q_OBJECT
public:
    StructureViewLink(StructurePanel* panel, PointCloudView* view, TagsPanel* tags = nullptr);

    // The overlays for a structure (element ids as shape ids).
    static StructureScene sceneFor(const model::StructureSection& s);
    // The element carrying this EPC (case-insensitive), or empty.
    static QString elementOfTag(const model::StructureSection& s, const QString& epc);
    // The element drawn under a widget pixel: openings before columns before walls, the smallest
    // on screen first (a frame inside its wall wins); floor and ceiling are not clickable, they
    // cover everything seen from above.
    QString elementAt(QPoint widgetPixel) const;

protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    void rebuild();

    QPointer<StructurePanel> panel_;
    QPointer<PointCloudView> view_;
    StructureScene scene_;
    QPoint pressPos_;
    bool pressed_ = false;
};

} // namespace scantag::widgets
