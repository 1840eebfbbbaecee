#include "widgets/panels/TagMarkerLink.h"

#include "core/rfid/TagRecord.h"
#include "widgets/panels/TagsPanel.h"
#include "widgets/shell/TagCollection.h"
#include "widgets/view/PointCloudView.h"

namespace scantag::widgets {

TagMarkerLink::TagMarkerLink(TagsPanel* panel, PointCloudView* view) : QObject(panel), panel_(panel), view_(view) {
    connect(panel->collection(), &TagCollection::changed, this, &TagMarkerLink::rebuild);
    connect(panel, &TagsPanel::tagSelected, this, [this](const QString& epc) {
        if (view_) view_->setHighlightedMarker(markerOf(epc));
    });
    connect(panel, &TagsPanel::flyToRequested, this, [this](const QString& epc) {
        if (!view_) return;
        if (const auto m = markerOf(epc)) {
            view_->setHighlightedMarker(m);
            view_->flyToMarker(*m);
        }
    });
    connect(panel, &TagsPanel::markersVisibleChanged, view, &PointCloudView::setMarkersVisible);
    connect(view, &PointCloudView::markerPicked, this, [this](const QString& id) {
        if (panel_) panel_->selectTag(id);
    });
    rebuild();
}

std::vector<Marker> TagMarkerLink::markersFor(const std::vector<rfid::TagRecord>& tags) {
    std::vector<Marker> out;
    for (const auto& t : tags) {
        if (!t.position) continue;
        const QString epc = QString::fromStdString(t.epc);
        // One short line per marker keeps a room full of them legible; the highlighted one shows
        // the whole EPC.
        const QString tail = epc.size() <= 8 ? epc : QChar(0x2026) + epc.right(6);
        const QString name = t.label.empty() ? QString::fromUtf8(rfid::toString(t.element).data()) : QString::fromStdString(t.label);
        out.push_back({epc, *t.position, name + QStringLiteral("  ") + tail, name + QLatin1Char('\n') + epc});
    }
    return out;
}

void TagMarkerLink::rebuild() {
    if (!view_ || !panel_) return;
    const QString selected = panel_->selectedEpc();
    view_->setMarkers(markersFor(panel_->collection()->tags()));
    view_->setHighlightedMarker(markerOf(selected));
}

std::optional<std::size_t> TagMarkerLink::markerOf(const QString& epc) const {
    if (!view_ || epc.isEmpty()) return std::nullopt;
    const auto& markers = view_->markers();
    for (std::size_t i = 0; i < markers.size(); ++i)
        if (markers[i].id.compare(epc, Qt::CaseInsensitive) == 0) return i;
    return std::nullopt;
}

} // namespace scantag::widgets
