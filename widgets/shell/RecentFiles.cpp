#include "widgets/shell/RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace scantag::widgets {

namespace {
constexpr const char* kKey = "recentFiles";
const QString kOrg = QStringLiteral("ScanTag");
const QString kApp = QStringLiteral("ScanTag Studio");
} // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
    files_ = QSettings(kOrg, kApp).value(kKey).toStringList();
    while (files_.size() > maxCount()) files_.removeLast();
}

void RecentFiles::add(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    files_.removeAll(abs);
    files_.prepend(abs);
    while (files_.size() > maxCount()) files_.removeLast();
    store();
}

void RecentFiles::remove(const QString& path) {
    if (files_.removeAll(QFileInfo(path).absoluteFilePath()) > 0) store();
}

void RecentFiles::clear() {
    files_.clear();
    store();
}

void RecentFiles::store() {
    QSettings(kOrg, kApp).setValue(kKey, files_);
    emit changed();
}

} // namespace scantag::widgets
