#pragma once
// Internal to PointCloudView: what the renderer holds for one scan. A full-resolution actor that
// draws straight from the scan's own position array (no copy), and optionally a level-of-detail
// actor with a subset, shown while the camera moves. GUI thread only.
#include "core/geometry/Scan.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <memory>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace scantag::widgets {

class ScanLayer {
public:
    // Adds the scan's actor(s) to `renderer`; the layer keeps the scan alive because VTK reads its
    // positions in place.
    ScanLayer(std::shared_ptr<const Scan> scan, vtkRenderer* renderer, float pointSizePx);
    ~ScanLayer(); // removes the actors from the renderer
    ScanLayer(const ScanLayer&) = delete;
    ScanLayer& operator=(const ScanLayer&) = delete;

    const Scan& scan() const { return *scan_; }
    std::size_t pointCount() const { return scan_->cloud.size(); }

    // The pose the view draws with (initially scan().worldFromScan); picking reports world points
    // with it too.
    const Eigen::Isometry3d& displayedPose() const { return worldFromScan_; }
    // viewOrigin (world metres) is subtracted in double to give the view's local frame (see
    // PointCloudView), so the matrices VTK casts to float hold small numbers.
    void setPose(const Eigen::Isometry3d& worldFromScan, const Eigen::Vector3d& viewOrigin);
    // Maps Cloud::positions (origin not applied) into the view-local frame.
    const Eigen::Matrix4d& viewLocalFromCloud() const { return viewLocalFromCloud_; }

    // One colour per point. The LOD actor gets the matching subset.
    void setColours(std::vector<Rgb8> colours);
    // Indices drawn while the camera moves (sorted). Empty: no LOD actor, the full one is always drawn.
    void setLodIndices(std::vector<std::uint32_t> indices);
    bool hasLod() const { return !lodIndices_.empty(); }
    // Switches between the LOD actor and the full one (no-op without LOD).
    void showLod(bool on);
    // A hidden layer draws nothing (neither actor) and is skipped by picking.
    void setVisible(bool on);
    bool visible() const { return visible_; }
    std::size_t drawnPointCount() const;

    void setPointSize(float pointSizePx);

private:
    void rebuildLodColours();
    void applyMatrix();

    std::shared_ptr<const Scan> scan_;
    vtkRenderer* renderer_ = nullptr;
    Eigen::Isometry3d worldFromScan_ = Eigen::Isometry3d::Identity();
    Eigen::Matrix4d viewLocalFromCloud_ = Eigen::Matrix4d::Identity();
    std::vector<Rgb8> colours_;   // VTK's colour array points into this
    std::vector<std::uint32_t> lodIndices_;
    bool lodShown_ = false;
    bool visible_ = true;
    float pointSizePx_ = 2.0f;

    vtkSmartPointer<vtkPolyData> fullData_;
    vtkSmartPointer<vtkActor> fullActor_;
    vtkSmartPointer<vtkPolyData> lodData_;
    vtkSmartPointer<vtkActor> lodActor_;
};

} // namespace scantag::widgets
