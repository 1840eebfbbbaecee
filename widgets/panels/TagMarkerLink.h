#pragma once
// TagMarkerLink: keeps the 3D view's markers in step with the Tags panel. Tags with a position
// become labelled markers (label and the EPC's last digits; the whole EPC when highlighted); selecting a tag highlights its
// marker; a search hit flies the camera there; clicking a marker selects its tag. Matched-element
// highlighting waits for the structure stage, which has no elements in the view yet. Owned by the
// panel (a child QObject); GUI thread only.
#include "widgets/view/Marker.h"

#include <QObject>
#include <QPointer>

#include <optional>
#include <vector>

namespace scantag::rfid {
struct TagRecord;
}

namespace scantag::widgets {

class PointCloudView;
class TagsPanel;

class TagMarkerLink : public QObject {
    Q_OBJECT
public:
    TagMarkerLink(TagsPanel* panel, PointCloudView* view);

    // The markers for a set of tags: one per tag with a position, id = EPC.
    static std::vector<Marker> markersFor(const std::vector<rfid::TagRecord>& tags);

private:
    void rebuild();
    std::optional<std::size_t> markerOf(const QString& epc) const;

    QPointer<TagsPanel> panel_;
    QPointer<PointCloudView> view_;
};

} // namespace scantag::widgets
