#pragma once
// ProjectRecovery: where autosaves go and how a crashed session is found again.
//
// A running session that has autosaved owns two files in recoveryDir():
//   session-<pid>-<n>.json   the marker: {"pid", "recovery", "project", "name", "saved_at"}
//   <name>-<pid>-<n>.stproj  the autosaved project (never the user's own file)
// A clean exit removes both. A marker whose process is gone (kill(pid, 0) fails) was left by a
// crash: leftBehind() lists them so the next start can offer Recover / Discard. A marker whose
// recovery file is missing is stale and is removed by leftBehind(). PIDs can be reused: a marker
// of a dead session whose PID now belongs to another process is found once that one exits.
//
// recoveryDir(): $SCANTAG_RECOVERY_DIR if set (tests), else QStandardPaths::AppDataLocation +
// "/recovery". GUI thread only.
#include <QDateTime>
#include <QList>
#include <QString>

namespace scantag::widgets {

struct RecoverySession {
    QString marker;       // the marker file
    QString recoveryFile; // the autosaved project
    QString projectFile;  // the user's .stproj it belonged to; empty if never saved
    QString name;         // the project's display name
    QDateTime savedAt;    // the last autosave (UTC)
    qint64 pid = 0;
};

namespace recovery {

QString recoveryDir();
// This process's marker and recovery file for document number `n` and project `name`.
QString markerPath(int n);
QString recoveryPath(int n, const QString& name);
// Writes the marker atomically. Returns false (with `error` set) on I/O failure.
bool writeMarker(const RecoverySession& s, QString* error);
// Sessions of processes that are gone, newest first; removes stale markers.
QList<RecoverySession> leftBehind();
// Removes a project file with its -wal and -shm companions.
void removeProjectFiles(const QString& file);
// Removes the marker and the recovery file.
void discard(const RecoverySession& s);

} // namespace recovery

} // namespace scantag::widgets
