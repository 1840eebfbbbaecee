#pragma once
// Internal to PointCloudView: the room structure (StructureScene). Patches are translucent
// polygons in the main renderer, pushed back a little in depth (polygon offset) so the points on
// a wall stay crisp in front of its patch; frames are thick lines in the main renderer, so walls in
// front hide them. The highlighted element gets a bright outline in the overlay renderer (always
// visible, like the highlighted marker) and a stronger fill. GUI thread only.
#include "widgets/view/StructureScene.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkRenderer;

namespace scantag::widgets {

class StructureLayer {
public:
    static constexpr double kHighlightRgb[3] = {1.0, 0.0, 1.0}; // magenta, as the highlighted marker
    static constexpr float kFrameWidthPx = 4.0f;
    static constexpr float kHighlightWidthPx = 6.0f;

    StructureLayer(vtkRenderer* main, vtkRenderer* overlay);
    ~StructureLayer(); // removes its actors
    StructureLayer(const StructureLayer&) = delete;
    StructureLayer& operator=(const StructureLayer&) = delete;

    // viewOrigin is subtracted in double (see PointCloudView).
    void setScene(StructureScene scene, const Eigen::Vector3d& viewOrigin);
    const StructureScene& scene() const { return scene_; }
    // Empty: no highlight. An id not in the scene highlights nothing.
    void setHighlighted(const QString& id);
    const QString& highlighted() const { return highlighted_; }
    void setVisible(bool on);
    bool visible() const { return visible_; }

private:
    void clearActors();
    void rebuildHighlight();

    vtkRenderer* main_;
    vtkRenderer* overlay_;
    StructureScene scene_;
    Eigen::Vector3d viewOrigin_ = Eigen::Vector3d::Zero();
    QString highlighted_;
    bool visible_ = true;
    std::vector<vtkSmartPointer<vtkActor>> actors_;
    std::vector<vtkSmartPointer<vtkActor>> highlightMain_, highlightOverlay_;
};

} // namespace scantag::widgets
