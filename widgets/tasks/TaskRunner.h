#pragma once
// TaskRunner: runs core work (a callable `Result<T>(const scantag::TaskContext&)`) on a worker
// thread, one task at a time, in the order submitted (a FIFO queue). Serial on purpose: the status
// bar shows one current task, and the machines we target have few cores that the work itself uses.
//
// Contract:
// - run() and every other member are called on the GUI thread (the thread that owns the runner).
// - The work runs on a worker thread; it gets a TaskContext whose stop token is requested by
//   cancel(), whose progress and log sinks marshal to the GUI thread through queued calls.
// - `done` is called exactly once, on the GUI thread, with the work's Result; a task cancelled
//   before it started gets Error{Cancelled}; an exception escaping the work becomes Error{Internal}.
// - Destruction (application shutdown) requests stop on the running task, drops queued ones, waits
//   for the worker to finish and calls no further `done` callbacks, since their receivers may be
//   going away too.
#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <type_traits>

Q_DECLARE_METATYPE(scantag::LogLevel)

namespace scantag::widgets {

class TaskRunner : public QObject {
    Q_OBJECT
public:
    using TaskId = quint64;

    explicit TaskRunner(QObject* parent = nullptr);
    ~TaskRunner() override;

    // Queues `work`; returns an id carried by the signals below. `done` receives the Result.
    template <typename Work, typename Done>
    TaskId run(const QString& name, Work work, Done done);

    // Requests stop on the running task (the work decides how fast it notices).
    void cancel();
    // Cancels the running task and every queued one; queued ones complete with Error{Cancelled}.
    void cancelAll();

    bool isBusy() const { return current_ != nullptr; }
    int queuedCount() const { return int(queue_.size()); }
    QString currentTaskName() const;

signals:
    void taskStarted(scantag::widgets::TaskRunner::TaskId id, const QString& name);
    void progressChanged(scantag::widgets::TaskRunner::TaskId id, int percent); // 0..100
    // ok=false: `message` is Error::describe(); cancelled tells a user's cancel apart from failure.
    void taskFinished(scantag::widgets::TaskRunner::TaskId id, const QString& name, bool ok, bool cancelled,
                      const QString& message);
    void logMessage(scantag::LogLevel level, const QString& source, const QString& text);
    void busyChanged(bool busy);
    // The queue ran empty after a task finished.
    void idle();

private:
    struct Job {
        TaskId id = 0;
        QString name;
        // Worker thread: runs the work, keeps its Result inside the closure's state, returns the
        // error (if any) for the signals.
        std::function<std::optional<Error>(const TaskContext&)> execute;
        // GUI thread: hands the kept Result to `done`.
        std::function<void()> deliver;
        // GUI thread: completes a task that never ran with `error`.
        std::function<void(Error)> abandon;
    };

    TaskId enqueue(std::unique_ptr<Job> job);
    void startNext();
    void onWorkerFinished(TaskId id, std::optional<Error> error);
    void postProgress(TaskId id, double fraction);
    void postLog(const QString& source, LogLevel level, std::string_view text);

    std::deque<std::unique_ptr<Job>> queue_;
    std::unique_ptr<Job> current_;
    std::jthread worker_;
    std::shared_ptr<std::atomic<int>> lastPercent_;
    TaskId nextId_ = 1;
    bool busy_ = false;
    bool shuttingDown_ = false;
};

template <typename Work, typename Done>
TaskRunner::TaskId TaskRunner::run(const QString& name, Work work, Done done) {
    using R = std::invoke_result_t<Work&, const TaskContext&>;
    static_assert(std::is_invocable_v<Done&, R>, "done must accept the work's Result");
    auto job = std::make_unique<Job>();
    job->name = name;
    // The Result lives in shared state so move-only values survive the hop between threads.
    auto slot = std::make_shared<std::optional<R>>();
    job->execute = [work = std::move(work), slot, name](const TaskContext& ctx) mutable -> std::optional<Error> {
        try {
            slot->emplace(work(ctx));
        } catch (const std::exception& e) {
            slot->emplace(makeError(ErrorCode::Internal, "task " + name.toStdString() + ": " + e.what()));
        } catch (...) {
            slot->emplace(makeError(ErrorCode::Internal, "task " + name.toStdString() + ": unknown exception"));
        }
        if ((*slot)->ok()) return std::nullopt;
        return (*slot)->error();
    };
    auto sharedDone = std::make_shared<Done>(std::move(done));
    job->deliver = [slot, sharedDone] { (*sharedDone)(std::move(**slot)); };
    job->abandon = [sharedDone](Error error) { (*sharedDone)(R(std::move(error))); };
    return enqueue(std::move(job));
}

} // namespace scantag::widgets
