#include "widgets/view/PointCloudView.h"

#include "core/view/LevelOfDetail.h"
#include "core/view/RobustBounds.h"
#include "core/view/ScreenPick.h"
#include "core/view/TurntableCamera.h"
#include "widgets/view/MarkerLayer.h"
#include "widgets/view/ScanLayer.h"
#include "widgets/view/TargetLayer.h"
#include "widgets/view/StructureLayer.h"

#include <QElapsedTimer>
#include <QEvent>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPlatformSurfaceEvent>
#include <QPointer>
#include <QTimer>
#include <QWheelEvent>
#include <QWindow>
#include <QtGui/qguiapplication_platform.h>

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace scantag::widgets {
namespace {

constexpr double kOrbitDegPerPx = 0.4;
constexpr int kClickSlopPx = 4;     // more movement than this between press and release is a drag
constexpr double kZoomPerWheelStep = 0.8;
constexpr float kDefaultPointSizePx = 2.0f;
// Dark neutral grey: colour modes (grey ramp, RGB, palette) all stay readable against it.
constexpr double kBackground[3] = {0.11, 0.11, 0.13};

} // namespace

struct PointCloudView::Impl {
    vtkSmartPointer<vtkRenderWindow> window;
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkRenderer> overlay; // markers, drawn over the clouds with the same camera
    std::unique_ptr<MarkerLayer> markers;
    std::unique_ptr<TargetLayer> targets;
    std::unique_ptr<StructureLayer> structure;
    WId boundWindowId = 0;
    QPointer<QWindow> watchedSurface; // our native QWindow, to hear before X destroys it

    std::vector<std::unique_ptr<ScanLayer>> layers; // null where setScans got a null scan
    std::vector<Eigen::AlignedBox3d> localBounds;    // per layer, in the cloud's frame (origin applied)
    Eigen::Vector3d viewOrigin = Eigen::Vector3d::Zero();
    view::TurntableCamera camera;

    ColourMode mode = ColourMode::Rgb;
    std::size_t lodBudget = kDefaultLodBudgetPoints;
    bool lodShown = false;
    float pointSizePx = kDefaultPointSizePx;
    QTimer settle;

    // Camera flight to a marker: from (focal, distance) to the target, eased over kFlightMs.
    QTimer flightTimer;
    QElapsedTimer flightClock;
    Eigen::Vector3d flightFrom = Eigen::Vector3d::Zero(), flightTo = Eigen::Vector3d::Zero();
    double flightFromDistance = 1.0, flightToDistance = 1.0;

    bool pickMode = false;
    Qt::MouseButton dragButton = Qt::NoButton;
    QPoint pressPos, lastPos;
    bool dragged = false;

    std::size_t totalPoints() const {
        std::size_t n = 0;
        for (const auto& l : layers)
            if (l) n += l->pointCount();
        return n;
    }

    void recolour() {
        std::vector<const Scan*> scans;
        std::vector<Eigen::Isometry3d> poses;
        for (const auto& l : layers) {
            scans.push_back(l ? &l->scan() : nullptr);
            poses.push_back(l ? l->displayedPose() : Eigen::Isometry3d::Identity());
        }
        auto colours = view::colourScene(scans, mode, poses);
        for (std::size_t i = 0; i < layers.size(); ++i)
            if (layers[i]) layers[i]->setColours(std::move(colours[i]));
    }

    void rebuildLod() {
        std::vector<std::size_t> sizes;
        for (const auto& l : layers) sizes.push_back(l ? l->pointCount() : 0);
        const bool needed = totalPoints() > lodBudget;
        const auto shares = view::splitBudget(sizes, lodBudget);
        for (std::size_t i = 0; i < layers.size(); ++i) {
            if (!layers[i]) continue;
            // The seed is the scan index so a scan keeps its subset across reloads.
            layers[i]->setLodIndices(needed ? view::stratifiedSubset(sizes[i], shares[i], i) : std::vector<std::uint32_t>{});
            layers[i]->showLod(lodShown);
        }
        if (!needed) lodShown = false;
    }

    void showLod(bool on) {
        lodShown = on && totalPoints() > lodBudget;
        for (const auto& l : layers)
            if (l) l->showLod(lodShown);
    }

    // World bounds of everything, in the view-local frame; conservative (pose applied to the
    // corners of each cloud's own box) so it never has to touch every point again.
    Eigen::AlignedBox3d viewLocalBounds() const {
        Eigen::AlignedBox3d box;
        for (std::size_t i = 0; i < layers.size(); ++i) {
            if (!layers[i] || localBounds[i].isEmpty()) continue;
            for (int c = 0; c < 8; ++c) {
                const auto corner = localBounds[i].corner(Eigen::AlignedBox3d::CornerType(c));
                box.extend(layers[i]->displayedPose() * corner - viewOrigin);
            }
        }
        if (markers && markers->visible())
            for (const auto& m : markers->markers()) box.extend(m.world - viewOrigin);
        return box;
    }

    void applyCamera() {
        vtkCamera* c = renderer->GetActiveCamera();
        const Eigen::Vector3d f = camera.focalPoint, p = camera.position(), up = camera.viewUp();
        c->SetFocalPoint(f.x(), f.y(), f.z());
        c->SetPosition(p.x(), p.y(), p.z());
        c->SetViewUp(up.x(), up.y(), up.z());
        c->SetViewAngle(camera.viewAngleDeg);
        // One clipping range for both layers (they share the camera), or markers outside the
        // clouds' bounds would be clipped away.
        double b[6], o[6];
        renderer->ComputeVisiblePropBounds(b);
        overlay->ComputeVisiblePropBounds(o);
        if (vtkMath::AreBoundsInitialized(o)) {
            if (!vtkMath::AreBoundsInitialized(b)) std::copy(o, o + 6, b);
            for (int k = 0; k < 3; ++k) {
                b[2 * k] = std::min(b[2 * k], o[2 * k]);
                b[2 * k + 1] = std::max(b[2 * k + 1], o[2 * k + 1]);
            }
        }
        if (vtkMath::AreBoundsInitialized(b)) renderer->ResetCameraClippingRange(b);
        else renderer->ResetCameraClippingRange();
    }

    view::PickCamera pickCamera(const QSize& physicalSize) const {
        view::PickCamera pc;
        pc.viewportWidthPx = std::max(1, physicalSize.width());
        pc.viewportHeightPx = std::max(1, physicalSize.height());
        const double aspect = double(pc.viewportWidthPx) / pc.viewportHeightPx;
        vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
        for (int r = 0; r < 4; ++r)
            for (int col = 0; col < 4; ++col) pc.ndcFromFrame(r, col) = m->GetElement(r, col);
        return pc;
    }
};

PointCloudView::PointCloudView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
    // VTK draws into this widget's own X window with OpenGL; Qt must neither paint nor clear it.
    setAttribute(Qt::WA_NativeWindow);
    setAttribute(Qt::WA_PaintOnScreen);
    setAttribute(Qt::WA_NoSystemBackground);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(64, 64);

    d_->renderer = vtkSmartPointer<vtkRenderer>::New();
    d_->renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    d_->overlay = vtkSmartPointer<vtkRenderer>::New();
    d_->overlay->SetLayer(1);
    d_->overlay->SetActiveCamera(d_->renderer->GetActiveCamera());
    d_->overlay->InteractiveOff();
    d_->markers = std::make_unique<MarkerLayer>(d_->overlay);
    d_->targets = std::make_unique<TargetLayer>(d_->overlay);
    d_->structure = std::make_unique<StructureLayer>(d_->renderer, d_->overlay);
    d_->window = vtkSmartPointer<vtkRenderWindow>::New();
    d_->window->SetNumberOfLayers(2);
    d_->window->AddRenderer(d_->renderer);
    d_->window->AddRenderer(d_->overlay);
    d_->window->SetMultiSamples(0); // points are single pixels wide; MSAA only costs fill rate here

    d_->settle.setSingleShot(true);
    d_->settle.setInterval(kSettleDelayMs);
    connect(&d_->settle, &QTimer::timeout, this, [this] {
        if (!d_->lodShown) return;
        d_->showLod(false);
        update();
    });
    d_->flightTimer.setInterval(16);
    connect(&d_->flightTimer, &QTimer::timeout, this, [this] {
        const double t = std::min(1.0, double(d_->flightClock.elapsed()) / kFlightMs);
        const double s = t * t * (3.0 - 2.0 * t); // smoothstep: starts and ends gently
        d_->camera.focalPoint = d_->flightFrom + s * (d_->flightTo - d_->flightFrom);
        d_->camera.distanceM = d_->flightFromDistance + s * (d_->flightToDistance - d_->flightFromDistance);
        d_->showLod(t < 1.0);
        if (t >= 1.0) {
            d_->flightTimer.stop();
            d_->camera.focalPoint = d_->flightTo;
            d_->camera.distanceM = d_->flightToDistance;
            emit flightFinished();
        }
        update();
    });
}

