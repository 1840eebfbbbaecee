#pragma once
// TaskStatusWidget: the status-bar strip for the TaskRunner: the running task's name, a 0..100
// progress bar and a Cancel button that is enabled only while a task runs (it cancels the running
// task and everything queued behind it). Shows "Ready" when idle. GUI thread only.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace scantag::widgets {

class TaskRunner;

class TaskStatusWidget : public QWidget {
    Q_OBJECT
public:
    explicit TaskStatusWidget(TaskRunner* runner, QWidget* parent = nullptr);

    QString taskText() const;
    int progressValue() const;
    QPushButton* cancelButton() const { return cancel_; }

private:
    void showIdle();

    TaskRunner* runner_;
    QLabel* label_;
    QProgressBar* bar_;
    QPushButton* cancel_;
};

} // namespace scantag::widgets
