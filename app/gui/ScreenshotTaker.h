#pragma once
// ScreenshotTaker: for `--screenshot PATH`. Once the task runner is idle (loading done) it waits
// `settleMs` so the view has rendered, grabs the window from the screen (a widget grab would miss
// the native VTK window's pixels), saves it to PATH and quits the application with 0, or 1 if the
// image could not be written. Event-driven: no polling loop.
#include <QObject>
#include <QString>

#include <functional>

class QWidget;

namespace scantag::widgets {
class TaskRunner;
}

namespace scantag::app {

class ScreenshotTaker : public QObject {
    Q_OBJECT
public:
    // `renderFrame` (may be empty) is called just before the grab, so the 3D view has drawn its
    // final frame even if no paint event arrived during the settle time.
    ScreenshotTaker(QWidget* window, scantag::widgets::TaskRunner* runner, QString path, int settleMs,
                    std::function<void()> renderFrame = {}, QObject* parent = nullptr);

    // Call after the window is shown and loading has been queued.
    void arm();

private:
    void grabAndQuit();

    QWidget* window_;
    scantag::widgets::TaskRunner* runner_;
    QString path_;
    int settleMs_;
    std::function<void()> renderFrame_;
    bool armed_ = false;
};

} // namespace scantag::app
