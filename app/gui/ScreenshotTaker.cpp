#include "app/gui/ScreenshotTaker.h"

#include "widgets/tasks/TaskRunner.h"

#include <QCoreApplication>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <QWidget>

#include <cstdio>

namespace scantag::app {

ScreenshotTaker::ScreenshotTaker(QWidget* window, widgets::TaskRunner* runner, QString path, int settleMs,
                                 std::function<void()> renderFrame, QObject* parent)
    : QObject(parent), window_(window), runner_(runner), path_(std::move(path)), settleMs_(settleMs),
      renderFrame_(std::move(renderFrame)) {}

void ScreenshotTaker::arm() {
    if (armed_) return;
    armed_ = true;
    auto settleThenGrab = [this] { QTimer::singleShot(settleMs_, this, &ScreenshotTaker::grabAndQuit); };
    if (runner_->isBusy())
        connect(runner_, &widgets::TaskRunner::idle, this, settleThenGrab, Qt::SingleShotConnection);
    else
        settleThenGrab();
}

void ScreenshotTaker::grabAndQuit() {
    if (renderFrame_) renderFrame_();
    QScreen* screen = window_->screen();
    const QPixmap shot = screen ? screen->grabWindow(window_->winId()) : QPixmap();
    const bool saved = !shot.isNull() && shot.save(path_);
    if (saved)
        std::fprintf(stderr, "scantag: screenshot %dx%d saved to %s\n", shot.width(), shot.height(), qPrintable(path_));
    else
        std::fprintf(stderr, "scantag: could not save the screenshot to %s\n", qPrintable(path_));
    QCoreApplication::exit(saved ? 0 : 1);
}

} // namespace scantag::app
