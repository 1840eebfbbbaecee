// TaskRunner: progress reaches the GUI thread, cancel yields Cancelled, tasks run one at a time,
// exceptions become Internal errors, and destruction waits for the worker.
#include "widgets/tasks/TaskRunner.h"
#include "widgets/tasks/TaskStatusWidget.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QSignalSpy>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

using scantag::ErrorCode;
using scantag::Result;
using scantag::TaskContext;
using scantag::widgets::TaskRunner;
using namespace std::chrono_literals;

namespace {

// Spins until stop is requested, with a 10 s safety limit so a broken cancel fails instead of hanging.
Result<int> waitForStop(const TaskContext& ctx) {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (!ctx.cancelled()) {
        if (std::chrono::steady_clock::now() > deadline) return 0;
        std::this_thread::sleep_for(2ms);
    }
    return scantag::makeError(ErrorCode::Cancelled, "test task: cancelled");
}

} // namespace

TEST(GuiTaskRunner, ProgressAndResultArriveOnTheGuiThread) {
    TaskRunner runner;
    QThread* gui = QThread::currentThread();
    std::vector<int> percents;
    bool allOnGui = true;
    QObject::connect(&runner, &TaskRunner::progressChanged, [&](TaskRunner::TaskId, int p) {
        percents.push_back(p);
        allOnGui = allOnGui && QThread::currentThread() == gui;
    });
    std::atomic<bool> workOnGui{true};
    std::optional<Result<int>> got;
    bool doneOnGui = false;
    QSignalSpy finished(&runner, &TaskRunner::taskFinished);
    runner.run(
        "count",
        [&](const TaskContext& ctx) -> Result<int> {
            workOnGui = QThread::currentThread() == gui;
            for (int i = 1; i <= 3; ++i) {
                ctx.report(i * 0.25);
                std::this_thread::sleep_for(5ms);
            }
            ctx.info("counted");
            return 42;
        },
        [&](Result<int> r) {
            doneOnGui = QThread::currentThread() == gui;
            got.emplace(std::move(r));
        });
    EXPECT_TRUE(runner.isBusy());
    ASSERT_TRUE(finished.wait(5000));
    EXPECT_FALSE(workOnGui.load());
    ASSERT_TRUE(got.has_value());
    ASSERT_TRUE(got->ok());
    EXPECT_EQ(got->value(), 42);
    EXPECT_TRUE(doneOnGui);
    EXPECT_TRUE(allOnGui);
    for (int p : {25, 50, 75, 100}) EXPECT_NE(std::find(percents.begin(), percents.end(), p), percents.end()) << p;
    EXPECT_EQ(percents.back(), 100);
    EXPECT_TRUE(finished.front().at(2).toBool()); // ok
    EXPECT_FALSE(runner.isBusy());
}

TEST(GuiTaskRunner, CancelReturnsCancelledAndQueuedTasksAreCancelledToo) {
    TaskRunner runner;
    std::optional<Result<int>> first, second;
    QSignalSpy started(&runner, &TaskRunner::taskStarted);
    QSignalSpy idle(&runner, &TaskRunner::idle);
    runner.run("long", waitForStop, [&](Result<int> r) { first.emplace(std::move(r)); });
    runner.run("queued", [](const TaskContext&) -> Result<int> { return 1; }, [&](Result<int> r) { second.emplace(std::move(r)); });
    EXPECT_EQ(runner.queuedCount(), 1);
    EXPECT_EQ(runner.currentTaskName(), "long");
    runner.cancelAll();
    ASSERT_TRUE(idle.wait(5000));
    ASSERT_TRUE(first && second);
    ASSERT_FALSE(first->ok());
    EXPECT_EQ(first->error().code, ErrorCode::Cancelled);
    ASSERT_FALSE(second->ok());
    EXPECT_EQ(second->error().code, ErrorCode::Cancelled);
    EXPECT_EQ(started.count(), 1); // the queued task never started
}

TEST(GuiTaskRunner, RunsTasksOneAtATimeInOrder) {
    TaskRunner runner;
    std::atomic<int> running{0};
    std::atomic<int> maxRunning{0};
    std::vector<int> order;
    QSignalSpy idle(&runner, &TaskRunner::idle);
    for (int i = 0; i < 3; ++i)
        runner.run(
            QString::number(i),
            [&, i](const TaskContext&) -> Result<int> {
                const int now = ++running;
                maxRunning = std::max(maxRunning.load(), now);
                std::this_thread::sleep_for(10ms);
                --running;
                return i;
            },
            [&](Result<int> r) { order.push_back(r.value()); });
    ASSERT_TRUE(idle.wait(5000));
    EXPECT_EQ(maxRunning.load(), 1);
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(GuiTaskRunner, ExceptionBecomesInternalError) {
    TaskRunner runner;
    std::optional<Result<int>> got;
    QSignalSpy finished(&runner, &TaskRunner::taskFinished);
    runner.run("throws", [](const TaskContext&) -> Result<int> { throw std::runtime_error("boom"); },
               [&](Result<int> r) { got.emplace(std::move(r)); });
    ASSERT_TRUE(finished.wait(5000));
    ASSERT_TRUE(got && !got->ok());
    EXPECT_EQ(got->error().code, ErrorCode::Internal);
    EXPECT_NE(got->error().message.find("boom"), std::string::npos);
    EXPECT_NE(finished.front().at(4).toString().indexOf("boom"), -1);
}

TEST(GuiTaskRunner, DestructorCancelsAndWaitsForTheRunningTask) {
    std::atomic<bool> workReturned{false};
    bool doneCalled = false;
    {
        TaskRunner runner;
        QSignalSpy progress(&runner, &TaskRunner::progressChanged);
        runner.run(
            "slow",
            [&](const TaskContext& ctx) -> Result<int> {
                ctx.report(0.5);
                auto r = waitForStop(ctx);
                std::this_thread::sleep_for(100ms); // still busy after stop: the destructor must wait
                workReturned = true;
                return r;
            },
            [&](Result<int>) { doneCalled = true; });
        ASSERT_TRUE(progress.wait(5000)); // the worker is running
    }
    EXPECT_TRUE(workReturned.load());
    EXPECT_FALSE(doneCalled); // no callbacks during shutdown
}

TEST(GuiTaskRunner, StatusWidgetShowsTaskAndEnablesCancelOnlyWhileRunning) {
    TaskRunner runner;
    scantag::widgets::TaskStatusWidget status(&runner);
    EXPECT_FALSE(status.cancelButton()->isEnabled());
    EXPECT_EQ(status.taskText(), "Ready");
    QSignalSpy progress(&runner, &TaskRunner::progressChanged);
    QSignalSpy idle(&runner, &TaskRunner::idle);
    runner.run(
        "Opening room.ply",
        [](const TaskContext& ctx) {
            ctx.report(0.4);
            return waitForStop(ctx);
        },
        [](Result<int>) {});
    while (status.progressValue() != 40 && progress.wait(5000)) {}
    EXPECT_EQ(status.taskText(), "Opening room.ply");
    EXPECT_EQ(status.progressValue(), 40);
    EXPECT_TRUE(status.cancelButton()->isEnabled());
    status.cancelButton()->click();
    ASSERT_TRUE(idle.wait(5000));
    EXPECT_FALSE(status.cancelButton()->isEnabled());
    EXPECT_EQ(status.taskText(), "Ready");
}
