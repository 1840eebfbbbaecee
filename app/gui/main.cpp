// scantag: the desktop application. Parses the command line, shows the main window, queues the
// inputs for loading and, with --screenshot, saves a grab once loading has settled.
#include "app/gui/MainWindow.h"
#include "app/gui/ScreenshotTaker.h"
#include "app/gui/StartupOptions.h"
#include "widgets/view/PointCloudView.h"

#include <QApplication>
#include <QIcon>

#include <cstdio>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("ScanTag"));
    QApplication::setApplicationName(QStringLiteral("ScanTag Studio"));
    QApplication::setApplicationDisplayName(QStringLiteral("ScanTag Studio"));
    QApplication::setApplicationVersion(QStringLiteral(SCANTAG_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("scantag"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/scantag/icons/scantag.svg")));

    const scantag::app::StartupOptions options = scantag::app::parseStartupOptions(QApplication::arguments());
    if (!options.error.isEmpty()) {
        std::fprintf(stderr, "scantag: %s\n\n%s", qPrintable(options.error), qPrintable(options.helpText));
        return 2;
    }
    if (options.showHelp) {
        std::fputs(qPrintable(options.helpText), stdout);
        return 0;
    }
    if (options.showVersion) {
        std::printf("scantag %s\n", SCANTAG_VERSION);
        return 0;
    }

    scantag::app::MainWindow window;
    window.show();
    window.openPaths(options.inputs);

    scantag::app::ScreenshotTaker screenshot(&window, window.taskRunner(), options.screenshotPath, options.settleMs,
                                             [&window] { window.view()->renderNow(); });
    if (!options.screenshotPath.isEmpty()) screenshot.arm();
    return QApplication::exec();
}
