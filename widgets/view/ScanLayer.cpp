#include "widgets/view/ScanLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <numeric>

namespace scantag::widgets {
namespace {

// One poly-vertex cell with 32-bit ids instead of one vertex cell per point: 4 bytes per point of
// connectivity rather than 16, which matters at 20 M points.
vtkSmartPointer<vtkCellArray> oneVertexCellFor(std::size_t n) {
    auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
    offsets->SetNumberOfValues(2);
    offsets->SetValue(0, 0);
    offsets->SetValue(1, vtkTypeInt32(n));
    auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
    connectivity->SetNumberOfValues(vtkIdType(n));
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkTypeInt32(0));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
}

vtkSmartPointer<vtkUnsignedCharArray> wrapColours(std::vector<Rgb8>& colours) {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName("display_rgb");
    array->SetNumberOfComponents(3);
    static_assert(sizeof(Rgb8) == 3, "Rgb8 must be tightly packed to be shared with VTK");
    // save = 1: VTK must not free memory the vector owns.
    array->SetArray(colours.empty() ? nullptr : colours.front().data(), vtkIdType(colours.size() * 3), 1);
    return array;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, float pointSizePx) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    // Nothing upstream changes the data behind the mapper's back; skip pipeline checks per frame.
    mapper->StaticOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    // Points carry no normals; unlit, so the pixel shows exactly the colour mode's colour.
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetPointSize(pointSizePx);
    actor->PickableOff();
    return actor;
}

} // namespace

ScanLayer::ScanLayer(std::shared_ptr<const Scan> scan, vtkRenderer* renderer, float pointSizePx)
    : scan_(std::move(scan)), renderer_(renderer), worldFromScan_(scan_->worldFromScan), pointSizePx_(pointSizePx) {
    const Cloud& cloud = scan_->cloud;
    auto coords = vtkSmartPointer<vtkFloatArray>::New();
    coords->SetNumberOfComponents(3);
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "positions must be tightly packed");
    // Shares the cloud's array: VTK only reads it, and the layer holds the scan alive.
    coords->SetArray(cloud.empty() ? nullptr : const_cast<float*>(cloud.positions.front().data()),
                     vtkIdType(cloud.size() * 3), 1);
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetData(coords);
    fullData_ = vtkSmartPointer<vtkPolyData>::New();
    fullData_->SetPoints(points);
    fullData_->SetVerts(oneVertexCellFor(cloud.size()));
    fullActor_ = makeActor(fullData_, pointSizePx_);
    renderer_->AddActor(fullActor_);
}

ScanLayer::~ScanLayer() {
    renderer_->RemoveActor(fullActor_);
    if (lodActor_) renderer_->RemoveActor(lodActor_);
}

void ScanLayer::setPose(const Eigen::Isometry3d& worldFromScan, const Eigen::Vector3d& viewOrigin) {
    worldFromScan_ = worldFromScan;
    const Eigen::Isometry3d viewLocalFromCloud =
        Eigen::Translation3d(-viewOrigin) * worldFromScan * Eigen::Translation3d(scan_->cloud.origin);
    viewLocalFromCloud_ = viewLocalFromCloud.matrix();
    applyMatrix();
}

void ScanLayer::applyMatrix() {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m->SetElement(r, c, viewLocalFromCloud_(r, c));
    fullActor_->SetUserMatrix(m);
    if (lodActor_) lodActor_->SetUserMatrix(m);
}

void ScanLayer::setColours(std::vector<Rgb8> colours) {
    colours_ = std::move(colours);
    colours_.resize(pointCount(), Rgb8{200, 200, 200});
    fullData_->GetPointData()->SetScalars(wrapColours(colours_));
    rebuildLodColours();
}

void ScanLayer::setLodIndices(std::vector<std::uint32_t> indices) {
    if (indices.size() >= pointCount()) indices.clear(); // a "subset" of everything is just the full actor
    lodIndices_ = std::move(indices);
    if (lodActor_) {
        renderer_->RemoveActor(lodActor_);
        lodActor_ = nullptr;
        lodData_ = nullptr;
    }
    if (lodIndices_.empty()) {
        lodShown_ = false;
        fullActor_->SetVisibility(visible_);
        return;
    }
    const Cloud& cloud = scan_->cloud;
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(lodIndices_.size()));
    auto* out = static_cast<float*>(points->GetVoidPointer(0));
    for (std::size_t k = 0; k < lodIndices_.size(); ++k) {
        const Eigen::Vector3f& p = cloud.positions[lodIndices_[k]];
        out[3 * k] = p.x();
        out[3 * k + 1] = p.y();
        out[3 * k + 2] = p.z();
    }
    lodData_ = vtkSmartPointer<vtkPolyData>::New();
    lodData_->SetPoints(points);
    lodData_->SetVerts(oneVertexCellFor(lodIndices_.size()));
    lodActor_ = makeActor(lodData_, pointSizePx_);
    renderer_->AddActor(lodActor_);
    rebuildLodColours();
    applyMatrix();
    showLod(lodShown_);
}

void ScanLayer::rebuildLodColours() {
    if (!lodData_) return;
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName("display_rgb");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(vtkIdType(lodIndices_.size()));
    unsigned char* out = array->GetPointer(0);
    for (std::size_t k = 0; k < lodIndices_.size(); ++k) {
        const Rgb8& c = lodIndices_[k] < colours_.size() ? colours_[lodIndices_[k]] : Rgb8{200, 200, 200};
        out[3 * k] = c[0];
        out[3 * k + 1] = c[1];
        out[3 * k + 2] = c[2];
    }
    lodData_->GetPointData()->SetScalars(array);
}

void ScanLayer::showLod(bool on) {
    lodShown_ = on && lodActor_;
    fullActor_->SetVisibility(visible_ && !lodShown_);
    if (lodActor_) lodActor_->SetVisibility(visible_ && lodShown_);
}

void ScanLayer::setVisible(bool on) {
    visible_ = on;
    showLod(lodShown_);
}

std::size_t ScanLayer::drawnPointCount() const {
    if (!visible_) return 0;
    return lodShown_ ? lodIndices_.size() : pointCount();
}

void ScanLayer::setPointSize(float pointSizePx) {
    pointSizePx_ = pointSizePx;
    fullActor_->GetProperty()->SetPointSize(pointSizePx);
    if (lodActor_) lodActor_->GetProperty()->SetPointSize(pointSizePx);
}

} // namespace scantag::widgets
