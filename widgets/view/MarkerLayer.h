#pragma once
// Internal to PointCloudView: the markers, drawn in an overlay renderer (layer 1) that shares the
// main camera, so they stay visible in front of walls and ceilings: an inventory marker is meant
// to be found, not hidden. Markers are screen-sized spheres (constant pixels at any zoom) with a
// billboard text label each; the highlighted marker is drawn larger in another colour. Labels are
// drawn for at most kMaxLabels markers (the highlighted one always), so a table of thousands of
// tags does not stall every frame. GUI thread only.
#include "widgets/view/Marker.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkActor;
class vtkBillboardTextActor3D;
class vtkPolyData;
class vtkRenderer;

namespace scantag::widgets {

class MarkerLayer {
public:
    static constexpr std::size_t kMaxLabels = 300;
    static constexpr double kMarkerRgb[3] = {1.0, 0.55, 0.0};    // orange: apart from every colour mode's ramp
    static constexpr double kHighlightRgb[3] = {1.0, 0.0, 1.0};  // magenta
    static constexpr float kMarkerSizePx = 14.0f;
    static constexpr float kHighlightSizePx = 24.0f;

    explicit MarkerLayer(vtkRenderer* overlay);
    ~MarkerLayer(); // removes its actors
    MarkerLayer(const MarkerLayer&) = delete;
    MarkerLayer& operator=(const MarkerLayer&) = delete;

    // viewOrigin is subtracted in double (see PointCloudView).
    void setMarkers(std::vector<Marker> markers, const Eigen::Vector3d& viewOrigin);
    const std::vector<Marker>& markers() const { return markers_; }
    void setHighlighted(std::optional<std::size_t> index);
    std::optional<std::size_t> highlighted() const { return highlighted_; }
    void setVisible(bool on);
    bool visible() const { return visible_; }

private:
    void rebuildHighlight();

    vtkRenderer* overlay_;
    std::vector<Marker> markers_;
    Eigen::Vector3d viewOrigin_ = Eigen::Vector3d::Zero();
    std::optional<std::size_t> highlighted_;
    bool visible_ = true;
    vtkSmartPointer<vtkPolyData> points_;
    vtkSmartPointer<vtkActor> pointsActor_;
    vtkSmartPointer<vtkPolyData> highlightPoint_;
    vtkSmartPointer<vtkActor> highlightActor_;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
    vtkSmartPointer<vtkBillboardTextActor3D> highlightLabel_;
};

} // namespace scantag::widgets