PointCloudView::~PointCloudView() {
    // Release the GL context while our X window still exists; after QWidget's destructor it is gone.
    d_->settle.stop();
    d_->flightTimer.stop();
    d_->layers.clear();
    d_->markers.reset();
    d_->targets.reset();
    d_->structure.reset();
    if (d_->boundWindowId) d_->window->Finalize();
}

void PointCloudView::setScans(std::vector<std::shared_ptr<const Scan>> scans) {
    const bool wasEmpty = d_->totalPoints() == 0;
    d_->layers.clear();
    d_->localBounds.clear();
    if (wasEmpty) {
        // The view origin sits on the data so every float VTK sees is small; any point will do.
        d_->viewOrigin = Eigen::Vector3d::Zero();
        for (const auto& s : scans) {
            if (s && !s->cloud.empty()) {
                d_->viewOrigin = s->worldFromScan * s->cloud.pointD(0);
                break;
            }
        }
    }
    for (auto& s : scans) {
        if (!s) {
            d_->layers.push_back(nullptr);
            d_->localBounds.emplace_back();
            continue;
        }
        d_->localBounds.push_back(view::robustBounds(s->cloud));
        auto layer = std::make_unique<ScanLayer>(s, d_->renderer, d_->pointSizePx);
        layer->setPose(s->worldFromScan, d_->viewOrigin);
        d_->layers.push_back(std::move(layer));
    }
    d_->recolour();
    d_->rebuildLod();
    if (wasEmpty) { // the origin moved
        d_->markers->setMarkers(d_->markers->markers(), d_->viewOrigin);
        d_->targets->setGlyphs(d_->targets->glyphs(), d_->viewOrigin);
        d_->structure->setScene(d_->structure->scene(), d_->viewOrigin);
    }
    if (wasEmpty && d_->totalPoints() > 0) fitAll();
    update();
}

