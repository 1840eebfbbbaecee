#include "widgets/tasks/TaskRunner.h"

#include <QMetaObject>

namespace scantag::widgets {

TaskRunner::TaskRunner(QObject* parent) : QObject(parent) {
    qRegisterMetaType<scantag::LogLevel>("scantag::LogLevel");
    qRegisterMetaType<TaskId>("scantag::widgets::TaskRunner::TaskId");
}

TaskRunner::~TaskRunner() {
    // Callbacks are deliberately not run here: their receivers (panels, the main window) are being
    // torn down in the same shutdown. We only make sure no worker outlives the runner.
    shuttingDown_ = true;
    queue_.clear();
    if (worker_.joinable()) {
        worker_.request_stop();
        worker_.join();
    }
}

QString TaskRunner::currentTaskName() const { return current_ ? current_->name : QString(); }

TaskRunner::TaskId TaskRunner::enqueue(std::unique_ptr<Job> job) {
    const TaskId id = nextId_++;
    job->id = id;
    queue_.push_back(std::move(job));
    if (!current_) startNext();
    return id;
}

void TaskRunner::cancel() {
    if (current_ && worker_.joinable()) worker_.request_stop();
}

void TaskRunner::cancelAll() {
    cancel();
    auto dropped = std::move(queue_);
    queue_.clear();
    for (auto& job : dropped) {
        const auto err = makeError(ErrorCode::Cancelled, "task " + job->name.toStdString() + ": cancelled before it started");
        job->abandon(err);
        emit taskFinished(job->id, job->name, false, true, QString::fromStdString(err.describe()));
    }
}

void TaskRunner::startNext() {
    if (shuttingDown_ || current_ || queue_.empty()) return;
    current_ = std::move(queue_.front());
    queue_.pop_front();
    Job* job = current_.get();
    const TaskId id = job->id;
    const QString name = job->name;
    lastPercent_ = std::make_shared<std::atomic<int>>(-1);

    emit taskStarted(id, name);
    if (!busy_) {
        busy_ = true;
        emit busyChanged(true);
    }
    emit progressChanged(id, 0);

    // The jthread owns the stop_source; cancel() requests stop through it.
    worker_ = std::jthread([this, job, id, name](std::stop_token stop) {
        TaskContext ctx;
        ctx.stop = stop;
        ctx.progress = [this, id](double f) { postProgress(id, f); };
        ctx.log = [this, name](LogLevel level, std::string_view text) { postLog(name, level, text); };
        std::optional<Error> error = job->execute(ctx);
        QMetaObject::invokeMethod(
            this, [this, id, error = std::move(error)] { onWorkerFinished(id, error); }, Qt::QueuedConnection);
    });
}

void TaskRunner::postProgress(TaskId id, double fraction) {
    const int percent = int(fraction * 100.0 + 0.5);
    // Only a change of whole percent crosses threads, so a tight loop reporting every point does
    // not flood the GUI event queue.
    auto last = lastPercent_;
    if (!last || last->exchange(percent) == percent) return;
    QMetaObject::invokeMethod(
        this, [this, id, percent] { emit progressChanged(id, percent); }, Qt::QueuedConnection);
}

void TaskRunner::postLog(const QString& source, LogLevel level, std::string_view text) {
    QString message = QString::fromUtf8(text.data(), qsizetype(text.size()));
    QMetaObject::invokeMethod(
        this, [this, source, level, message] { emit logMessage(level, source, message); }, Qt::QueuedConnection);
}

void TaskRunner::onWorkerFinished(TaskId id, std::optional<Error> error) {
    if (!current_ || current_->id != id) return;
    if (worker_.joinable()) worker_.join(); // the worker's last act was posting this call
    // current_ stays set while `done` runs, so a task queued from inside `done` waits its turn.
    current_->deliver();
    const QString name = current_->name;
    current_.reset();
    lastPercent_.reset();
    if (!error) emit progressChanged(id, 100);
    const bool cancelled = error && error->code == ErrorCode::Cancelled;
    emit taskFinished(id, name, !error, cancelled, error ? QString::fromStdString(error->describe()) : QString());
    startNext();
    if (!current_) {
        busy_ = false;
        emit busyChanged(false);
        emit idle();
    }
}

} // namespace scantag::widgets
