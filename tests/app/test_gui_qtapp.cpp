// A QApplication for every GUI test process, created when tests run (not at --gtest_list_tests,
// which CTest's discovery runs at build time without a display). Settings go to a scratch folder
// so tests never read or clobber a user's window layout or recent files.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include <memory>

namespace {

class QtAppEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        const QString settingsDir = QStringLiteral(SCANTAG_TEST_TMP "/gui-settings-%1").arg(QCoreApplication::applicationPid());
        QDir(settingsDir).removeRecursively();
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir);
        qputenv("XDG_CONFIG_HOME", settingsDir.toLocal8Bit());
        static int argc = 1;
        static char name[] = "scantag-gui-test";
        static char* argv[] = {name, nullptr};
        app_ = std::make_unique<QApplication>(argc, argv);
        QApplication::setOrganizationName(QStringLiteral("ScanTag"));
        QApplication::setApplicationName(QStringLiteral("ScanTag Studio"));
    }
    void TearDown() override { app_.reset(); }

private:
    std::unique_ptr<QApplication> app_;
};

[[maybe_unused]] const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new QtAppEnvironment);

} // namespace
