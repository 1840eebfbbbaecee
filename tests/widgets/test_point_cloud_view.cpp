// The 3D view as a user sees it: renders a known scene under Xvfb and checks the screenshot's
// pixels, picks by clicking, and switches level of detail while the camera moves.
#include "widgets/view/PointCloudView.h"

#include "ViewTestScene.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QScreen>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace scantag;
using namespace scantag::test;
using scantag::widgets::ColourMode;
using scantag::widgets::PickResult;
using scantag::widgets::PointCloudView;

namespace {

class ViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        view = std::make_unique<PointCloudView>();
        view->resize(800, 600);
        view->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    }
    void TearDown() override { view.reset(); }

    void loadScene(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
        origin_ = origin;
        view->setScans({makeFloor(origin), makeWall(origin)});
    }

    QImage shot(const char* name) {
        view->renderNow();
        QImage img = view->screen()->grabWindow(view->winId()).toImage().convertToFormat(QImage::Format_RGB32);
        img.save(QString::fromStdString((std::filesystem::path(SCANTAG_TEST_TMP) / name).string()));
        return img;
    }

    QPoint at(double x, double y, double z) const {
        const auto p = view->projectToWidget(origin_ + Eigen::Vector3d(x, y, z));
        EXPECT_TRUE(p) << "point " << x << " " << y << " " << z << " is off camera";
        // The pixel containing the projection (the view reads a QPoint as that pixel's centre).
        return p ? QPoint(int(std::floor(p->x())), int(std::floor(p->y()))) : QPoint(-1000, -1000);
    }

    // How far a pick may land from the point whose pixel was clicked: the cursor is up to half a
    // pixel off per axis, and the nearest point to it up to half a grid cell off per axis.
    double pickToleranceM() const {
        const auto a = view->projectToWidget(origin_), b = view->projectToWidget(origin_ + Eigen::Vector3d(1, 0, 0));
        const double metresPerPx = (a && b) ? 1.0 / std::abs(b->x() - a->x()) : 1.0;
        return std::sqrt(2.0) * 0.5 * (metresPerPx + kSpacingM) + 1e-4;
    }

    void sendMouse(QEvent::Type type, QPoint pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
        QMouseEvent e(type, QPointF(pos), view->mapToGlobal(QPointF(pos)), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(view.get(), &e);
    }

    std::unique_ptr<PointCloudView> view;
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
};

constexpr double kMostly = 0.85; // share of a 5x5 patch that must match (point gaps, edges)

} // namespace

TEST_F(ViewTest, TopAndFrontViewsShowTheSceneInRgb) {
    loadScene();
    EXPECT_EQ(view->pointCount(), 400u * 400u + 400u * 200u);
    EXPECT_EQ(view->colourMode(), ColourMode::Rgb);

    view->viewTop();
    QImage img = shot("view_top_rgb.png");
    EXPECT_GE(fractionMatching(img, at(-0.5, 0, 0), 2, isRed), kMostly);
    EXPECT_GE(fractionMatching(img, at(-0.9, -0.9, 0), 2, isRed), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.5, 0, 0), 2, isBlue), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.9, -0.9, 0), 2, isBlue), kMostly);
    // Top view: x to the right, y up on screen.
    EXPECT_LT(at(-0.5, 0, 0).x(), at(0.5, 0, 0).x());
    EXPECT_GT(at(0, -0.5, 0).y(), at(0, 0.5, 0).y());
    EXPECT_GE(fractionMatching(img, at(-1.3, 0, 0), 2, isBackground), 1.0);
    EXPECT_GE(fractionMatching(img, at(0, -1.3, 0), 2, isBackground), 1.0);
    EXPECT_GE(fractionMatching(img, {4, 4}, 2, isBackground), 1.0);

    view->viewFront();
    img = shot("view_front_rgb.png");
    EXPECT_GE(fractionMatching(img, at(0, 1, 0.5), 2, isGreen), kMostly);
    EXPECT_GE(fractionMatching(img, at(-0.8, 1, 0.8), 2, isGreen), kMostly);
    EXPECT_GE(fractionMatching(img, at(0, 1, 1.3), 2, isBackground), 1.0);
    EXPECT_GE(fractionMatching(img, at(-1.4, 1, 0.5), 2, isBackground), 1.0);
}

