#include "widgets/shell/ProjectRecovery.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>
#include <cerrno>
#include <csignal>

namespace scantag::widgets::recovery {

namespace {

bool processAlive(qint64 pid) {
    if (pid <= 0) return false;
    if (pid == QCoreApplication::applicationPid()) return true;
    // EPERM: it exists but belongs to someone else, which still means alive.
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

QString safeName(QString name) {
    for (QChar& c : name)
        if (!c.isLetterOrNumber() && c != '-' && c != '_') c = '_';
    return name.isEmpty() ? QStringLiteral("untitled") : name.left(60);
}

} // namespace

QString recoveryDir() {
    const QByteArray env = qgetenv("SCANTAG_RECOVERY_DIR");
    if (!env.isEmpty()) return QString::fromLocal8Bit(env);
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

QString markerPath(int n) {
    return recoveryDir() + QStringLiteral("/session-%1-%2.json").arg(QCoreApplication::applicationPid()).arg(n);
}

QString recoveryPath(int n, const QString& name) {
    return recoveryDir() + QStringLiteral("/%1-%2-%3.stproj").arg(safeName(name)).arg(QCoreApplication::applicationPid()).arg(n);
}

bool writeMarker(const RecoverySession& s, QString* error) {
    QDir().mkpath(QFileInfo(s.marker).absolutePath());
    QJsonObject o{{"pid", s.pid},
                  {"recovery", s.recoveryFile},
                  {"project", s.projectFile},
                  {"name", s.name},
                  {"saved_at", s.savedAt.toUTC().toString(Qt::ISODateWithMs)}};
    QSaveFile f(s.marker);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson()) < 0 || !f.commit()) {
        if (error) *error = QStringLiteral("%1: %2").arg(s.marker, f.errorString());
        return false;
    }
    return true;
}

QList<RecoverySession> leftBehind() {
    QList<RecoverySession> out;
    const QDir dir(recoveryDir());
    for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("session-*.json")}, QDir::Files)) {
        QFile f(fi.absoluteFilePath());
        if (!f.open(QIODevice::ReadOnly)) continue;
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        RecoverySession s;
        s.marker = fi.absoluteFilePath();
        s.pid = o.value("pid").toInteger();
        s.recoveryFile = o.value("recovery").toString();
        s.projectFile = o.value("project").toString();
        s.name = o.value("name").toString();
        s.savedAt = QDateTime::fromString(o.value("saved_at").toString(), Qt::ISODateWithMs);
        if (processAlive(s.pid)) continue;
        if (s.recoveryFile.isEmpty() || !QFileInfo::exists(s.recoveryFile)) {
            QFile::remove(s.marker); // nothing left to recover
            continue;
        }
        out << s;
    }
    std::sort(out.begin(), out.end(), [](const RecoverySession& a, const RecoverySession& b) { return a.savedAt > b.savedAt; });
    return out;
}

void removeProjectFiles(const QString& file) {
    if (file.isEmpty()) return;
    for (const char* suffix : {"", "-wal", "-shm", ".saving", ".saving-wal", ".saving-shm"})
        QFile::remove(file + QLatin1String(suffix));
}

void discard(const RecoverySession& s) {
    removeProjectFiles(s.recoveryFile);
    QFile::remove(s.marker);
}

} // namespace scantag::widgets::recovery
