#pragma once
// PointCloudView: the 3D view of the project's scans, drawn with VTK inside a native child window
// (our own bridge: Debian's VTK Qt module is built for Qt5, see docs/architecture.md, "Qt6 and VTK").
//
// Contract:
// - GUI thread only. The view shares the scans it is given (read-only) and keeps them alive.
// - Coordinates: world metres, z up. Internally everything is drawn relative to a "view origin"
//   chosen in double at the first load, so georeferenced scans (10^6 m) render without float jitter.
// - Level of detail: when the scene has more points than the LOD budget, a stratified subset of
//   about `budget` points is drawn while the camera moves; 200 ms after the last camera change the
//   full cloud is drawn again.
//
// Mouse and keys (turntable camera, z stays up):
//   left drag         orbit about the focal point (horizontal: about world z, vertical: tilt)
//   right/middle drag pan
//   wheel             zoom towards the point under the cursor
//   left click        in pick mode: pick the front-most point within 6 px, emits pointPicked
//   F                 fit all          7 or T   top view (x right, y up)
//   1                 front view (looking along +y)   3   side view (looking along -x)
//   + / -             larger / smaller points
//   left click on a marker   emits markerPicked (in any mode; markers win over points)
//
// Markers (setMarkers): labelled points drawn over the clouds (never hidden by them), e.g. RFID
// inventory items; one may be highlighted, and flyToMarker moves the camera to one.
//
// Structure (setStructureScene): the room's floor, ceiling and walls as translucent patches and
// its openings as coloured frames (StructureLayer); one element may be highlighted.
#include "core/geometry/Scan.h"
#include "core/view/Colouring.h"
#include "widgets/view/Marker.h"
#include "widgets/view/PickResult.h"
#include "widgets/view/TargetGlyph.h"
#include "widgets/view/StructureScene.h"

#include <QWidget>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace scantag::widgets {

using ColourMode = scantag::view::ColourMode;

class PointCloudView : public QWidget {
    Q_OBJECT
public:
    static constexpr std::size_t kDefaultLodBudgetPoints = 1'500'000;
    static constexpr int kSettleDelayMs = 200;

    explicit PointCloudView(QWidget* parent = nullptr);
    ~PointCloudView() override;

    // Replaces all scans (null entries are ignored but keep their index). Keeps the camera, except
    // when the view was empty before: then it picks a new view origin and fits all.
    void setScans(std::vector<std::shared_ptr<const scantag::Scan>> scans);
    std::size_t scanCount() const;
    // Overrides the pose one scan is drawn (and picked) with, e.g. while the user aligns it; cheap,
    // no data is re-uploaded except in Height mode (colours depend on world z). Out of range: ignored.
    void setScanPose(std::size_t scanIndex, const Eigen::Isometry3d& worldFromScan);
    // Hides or shows one scan; a hidden scan is neither drawn nor picked. Reset by setScans().
    void setScanVisible(std::size_t scanIndex, bool visible);
    bool isScanVisible(std::size_t scanIndex) const;

    void setColourMode(ColourMode mode); // emits colourModeChanged when it changes
    ColourMode colourMode() const;

    void fitAll();
    void viewTop();
    void viewFront();
    void viewSide();

    // When on, a left click without drag (< 4 px of movement) picks and emits pointPicked.
    void setPickMode(bool on);
    bool pickMode() const;
    // Front-most point whose projection lies within radiusPx of widgetPixel (widget coordinates,
    // logical pixels), searched over all points at full resolution. Empty on background.
    std::optional<PickResult> pickAt(QPoint widgetPixel, int radiusPx = 6) const;
    // Where a world point appears in widget coordinates (logical pixels); empty if off-camera.
    std::optional<QPointF> projectToWidget(const Eigen::Vector3d& world) const;

    // Replaces all markers; the highlight is kept when its index still exists.
    void setMarkers(std::vector<Marker> markers);
    const std::vector<Marker>& markers() const;
    // Index into markers(), or none.
    void setHighlightedMarker(std::optional<std::size_t> index);
    std::optional<std::size_t> highlightedMarker() const;
    // Registration targets and proposals (TargetLayer), drawn over the clouds like the markers.
    void setTargetGlyphs(std::vector<TargetGlyph> glyphs);
    const std::vector<TargetGlyph>& targetGlyphs() const;
    void setMarkersVisible(bool on);
    bool markersVisible() const;
    // Nearest visible marker whose centre projects within radiusPx of widgetPixel (logical pixels).
    std::optional<std::size_t> markerAt(QPoint widgetPixel, int radiusPx = 10) const;
    // Moves the focal point onto the marker (closing in to at most kFlyToDistanceM, keeping the
    // viewing direction), over kFlightMs when animate is true, at once otherwise. Emits
    // flightFinished when the camera has arrived. Out of range: ignored.
    static constexpr double kFlyToDistanceM = 4.0;
    static constexpr int kFlightMs = 450;
    void flyToMarker(std::size_t index, bool animate = true);
    bool isFlying() const;
    // What the camera looks at and orbits, in world metres.
    Eigen::Vector3d cameraFocalPoint() const;
    double cameraDistance() const;

    // The room structure (translucent patches, opening frames; StructureLayer) and the element to
    // highlight (empty: none).
    void setStructureScene(StructureScene scene);
    void setHighlightedStructure(const QString& id);

    std::size_t pointCount() const;
    std::size_t drawnPointCount() const; // < pointCount() while the LOD subset is shown
    void setLodBudget(std::size_t points); // points drawn while the camera moves
    std::size_t lodBudget() const;
    bool isShowingLod() const;

    void setPointSize(float pointSizePx); // 1..10 px, default 2
    float pointSize() const;

    // Renders a frame now (normally paint events do) and returns once it is on screen. For
    // screenshots and frame-time measurements.
    void renderNow();

    QPaintEngine* paintEngine() const override { return nullptr; }

signals:
    void pointPicked(scantag::widgets::PickResult result);
    void colourModeChanged(scantag::widgets::ColourMode mode);
    void markerPicked(QString id);
    void flightFinished();

protected:
    bool event(QEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;
    void paintEvent(QPaintEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace scantag::widgets