TEST_F(ViewTest, HeightAndScanModesRecolour) {
    loadScene();
    QSignalSpy modeSpy(view.get(), &PointCloudView::colourModeChanged);

    view->setColourMode(ColourMode::Height);
    ASSERT_EQ(modeSpy.count(), 1);
    EXPECT_EQ(modeSpy.at(0).at(0).value<ColourMode>(), ColourMode::Height);
    view->viewTop();
    QImage img = shot("view_top_height.png");
    // The floor is the lowest thing in the scene: both halves now show the ramp's low end (blue).
    const auto low = [](QRgb c) { return isNear(c, 0, 0, 255, 20); };
    EXPECT_GE(fractionMatching(img, at(-0.5, 0, 0), 2, low), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.5, 0, 0), 2, low), kMostly);

    view->viewFront();
    img = shot("view_front_height.png");
    const auto high = [](QRgb c) { return qRed(c) > 200 && qGreen(c) < 110 && qBlue(c) < 40; };
    const auto lowish = [](QRgb c) { return qBlue(c) > 200 && qRed(c) < 40 && qGreen(c) > 60 && qGreen(c) < 160; };
    EXPECT_GE(fractionMatching(img, at(0, 1, 0.92), 2, high), kMostly);
    EXPECT_GE(fractionMatching(img, at(0, 1, 0.1), 2, lowish), kMostly);

    view->setColourMode(ColourMode::Height); // unchanged: no signal
    EXPECT_EQ(modeSpy.count(), 1);

    view->setColourMode(ColourMode::Scan);
    EXPECT_EQ(modeSpy.count(), 2);
    img = shot("view_front_scan.png");
    const Rgb8 wall = view::scanPaletteColour(1);
    EXPECT_GE(fractionMatching(img, at(0, 1, 0.5), 2, [&](QRgb c) { return isNear(c, wall[0], wall[1], wall[2]); }), kMostly);
    view->viewTop();
    img = shot("view_top_scan.png");
    const Rgb8 floor = view::scanPaletteColour(0);
    const auto isFloor = [&](QRgb c) { return isNear(c, floor[0], floor[1], floor[2]); };
    EXPECT_GE(fractionMatching(img, at(-0.5, 0, 0), 2, isFloor), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.5, 0, 0), 2, isFloor), kMostly);

    // Intensity: the floor's intensity rises with y, so the far edge is brighter than the near one.
    view->setColourMode(ColourMode::Intensity);
    img = shot("view_top_intensity.png");
    const QRgb nearEdge = img.pixel(at(-0.5, -0.9, 0)), farEdge = img.pixel(at(-0.5, 0.9, 0));
    EXPECT_EQ(qRed(nearEdge), qBlue(nearEdge)); // grey
    EXPECT_LT(qGray(nearEdge) + 150, qGray(farEdge));
}

TEST_F(ViewTest, ClickPicksThePointUnderTheCursor) {
    loadScene();
    view->viewTop();
    view->renderNow();
    QSignalSpy picks(view.get(), &PointCloudView::pointPicked);

    // A grid point of the floor (i = 100, j = 260).
    const Eigen::Vector3d target(-1.0 + 100.5 * kSpacingM, -1.0 + 260.5 * kSpacingM, 0.0);
    const QPoint pixel = at(target.x(), target.y(), target.z());

    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, pixel);
    EXPECT_EQ(picks.count(), 0) << "pick mode is off";

    view->setPickMode(true);
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, pixel);
    ASSERT_EQ(picks.count(), 1);
    const auto hit = picks.takeFirst().at(0).value<PickResult>();
    EXPECT_EQ(hit.scanIndex, 0);
    EXPECT_LT((hit.world - target).norm(), pickToleranceM()) << hit.world.transpose();
    // The reported index and world point agree.
    const auto again = view->pickAt(pixel);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->pointIndex, hit.pointIndex);

    // Background: nothing.
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, at(-1.4, 0, 0));
    EXPECT_EQ(picks.count(), 0);
    EXPECT_FALSE(view->pickAt({4, 4}));

    // A drag is camera motion, not a pick.
    sendMouse(QEvent::MouseButtonPress, pixel, Qt::LeftButton, Qt::LeftButton);
    sendMouse(QEvent::MouseMove, pixel + QPoint(30, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(QEvent::MouseButtonRelease, pixel + QPoint(30, 0), Qt::LeftButton, Qt::NoButton);
    EXPECT_EQ(picks.count(), 0);
}

TEST_F(ViewTest, FrontViewPicksTheWallNotTheFloorBehindIt) {
    loadScene();
    view->viewFront();
    view->renderNow();
    const Eigen::Vector3d target(-0.3025, 1.0, 0.4025);
    const auto hit = view->pickAt(at(target.x(), target.y(), target.z()));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->scanIndex, 1);
    EXPECT_LT((hit->world - target).norm(), pickToleranceM()) << hit->world.transpose();
}

TEST_F(ViewTest, GeoreferencedScansRenderAndPickInWorldCoordinates) {
    // UTM-like coordinates: floats alone could not resolve 5 mm at 4e6 m.
    loadScene({512345.25, 4123456.5, 312.0});
    view->viewTop();
    const QImage img = shot("view_top_georef.png");
    EXPECT_GE(fractionMatching(img, at(-0.5, 0, 0), 2, isRed), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.5, 0, 0), 2, isBlue), kMostly);
    const Eigen::Vector3d target = origin_ + Eigen::Vector3d(0.5025, -0.2025, 0);
    const auto hit = view->pickAt(at(0.5025, -0.2025, 0));
    ASSERT_TRUE(hit);
    EXPECT_LT((hit->world - target).norm(), pickToleranceM()) << (hit->world - target).transpose();
}

