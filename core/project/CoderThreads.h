#pragma once
// Private to core/project: the two long-lived threads that compress and decompress point chunks.
// Long-lived so their per-thread scratch buffers and zstd contexts are reused across chunks and
// saves (a thread per chunk would fault in fresh buffers every time). Tasks run in submit order.
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace scantag::project::detail {

class CoderThreads {
public:
    static CoderThreads& instance() {
        static CoderThreads pool(2);
        return pool;
    }

    template <typename F>
    auto submit(F f) -> std::future<decltype(f())> {
        auto task = std::make_shared<std::packaged_task<decltype(f())()>>(std::move(f));
        auto future = task->get_future();
        {
            std::lock_guard lock(m_);
            queue_.push_back([task] { (*task)(); });
        }
        cv_.notify_one();
        return future;
    }

    ~CoderThreads() {
        {
            std::lock_guard lock(m_);
            stopping_ = true;
        }
        cv_.notify_all();
        for (auto& t : threads_) t.join();
    }

private:
    explicit CoderThreads(int n) {
        for (int i = 0; i < n; ++i) threads_.emplace_back([this] { run(); });
    }
    void run() {
        for (;;) {
            std::function<void()> job;
            {
                std::unique_lock lock(m_);
                cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
                if (queue_.empty()) return;
                job = std::move(queue_.front());
                queue_.pop_front();
            }
            job();
        }
    }
    std::mutex m_;
    std::condition_variable cv_;
    std::deque<std::function<void()>> queue_;
    std::vector<std::thread> threads_;
    bool stopping_ = false;
};

} // namespace scantag::project::detail