void PointCloudView::setMarkers(std::vector<Marker> markers) {
    if (d_->totalPoints() == 0 && d_->markers->markers().empty() && !markers.empty())
        d_->viewOrigin = markers.front().world; // keep the floats small for markers alone too
    d_->markers->setMarkers(std::move(markers), d_->viewOrigin);
    update();
}

void PointCloudView::setTargetGlyphs(std::vector<TargetGlyph> glyphs) {
    d_->targets->setGlyphs(std::move(glyphs), d_->viewOrigin);
    update();
}

const std::vector<TargetGlyph>& PointCloudView::targetGlyphs() const { return d_->targets->glyphs(); }
void PointCloudView::setStructureScene(StructureScene scene) {
    if (d_->totalPoints() == 0 && d_->markers->markers().empty() && !scene.shapes.empty() && !scene.shapes[0].outline.empty())
        d_->viewOrigin = scene.shapes[0].outline[0];
    d_->structure->setScene(std::move(scene), d_->viewOrigin);
    update();
}

void PointCloudView::setHighlightedStructure(const QString& id) {
    d_->structure->setHighlighted(id);
    update();
}

const std::vector<Marker>& PointCloudView::markers() const { return d_->markers->markers(); }

void PointCloudView::setHighlightedMarker(std::optional<std::size_t> index) {
    d_->markers->setHighlighted(index);
    update();
}

