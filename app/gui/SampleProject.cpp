#include "app/gui/SampleProject.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace scantag::app {

QStringList sampleProjectCandidates() {
    QStringList out;
    const QString env = qEnvironmentVariable("SCANTAG_SAMPLE_DIR");
    if (!env.isEmpty()) out << env;
#ifdef SCANTAG_SAMPLE_DIR
    out << QStringLiteral(SCANTAG_SAMPLE_DIR);
#endif
    // Relocatable install: <prefix>/bin/scantag -> <prefix>/share/scantag/sample.
    if (QCoreApplication::instance())
        out << QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../share/scantag/sample"));
#ifdef SCANTAG_INSTALL_PREFIX
    out << QStringLiteral(SCANTAG_INSTALL_PREFIX "/share/scantag/sample");
#endif
    for (QString& p : out) p = QDir::cleanPath(p);
    out.removeDuplicates();
    return out;
}

QString findSampleProject(const QStringList& candidates) {
    for (const QString& dir : candidates)
        if (QFileInfo(QDir(dir).filePath(QStringLiteral("model.json"))).isFile()) return QDir(dir).absolutePath();
    return {};
}

} // namespace scantag::app
