#include "widgets/view/MarkerLayer.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

namespace scantag::widgets {

namespace {

vtkSmartPointer<vtkPolyData> vertices(const std::vector<Eigen::Vector3d>& local) {
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& p : local) {
        const vtkIdType id = pts->InsertNextPoint(p.x(), p.y(), p.z());
        verts->InsertNextCell(1, &id);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(pts);
    data->SetVerts(verts);
    return data;
}

vtkSmartPointer<vtkActor> sphereActor(vtkPolyData* data, const double rgb[3], float sizePx) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetPointSize(sizePx);
    p->SetRenderPointsAsSpheres(true);
    // Flat colour: the pixel tests and the eye both want the marker's colour, not a shading of it.
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
    return actor;
}

vtkSmartPointer<vtkBillboardTextActor3D> label(const Marker& m, const Eigen::Vector3d& local, bool highlighted) {
    auto a = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    a->SetInput((highlighted && !m.detail.isEmpty() ? m.detail : m.text).toUtf8().constData());
    a->SetPosition(local.x(), local.y(), local.z());
    a->SetDisplayOffset(12, 8); // right of and above the sphere, so the marker itself stays visible
    vtkTextProperty* tp = a->GetTextProperty();
    tp->SetFontSize(highlighted ? 16 : 13);
    tp->SetBold(highlighted);
    tp->SetColor(1.0, 1.0, 1.0);
    tp->SetBackgroundColor(0.05, 0.05, 0.08);
    tp->SetBackgroundOpacity(highlighted ? 0.9 : 0.65);
    tp->SetFrame(highlighted);
    tp->SetFrameColor(MarkerLayer::kHighlightRgb[0], MarkerLayer::kHighlightRgb[1], MarkerLayer::kHighlightRgb[2]);
    tp->SetJustificationToLeft();
    tp->SetVerticalJustificationToBottom();
    return a;
}

} // namespace

MarkerLayer::MarkerLayer(vtkRenderer* overlay) : overlay_(overlay) {}

MarkerLayer::~MarkerLayer() {
    if (pointsActor_) overlay_->RemoveActor(pointsActor_);
    if (highlightActor_) overlay_->RemoveActor(highlightActor_);
    if (highlightLabel_) overlay_->RemoveActor(highlightLabel_);
    for (auto& l : labels_)
        if (l) overlay_->RemoveActor(l);
}

void MarkerLayer::setMarkers(std::vector<Marker> markers, const Eigen::Vector3d& viewOrigin) {
    if (pointsActor_) overlay_->RemoveActor(pointsActor_);
    for (auto& l : labels_)
        if (l) overlay_->RemoveActor(l);
    labels_.clear();
    pointsActor_ = nullptr;
    markers_ = std::move(markers);
    viewOrigin_ = viewOrigin;
    if (highlighted_ && *highlighted_ >= markers_.size()) highlighted_.reset();
    std::vector<Eigen::Vector3d> local;
    for (const auto& m : markers_) local.push_back(m.world - viewOrigin_);
    if (!local.empty()) {
        points_ = vertices(local);
        pointsActor_ = sphereActor(points_, kMarkerRgb, kMarkerSizePx);
        pointsActor_->SetVisibility(visible_);
        overlay_->AddActor(pointsActor_);
        labels_.resize(markers_.size());
        for (std::size_t i = 0; i < markers_.size() && i < kMaxLabels; ++i) {
            if (markers_[i].text.isEmpty()) continue;
            labels_[i] = label(markers_[i], local[i], false);
            labels_[i]->SetVisibility(visible_);
            overlay_->AddActor(labels_[i]);
        }
    }
    rebuildHighlight();
}

void MarkerLayer::setHighlighted(std::optional<std::size_t> index) {
    if (index && *index >= markers_.size()) index.reset();
    highlighted_ = index;
    rebuildHighlight();
}

void MarkerLayer::rebuildHighlight() {
    if (highlightActor_) overlay_->RemoveActor(highlightActor_);
    if (highlightLabel_) overlay_->RemoveActor(highlightLabel_);
    highlightActor_ = nullptr;
    highlightLabel_ = nullptr;
    // The highlighted marker's own label gives way to the larger one drawn below.
    for (std::size_t i = 0; i < labels_.size(); ++i)
        if (labels_[i]) labels_[i]->SetVisibility(visible_ && (!highlighted_ || *highlighted_ != i));
    if (!highlighted_) return;
    const Marker& m = markers_[*highlighted_];
    const Eigen::Vector3d local = m.world - viewOrigin_;
    highlightPoint_ = vertices({local});
    highlightActor_ = sphereActor(highlightPoint_, kHighlightRgb, kHighlightSizePx);
    highlightActor_->SetVisibility(visible_);
    overlay_->AddActor(highlightActor_);
    if (!m.text.isEmpty() || !m.detail.isEmpty()) {
        highlightLabel_ = label(m, local, true);
        highlightLabel_->SetVisibility(visible_);
        overlay_->AddActor(highlightLabel_);
    }
}

void MarkerLayer::setVisible(bool on) {
    visible_ = on;
    if (pointsActor_) pointsActor_->SetVisibility(on);
    if (highlightActor_) highlightActor_->SetVisibility(on);
    if (highlightLabel_) highlightLabel_->SetVisibility(on);
    for (std::size_t i = 0; i < labels_.size(); ++i)
        if (labels_[i]) labels_[i]->SetVisibility(on && (!highlighted_ || *highlighted_ != i));
}

} // namespace scantag::widgets
