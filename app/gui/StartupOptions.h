#pragma once
// The GUI's command line: `scantag [--screenshot PATH] [--settle-ms N] [FILE|DIR|model.json]...`.
// parseStartupOptions never exits the process; help and version requests are returned as flags
// and bad options as an error text naming the option, so main() decides what to print.
#include <QString>
#include <QStringList>

namespace scantag::app {

struct StartupOptions {
    QStringList inputs;      // scan files, project folders or model.json files, in order
    QString screenshotPath;  // non-empty: save a grab of the main window after loading, then quit
    int settleMs = 500;      // wait after loading (and before the grab) so the first render lands
    bool showHelp = false;
    bool showVersion = false;
    QString error;           // non-empty: the command line was not understood
    QString helpText;
};

StartupOptions parseStartupOptions(const QStringList& arguments);

} // namespace scantag::app
