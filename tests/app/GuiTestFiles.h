#pragma once
// Small files for the GUI tests, written into a fresh scratch folder per test.
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>
#include <QTextStream>

namespace scantag::testing {

// A fresh, empty folder under SCANTAG_TEST_TMP named after the test.
inline QString scratchDir(const QString& name) {
    const QString dir = QStringLiteral(SCANTAG_TEST_TMP "/gui/%1-%2").arg(name).arg(QCoreApplication::applicationPid());
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    return dir;
}

inline void writeText(const QString& path, const QString& text) {
    QFile f(path);
    f.open(QIODevice::WriteOnly | QIODevice::Truncate);
    f.write(text.toUtf8());
}

// An ASCII PLY with `n` points on a small helix, with intensity: what any PLY writer produces.
inline void writeAsciiPly(const QString& path, int n) {
    QString s;
    QTextStream out(&s);
    out << "ply\nformat ascii 1.0\nelement vertex " << n
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty float intensity\nend_header\n";
    for (int i = 0; i < n; ++i)
        out << 0.01 * i << ' ' << (i % 10) * 0.1 << ' ' << (i % 7) * 0.2 << ' ' << (i % 100) / 100.0 << '\n';
    out.flush();
    writeText(path, s);
}

} // namespace scantag::testing