TEST_F(ViewTest, LevelOfDetailWhileTheCameraMovesThenFull) {
    view->setLodBudget(50'000);
    view->setScans({makeGridCloud(300'000)});
    view->renderNow();
    EXPECT_EQ(view->pointCount(), 300'000u);
    EXPECT_EQ(view->drawnPointCount(), 300'000u);
    EXPECT_FALSE(view->isShowingLod());

    const QPoint c(400, 300);
    sendMouse(QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
    for (int k = 1; k <= 5; ++k) sendMouse(QEvent::MouseMove, c + QPoint(10 * k, 3 * k), Qt::NoButton, Qt::LeftButton);
    EXPECT_TRUE(view->isShowingLod());
    EXPECT_EQ(view->drawnPointCount(), 50'000u);
    view->renderNow();
    const QImage during = shot("view_lod_during_drag.png");
    EXPECT_FALSE(during.isNull());
    sendMouse(QEvent::MouseButtonRelease, c + QPoint(50, 15), Qt::LeftButton, Qt::NoButton);

    EXPECT_TRUE(QTest::qWaitFor([&] { return view->drawnPointCount() == view->pointCount(); },
                                PointCloudView::kSettleDelayMs + 2000));
    EXPECT_FALSE(view->isShowingLod());

    // The wheel counts as camera motion too.
    QWheelEvent wheel(QPointF(c), view->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(view.get(), &wheel);
    EXPECT_EQ(view->drawnPointCount(), 50'000u);
    EXPECT_TRUE(QTest::qWaitFor([&] { return !view->isShowingLod(); }, PointCloudView::kSettleDelayMs + 2000));
}

TEST_F(ViewTest, SmallScenesNeverDropPoints) {
    view->setScans({makeGridCloud(10'000)});
    const QPoint c(400, 300);
    sendMouse(QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
    sendMouse(QEvent::MouseMove, c + QPoint(40, 0), Qt::NoButton, Qt::LeftButton);
    EXPECT_EQ(view->drawnPointCount(), 10'000u);
    sendMouse(QEvent::MouseButtonRelease, c + QPoint(40, 0), Qt::LeftButton, Qt::NoButton);
}

TEST_F(ViewTest, ReloadKeepsTheCameraAndEmptyStartsFresh) {
    loadScene();
    view->viewTop();
    view->renderNow();
    const QPoint before = at(0.5, 0, 0);
    view->setScans({makeFloor()}); // same data again: camera untouched
    EXPECT_EQ(at(0.5, 0, 0), before);
    view->setScans({});
    EXPECT_EQ(view->pointCount(), 0u);
    view->renderNow(); // an empty scene renders without complaint
    loadScene();
    view->viewTop();
    EXPECT_EQ(at(0.5, 0, 0), before);
}

TEST_F(ViewTest, SurvivesANewNativeWindowWhenReparented) {
    loadScene();
    view->viewTop();
    view->renderNow();
    // A dock floating out re-parents the view, which gives it a new X window.
    QWidget host;
    host.resize(800, 600);
    view->setParent(&host);
    view->move(0, 0);
    view->show();
    host.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&host));
    QApplication::processEvents();
    const QImage img = shot("view_top_reparented.png");
    EXPECT_GE(fractionMatching(img, at(-0.5, 0, 0), 2, isRed), kMostly);
    EXPECT_GE(fractionMatching(img, at(0.5, 0, 0), 2, isBlue), kMostly);
    view->setParent(nullptr); // the fixture owns and deletes it
}

TEST_F(ViewTest, ScanPoseMovesTheDrawing) {
    loadScene();
    view->viewTop();
    view->renderNow();
    // Shift the floor 0.6 m to +x: what was blue at x = 0.5 is now red (the red half spans -0.4..0.6).
    view->setScanPose(0, Eigen::Isometry3d(Eigen::Translation3d(0.6, 0, 0)));
    const QImage img = shot("view_top_pose.png");
    EXPECT_GE(fractionMatching(img, at(0.3, 0, 0), 2, isRed), kMostly);
    EXPECT_GE(fractionMatching(img, at(1.3, 0, 0), 2, isBlue), kMostly);
    const auto hit = view->pickAt(at(1.3, 0.0025, 0));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.x(), 1.3, pickToleranceM());
}

TEST_F(ViewTest, HiddenScansAreNeitherDrawnNorPicked) {
    loadScene();
    view->viewFront();
    const Eigen::Vector3d onWall(-0.3025, 1.0, 0.4025);
    const QPoint pixel = at(onWall.x(), onWall.y(), onWall.z());
    QImage before = shot("hidden_before.png");
    EXPECT_GT(fractionMatching(before, pixel, 2, isGreen), kMostly);
    view->setScanVisible(1, false); // the wall
    EXPECT_FALSE(view->isScanVisible(1));
    EXPECT_TRUE(view->isScanVisible(0));
    EXPECT_LT(view->drawnPointCount(), view->pointCount());
    QImage after = shot("hidden_after.png");
    EXPECT_LT(fractionMatching(after, pixel, 2, isGreen), 0.05);
    const auto hit = view->pickAt(pixel);
    EXPECT_TRUE(!hit || hit->scanIndex == 0); // the wall cannot be picked; at most the floor behind
    view->setScanVisible(1, true);
    EXPECT_EQ(view->drawnPointCount(), view->pointCount());
    view->setScanVisible(7, false); // out of range: ignored
}