std::optional<std::size_t> PointCloudView::highlightedMarker() const { return d_->markers->highlighted(); }

void PointCloudView::setMarkersVisible(bool on) {
    d_->markers->setVisible(on);
    update();
}

bool PointCloudView::markersVisible() const { return d_->markers->visible(); }

std::optional<std::size_t> PointCloudView::markerAt(QPoint widgetPixel, int radiusPx) const {
    if (!d_->markers->visible()) return std::nullopt;
    const QPointF cursor(widgetPixel.x() + 0.5, widgetPixel.y() + 0.5);
    std::optional<std::size_t> best;
    double bestPx = radiusPx;
    const auto& all = d_->markers->markers();
    for (std::size_t i = 0; i < all.size(); ++i) {
        const auto p = projectToWidget(all[i].world);
        if (!p) continue;
        const double dist = std::hypot(p->x() - cursor.x(), p->y() - cursor.y());
        if (dist <= bestPx) {
            bestPx = dist;
            best = i;
        }
    }
    return best;
}

void PointCloudView::flyToMarker(std::size_t index, bool animate) {
    const auto& all = d_->markers->markers();
    if (index >= all.size()) return;
    d_->flightFrom = d_->camera.focalPoint;
    d_->flightFromDistance = d_->camera.distanceM;
    d_->flightTo = all[index].world - d_->viewOrigin;
    d_->flightToDistance = std::min(d_->camera.distanceM, kFlyToDistanceM);
    if (!animate) {
        d_->flightTimer.stop();
        d_->camera.focalPoint = d_->flightTo;
        d_->camera.distanceM = d_->flightToDistance;
        update();
        emit flightFinished();
        return;
    }
    d_->flightClock.start();
    d_->flightTimer.start();
}

bool PointCloudView::isFlying() const { return d_->flightTimer.isActive(); }

Eigen::Vector3d PointCloudView::cameraFocalPoint() const { return d_->viewOrigin + d_->camera.focalPoint; }

double PointCloudView::cameraDistance() const { return d_->camera.distanceM; }

std::size_t PointCloudView::scanCount() const { return d_->layers.size(); }

void PointCloudView::setScanPose(std::size_t scanIndex, const Eigen::Isometry3d& worldFromScan) {
    if (scanIndex >= d_->layers.size() || !d_->layers[scanIndex]) return;
    d_->layers[scanIndex]->setPose(worldFromScan, d_->viewOrigin);
    if (d_->mode == ColourMode::Height) d_->recolour();
    update();
}

void PointCloudView::setScanVisible(std::size_t scanIndex, bool visible) {
    if (scanIndex >= d_->layers.size() || !d_->layers[scanIndex]) return;
    d_->layers[scanIndex]->setVisible(visible);
    update();
}

bool PointCloudView::isScanVisible(std::size_t scanIndex) const {
    return scanIndex < d_->layers.size() && d_->layers[scanIndex] && d_->layers[scanIndex]->visible();
}

void PointCloudView::setColourMode(ColourMode mode) {
    if (mode == d_->mode) return;
    d_->mode = mode;
    d_->recolour();
    update();
    emit colourModeChanged(mode);
}

ColourMode PointCloudView::colourMode() const { return d_->mode; }

void PointCloudView::fitAll() {
    d_->flightTimer.stop();
    d_->camera.fit(d_->viewLocalBounds(), double(std::max(1, width())) / std::max(1, height()));
    update();
}

void PointCloudView::viewTop() {
    d_->camera.azimuthDeg = view::TurntableCamera::kFrontAzimuthDeg;
    d_->camera.elevationDeg = 90.0;
    fitAll();
}

void PointCloudView::viewFront() {
    d_->camera.azimuthDeg = view::TurntableCamera::kFrontAzimuthDeg;
    d_->camera.elevationDeg = 0.0;
    fitAll();
}

