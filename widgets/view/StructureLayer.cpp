#include "widgets/view/StructureLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolygon.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace scantag::widgets {

namespace {

vtkSmartPointer<vtkPoints> localPoints(const StructureShape& s, const Eigen::Vector3d& origin) {
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    for (const auto& p : s.outline) {
        const Eigen::Vector3d l = p - origin;
        pts->InsertNextPoint(l.x(), l.y(), l.z());
    }
    return pts;
}

// Filled polygon, triangulated here: the floor of an L-shaped room is concave, and the mapper's
// own fan would cover the notch.
vtkSmartPointer<vtkPolyData> fill(const StructureShape& s, const Eigen::Vector3d& origin) {
    auto pts = localPoints(s, origin);
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType n = pts->GetNumberOfPoints();
    if (n >= 3) {
        auto polygon = vtkSmartPointer<vtkPolygon>::New();
        polygon->GetPointIds()->SetNumberOfIds(n);
        polygon->GetPoints()->SetNumberOfPoints(n);
        for (vtkIdType i = 0; i < n; ++i) {
            polygon->GetPointIds()->SetId(i, i);
            polygon->GetPoints()->SetPoint(i, pts->GetPoint(i));
        }
        auto tris = vtkSmartPointer<vtkIdList>::New();
        if (n > 3 && polygon->Triangulate(tris) && tris->GetNumberOfIds() >= 3) {
            for (vtkIdType t = 0; t + 2 < tris->GetNumberOfIds(); t += 3) {
                const vtkIdType ids[3] = {tris->GetId(t), tris->GetId(t + 1), tris->GetId(t + 2)};
                polys->InsertNextCell(3, ids);
            }
        } else {
            std::vector<vtkIdType> ids{};
            ids.resize(std::size_t(n));
            for (vtkIdType i = 0; i < n; ++i) ids[std::size_t(i)] = i;
            polys->InsertNextCell(n, ids.data());
        }
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(pts);
    data->SetPolys(polys);
    return data;
}

vtkSmartPointer<vtkPolyData> outline(const StructureShape& s, const Eigen::Vector3d& origin) {
    auto pts = localPoints(s, origin);
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType n = pts->GetNumberOfPoints();
    std::vector<vtkIdType> ids;
    for (vtkIdType i = 0; i < n; ++i) ids.push_back(i);
    if (n >= 2) {
        ids.push_back(0);
        lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(pts);
    data->SetLines(lines);
    return data;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data, const double rgb[3], double opacity, float lineWidth, bool pushBack) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    if (pushBack) {
        // Points on the wall plane win the depth test against their own patch.
        mapper->SetResolveCoincidentTopologyToPolygonOffset();
        mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 8.0);
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetOpacity(opacity);
    p->SetLineWidth(lineWidth);
    // Flat colour: a patch seen edge-on or from behind keeps its colour, and pixel tests can see it.
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
    p->BackfaceCullingOff();
    return actor;
}

} // namespace

StructureLayer::StructureLayer(vtkRenderer* main, vtkRenderer* overlay) : main_(main), overlay_(overlay) {}

StructureLayer::~StructureLayer() { clearActors(); }

void StructureLayer::clearActors() {
    for (auto& a : actors_) main_->RemoveActor(a);
    for (auto& a : highlightMain_) main_->RemoveActor(a);
    for (auto& a : highlightOverlay_) overlay_->RemoveActor(a);
    actors_.clear();
    highlightMain_.clear();
    highlightOverlay_.clear();
}

void StructureLayer::setScene(StructureScene scene, const Eigen::Vector3d& viewOrigin) {
    clearActors();
    scene_ = std::move(scene);
    viewOrigin_ = viewOrigin;
    for (const auto& s : scene_.shapes) {
        const double* rgb = s.rgb.data();
        auto a = s.style == StructureShape::Style::Patch ? actorFor(fill(s, viewOrigin_), rgb, s.opacity, 1.0f, true)
                                                          : actorFor(outline(s, viewOrigin_), rgb, 1.0, kFrameWidthPx, false);
        a->SetVisibility(visible_);
        main_->AddActor(a);
        actors_.push_back(a);
    }
    rebuildHighlight();
}

void StructureLayer::setHighlighted(const QString& id) {
    highlighted_ = id;
    rebuildHighlight();
}

void StructureLayer::rebuildHighlight() {
    for (auto& a : highlightMain_) main_->RemoveActor(a);
    for (auto& a : highlightOverlay_) overlay_->RemoveActor(a);
    highlightMain_.clear();
    highlightOverlay_.clear();
    if (highlighted_.isEmpty()) return;
    for (const auto& s : scene_.shapes) {
        if (s.id != highlighted_) continue;
        if (s.style == StructureShape::Style::Patch) {
            auto f = actorFor(fill(s, viewOrigin_), kHighlightRgb, 0.28, 1.0f, true);
            f->SetVisibility(visible_);
            main_->AddActor(f);
            highlightMain_.push_back(f);
        }
        auto o = actorFor(outline(s, viewOrigin_), kHighlightRgb, 1.0, kHighlightWidthPx, false);
        o->SetVisibility(visible_);
        overlay_->AddActor(o);
        highlightOverlay_.push_back(o);
    }
}

void StructureLayer::setVisible(bool on) {
    visible_ = on;
    for (auto& a : actors_) a->SetVisibility(on);
    for (auto& a : highlightMain_) a->SetVisibility(on);
    for (auto& a : highlightOverlay_) a->SetVisibility(on);
}

} // namespace scantag::widgets
