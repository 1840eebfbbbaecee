#include "widgets/view/TargetLayer.h"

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

const double* colourOf(TargetGlyph::Kind k) {
    switch (k) {
    case TargetGlyph::Kind::Target: return TargetLayer::kTargetRgb;
    case TargetGlyph::Kind::Flagged: return TargetLayer::kFlaggedRgb;
    case TargetGlyph::Kind::Proposal: return TargetLayer::kProposalRgb;
    }
    return TargetLayer::kTargetRgb;
}

} // namespace

TargetLayer::TargetLayer(vtkRenderer* overlay) : overlay_(overlay) {}

TargetLayer::~TargetLayer() { clear(); }

void TargetLayer::clear() {
    for (auto& a : points_) overlay_->RemoveActor(a);
    for (auto& l : labels_) overlay_->RemoveActor(l);
    points_.clear();
    labels_.clear();
}

void TargetLayer::setGlyphs(std::vector<TargetGlyph> glyphs, const Eigen::Vector3d& viewOrigin) {
    clear();
    glyphs_ = std::move(glyphs);
    // One actor per kind: a point cloud of vertices rendered as flat screen-sized spheres.
    for (auto kind : {TargetGlyph::Kind::Proposal, TargetGlyph::Kind::Target, TargetGlyph::Kind::Flagged}) {
        auto pts = vtkSmartPointer<vtkPoints>::New();
        pts->SetDataTypeToDouble();
        auto verts = vtkSmartPointer<vtkCellArray>::New();
        for (const auto& g : glyphs_) {
            if (g.kind != kind) continue;
            const Eigen::Vector3d p = g.world - viewOrigin;
            const vtkIdType id = pts->InsertNextPoint(p.x(), p.y(), p.z());
            verts->InsertNextCell(1, &id);
        }
        if (pts->GetNumberOfPoints() == 0) continue;
        auto data = vtkSmartPointer<vtkPolyData>::New();
        data->SetPoints(pts);
        data->SetVerts(verts);
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputData(data);
        auto actor = vtkSmartPointer<vtkActor>::New();
        actor->SetMapper(mapper);
        vtkProperty* prop = actor->GetProperty();
        const double* rgb = colourOf(kind);
        prop->SetColor(rgb[0], rgb[1], rgb[2]);
        prop->SetPointSize(kind == TargetGlyph::Kind::Proposal ? kProposalSizePx : kTargetSizePx);
        prop->SetRenderPointsAsSpheres(true);
        prop->SetAmbient(1.0); // flat colour, as the markers: the eye and the pixel tests want the hue
        prop->SetDiffuse(0.0);
        prop->SetSpecular(0.0);
        overlay_->AddActor(actor);
        points_.push_back(actor);
    }
    for (const auto& g : glyphs_) {
        if (g.text.isEmpty()) continue;
        const Eigen::Vector3d p = g.world - viewOrigin;
        auto a = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        a->SetInput(g.text.toUtf8().constData());
        a->SetPosition(p.x(), p.y(), p.z());
        a->SetDisplayOffset(10, -18); // below right: the RFID labels sit above right
        vtkTextProperty* tp = a->GetTextProperty();
        const double* rgb = colourOf(g.kind);
        tp->SetFontSize(13);
        tp->SetBold(true);
        tp->SetColor(rgb[0], rgb[1], rgb[2]);
        tp->SetBackgroundColor(0.05, 0.05, 0.08);
        tp->SetBackgroundOpacity(0.7);
        tp->SetJustificationToLeft();
        tp->SetVerticalJustificationToBottom();
        overlay_->AddActor(a);
        labels_.push_back(a);
    }
}

} // namespace scantag::widgets