void PointCloudView::viewSide() {
    d_->camera.azimuthDeg = view::TurntableCamera::kSideAzimuthDeg;
    d_->camera.elevationDeg = 0.0;
    fitAll();
}

void PointCloudView::setPickMode(bool on) {
    d_->pickMode = on;
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

bool PointCloudView::pickMode() const { return d_->pickMode; }

std::optional<PickResult> PointCloudView::pickAt(QPoint widgetPixel, int radiusPx) const {
    const double dpr = devicePixelRatioF();
    const QSize physical = size() * dpr;
    d_->applyCamera();
    std::vector<view::PickTarget> targets;
    std::vector<int> scanOfTarget;
    for (std::size_t i = 0; i < d_->layers.size(); ++i) {
        if (!d_->layers[i] || !d_->layers[i]->visible()) continue;
        targets.push_back({&d_->layers[i]->scan().cloud, d_->layers[i]->viewLocalFromCloud()});
        scanOfTarget.push_back(int(i));
    }
    const Eigen::Vector2d pixel((widgetPixel.x() + 0.5) * dpr, (widgetPixel.y() + 0.5) * dpr);
    const auto hit = view::pickFrontMost(targets, d_->pickCamera(physical), pixel, radiusPx * dpr);
    if (!hit) return std::nullopt;
    PickResult r;
    r.scanIndex = scanOfTarget[hit->target];
    r.pointIndex = hit->point;
    const ScanLayer& layer = *d_->layers[std::size_t(r.scanIndex)];
    r.world = layer.displayedPose() * layer.scan().cloud.pointD(hit->point);
    return r;
}

std::optional<QPointF> PointCloudView::projectToWidget(const Eigen::Vector3d& world) const {
    const double dpr = devicePixelRatioF();
    d_->applyCamera();
    const auto p = view::projectToScreen(d_->pickCamera(size() * dpr), world - d_->viewOrigin);
    if (!p) return std::nullopt;
    return QPointF(p->pixel.x() / dpr, p->pixel.y() / dpr);
}

std::size_t PointCloudView::pointCount() const { return d_->totalPoints(); }

std::size_t PointCloudView::drawnPointCount() const {
    std::size_t n = 0;
    for (const auto& l : d_->layers)
        if (l) n += l->drawnPointCount();
    return n;
}

void PointCloudView::setLodBudget(std::size_t points) {
    d_->lodBudget = std::max<std::size_t>(points, 1);
    d_->rebuildLod();
    update();
}

std::size_t PointCloudView::lodBudget() const { return d_->lodBudget; }
bool PointCloudView::isShowingLod() const { return d_->lodShown; }

void PointCloudView::setPointSize(float pointSizePx) {
    d_->pointSizePx = std::clamp(pointSizePx, 1.0f, 10.0f);
    for (const auto& l : d_->layers)
        if (l) l->setPointSize(d_->pointSizePx);
    update();
}

float PointCloudView::pointSize() const { return d_->pointSizePx; }

void PointCloudView::renderNow() {
    if (!isVisible() || width() <= 0 || height() <= 0) return;
    const WId id = winId();
    if (id != d_->boundWindowId) {
        if (d_->boundWindowId) d_->window->Finalize();
#if QT_CONFIG(xcb)
        // VTK must talk to the X server Qt created the window on; left alone it opens its own
        // connection only at the first Render, and SetSize before that dereferences a null display.
        if (auto* x11 = qGuiApp->nativeInterface<QNativeInterface::QX11Application>())
            d_->window->SetDisplayId(x11->display());
#endif
        d_->window->SetWindowId(reinterpret_cast<void*>(id));
        d_->boundWindowId = id;
    }
    const QSize physical = size() * devicePixelRatioF();
    d_->window->SetSize(physical.width(), physical.height());
    d_->applyCamera();
    d_->window->Render();
    d_->window->WaitForCompletion();
}

bool PointCloudView::event(QEvent* e) {
    switch (e->type()) {
    case QEvent::WinIdChange:
        // Reparenting (e.g. a dock floating) gives us a new X window; re-bind on the next frame.
        if (QWindow* surface = windowHandle(); surface && surface != d_->watchedSurface) {
            if (d_->watchedSurface) d_->watchedSurface->removeEventFilter(this);
            d_->watchedSurface = surface;
            surface->installEventFilter(this);
        }
        update();
        break;
    case QEvent::Show:
        if (QWindow* surface = windowHandle(); surface && surface != d_->watchedSurface) {
            d_->watchedSurface = surface;
            surface->installEventFilter(this);
        }
        break;
    default: break;
    }
    return QWidget::event(e);
}

bool PointCloudView::eventFilter(QObject* watched, QEvent* e) {
    if (watched == d_->watchedSurface && e->type() == QEvent::PlatformSurface &&
        static_cast<QPlatformSurfaceEvent*>(e)->surfaceEventType() == QPlatformSurfaceEvent::SurfaceAboutToBeDestroyed &&
        d_->boundWindowId) {
        // GL must let go of the drawable before X destroys it, or the next MakeCurrent is an X error.
        d_->window->Finalize();
        d_->boundWindowId = 0;
    }
    return QWidget::eventFilter(watched, e);
}

void PointCloudView::paintEvent(QPaintEvent*) { renderNow(); }

void PointCloudView::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    update();
}

