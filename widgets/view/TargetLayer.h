#pragma once
// Internal to PointCloudView: registration targets (TargetGlyph), drawn in the overlay renderer like
// the markers (so a sphere target is not hidden behind its own points), as screen-sized points with
// a billboard label. Colours stay apart from the orange RFID markers and the colour modes' ramps:
// picked targets cyan, outliers red, proposals lime. GUI thread only.
#include "widgets/view/TargetGlyph.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkBillboardTextActor3D;
class vtkRenderer;

namespace scantag::widgets {

class TargetLayer {
public:
    static constexpr double kTargetRgb[3] = {0.0, 0.85, 1.0};
    static constexpr double kFlaggedRgb[3] = {1.0, 0.15, 0.15};
    static constexpr double kProposalRgb[3] = {0.55, 1.0, 0.2};
    static constexpr float kTargetSizePx = 12.0f;
    static constexpr float kProposalSizePx = 16.0f;

    explicit TargetLayer(vtkRenderer* overlay);
    ~TargetLayer(); // removes its actors
    TargetLayer(const TargetLayer&) = delete;
    TargetLayer& operator=(const TargetLayer&) = delete;

    // viewOrigin is subtracted in double (see PointCloudView).
    void setGlyphs(std::vector<TargetGlyph> glyphs, const Eigen::Vector3d& viewOrigin);
    const std::vector<TargetGlyph>& glyphs() const { return glyphs_; }

private:
    void clear();

    vtkRenderer* overlay_;
    std::vector<TargetGlyph> glyphs_;
    std::vector<vtkSmartPointer<vtkActor>> points_;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
};

} // namespace scantag::widgets
