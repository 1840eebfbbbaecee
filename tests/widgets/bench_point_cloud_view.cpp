// Frame and pick times of the 3D view for a large synthetic scene. Not a test: prints numbers.
//   xvfb-run -a -s "-screen 0 1920x1080x24" bench_point_cloud_view [millions of points, default 20]
#include "widgets/view/PointCloudView.h"

#include "ViewTestScene.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

double rssGiB(const char* field) {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::string(field).size())) / (1024.0 * 1024.0);
    return 0.0;
}

template <typename F>
double msOf(F&& f) {
    QElapsedTimer t;
    t.start();
    f();
    return double(t.nsecsElapsed()) / 1e6;
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const double millions = argc > 1 ? std::stod(argv[1]) : 20.0;
    const auto n = std::size_t(millions * 1e6);

    scantag::widgets::PointCloudView view;
    view.resize(1280, 800);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) return 1;

    std::shared_ptr<const scantag::Scan> scan;
    std::printf("generate %zu points: %.0f ms\n", n, msOf([&] { scan = scantag::test::makeGridCloud(n); }));
    std::printf("RSS after generating: %.2f GiB\n", rssGiB("VmRSS:"));
    std::printf("setScans (colours, LOD subset, actors): %.0f ms\n", msOf([&] { view.setScans({scan}); }));
    std::printf("first frame (uploads to GL): %.0f ms\n", msOf([&] { view.renderNow(); }));
    std::printf("RSS after first frame: %.2f GiB (peak %.2f GiB)\n", rssGiB("VmRSS:"), rssGiB("VmHWM:"));

    const int frames = 10;
    double full = msOf([&] { for (int i = 0; i < frames; ++i) view.renderNow(); }) / frames;
    std::printf("full frame (%zu points drawn): %.1f ms\n", view.drawnPointCount(), full);

    // Start a drag so the view switches to its LOD subset, then time frames while "moving".
    const QPoint c(640, 400);
    QMouseEvent press(QEvent::MouseButtonPress, QPointF(c), view.mapToGlobal(QPointF(c)), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &press);
    int step = 0;
    auto move = [&] {
        ++step;
        const QPointF p(c.x() + 5 + step, c.y());
        QMouseEvent e(QEvent::MouseMove, p, view.mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&view, &e);
    };
    move();
    std::printf("first LOD frame (uploads the subset): %.0f ms\n", msOf([&] { view.renderNow(); }));
    const double lod = msOf([&] { for (int i = 0; i < frames; ++i) { move(); view.renderNow(); } }) / frames;
    std::printf("LOD frame while orbiting (%zu points drawn): %.1f ms\n", view.drawnPointCount(), lod);
    QMouseEvent release(QEvent::MouseButtonRelease, QPointF(c), view.mapToGlobal(QPointF(c)), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &release);
    QTest::qWait(scantag::widgets::PointCloudView::kSettleDelayMs + 100);
    std::printf("back to full after settling: %zu points drawn\n", view.drawnPointCount());

    std::optional<scantag::widgets::PickResult> hit;
    view.pickAt(c); // warm-up: first touch of the threads
    const double pick = msOf([&] { for (int i = 0; i < 5; ++i) hit = view.pickAt(c); }) / 5;
    std::printf("pick over %zu points: %.1f ms (%s)\n", view.pointCount(), pick, hit ? "hit" : "no hit");

    view.setColourMode(scantag::widgets::ColourMode::Height);
    std::printf("recolour to Height + frame: %.0f ms\n", msOf([&] { view.setColourMode(scantag::widgets::ColourMode::Intensity); view.renderNow(); }));
    std::printf("peak RSS: %.2f GiB\n", rssGiB("VmHWM:"));
    return 0;
}
