#pragma once
// RecentFiles: the most recently opened inputs (files, folders, model.json), newest first, at most
// maxCount(), kept in QSettings("ScanTag", "ScanTag Studio") under "recentFiles" so they survive
// restarts. Paths are stored absolute. GUI thread only.
#include <QObject>
#include <QStringList>

namespace scantag::widgets {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    explicit RecentFiles(QObject* parent = nullptr);

    QStringList files() const { return files_; }
    static constexpr int maxCount() { return 8; }

    void add(const QString& path);
    void remove(const QString& path);
    void clear();

signals:
    void changed();

private:
    void store();
    QStringList files_;
};

} // namespace scantag::widgets