void PointCloudView::mousePressEvent(QMouseEvent* e) {
    d_->flightTimer.stop(); // the user takes the camera over
    d_->dragButton = e->button();
    d_->pressPos = d_->lastPos = e->position().toPoint();
    d_->dragged = false;
    e->accept();
}

void PointCloudView::mouseMoveEvent(QMouseEvent* e) {
    if (d_->dragButton == Qt::NoButton) return;
    const QPoint pos = e->position().toPoint();
    if ((pos - d_->pressPos).manhattanLength() > kClickSlopPx) d_->dragged = true;
    const QPoint delta = pos - d_->lastPos;
    d_->lastPos = pos;
    if (!d_->dragged || delta.isNull()) return;
    if (d_->dragButton == Qt::LeftButton)
        d_->camera.orbit(-delta.x() * kOrbitDegPerPx, delta.y() * kOrbitDegPerPx);
    else
        d_->camera.pan({double(delta.x()), double(delta.y())}, height());
    d_->showLod(true);
    d_->settle.start();
    update();
}

void PointCloudView::mouseReleaseEvent(QMouseEvent* e) {
    const bool click = e->button() == Qt::LeftButton && d_->dragButton == Qt::LeftButton && !d_->dragged;
    d_->dragButton = Qt::NoButton;
    if (!click) return;
    if (const auto marker = markerAt(e->position().toPoint())) {
        emit markerPicked(d_->markers->markers()[*marker].id);
        return;
    }
    if (d_->pickMode) {
        if (const auto hit = pickAt(e->position().toPoint())) emit pointPicked(*hit);
    }
}

void PointCloudView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps == 0.0) return;
    d_->flightTimer.stop();
    const QPointF p = e->position();
    const Eigen::Vector3d anchor = d_->camera.focalPlanePoint({p.x(), p.y()}, width(), height());
    d_->camera.zoomTowards(std::pow(kZoomPerWheelStep, steps), anchor);
    d_->showLod(true);
    d_->settle.start();
    update();
    e->accept();
}

void PointCloudView::keyPressEvent(QKeyEvent* e) {
    switch (e->key()) {
    case Qt::Key_F: fitAll(); break;
    case Qt::Key_7:
    case Qt::Key_T: viewTop(); break;
    case Qt::Key_1: viewFront(); break;
    case Qt::Key_3: viewSide(); break;
    case Qt::Key_Plus: setPointSize(d_->pointSizePx + 1.0f); break;
    case Qt::Key_Minus: setPointSize(d_->pointSizePx - 1.0f); break;
    default: QWidget::keyPressEvent(e); return;
    }
    e->accept();
}

} // namespace scantag::widgets
