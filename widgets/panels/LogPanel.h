#pragma once
// LogPanel: every message from tasks and file handling, newest last, with time, level and source.
// Keeps at most maxEntries() rows (oldest dropped first) so a long session stays responsive.
// GUI thread only; TaskRunner already marshals worker messages to it.
#include "core/tasks/TaskContext.h"

#include <QWidget>

class QTreeWidget;
class QLabel;

namespace scantag::widgets {

class LogPanel : public QWidget {
    Q_OBJECT
public:
    explicit LogPanel(QWidget* parent = nullptr);

    void addMessage(scantag::LogLevel level, const QString& source, const QString& text);
    void clear();

    int entryCount() const;
    // "Error  garbage.ply: malformed file: ..." — level, source and text of one row, for tests and copy.
    QString entryText(int row) const;
    static constexpr int maxEntries() { return 5000; }
    static QString levelName(scantag::LogLevel level);

private:
    QTreeWidget* tree_;
    QLabel* emptyLabel_;
};

} // namespace scantag::widgets
