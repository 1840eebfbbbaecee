#include "app/gui/StartupOptions.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace scantag::app {

StartupOptions parseStartupOptions(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "scantag", "ScanTag Studio: view indoor laser scans and build room models with RFID tags."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QCoreApplication::translate("scantag", "After loading and the first render, save a grab of the main window to PATH and quit."),
                                        QStringLiteral("PATH"));
    const QCommandLineOption settle(QStringLiteral("settle-ms"),
                                    QCoreApplication::translate("scantag", "Milliseconds to wait after loading before the screenshot (default 500)."),
                                    QStringLiteral("N"), QStringLiteral("500"));
    parser.addOption(screenshot);
    parser.addOption(settle);
    parser.addPositionalArgument(QStringLiteral("inputs"),
                                 QCoreApplication::translate("scantag", "PLY/PTX scan files, project folders or model.json files."),
                                 QStringLiteral("[FILE|DIR|model.json...]"));

    StartupOptions out;
    out.helpText = parser.helpText();
    if (!parser.parse(arguments)) {
        out.error = parser.errorText();
        return out;
    }
    out.showHelp = parser.isSet(help);
    out.showVersion = parser.isSet(version);
    out.inputs = parser.positionalArguments();
    out.screenshotPath = parser.value(screenshot);
    bool ok = false;
    const int ms = parser.value(settle).toInt(&ok);
    if (!ok || ms < 0) {
        out.error = QCoreApplication::translate("scantag", "--settle-ms: expected a non-negative number of milliseconds, got \"%1\"")
                        .arg(parser.value(settle));
        return out;
    }
    out.settleMs = ms;
    return out;
}

} // namespace scantag::app
