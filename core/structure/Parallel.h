#pragma once
// Internal: split [0, n) into `threads` contiguous chunks and run fn(begin, end, chunk) on each,
// the last on the calling thread. Exceptions in workers are rethrown on the caller.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace scantag::structure::detail {

template <typename Fn>
void parallelChunks(std::size_t n, int threads, Fn&& fn) {
    const std::size_t t = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(std::max(threads, 1)), n ? n : 1));
    std::vector<std::exception_ptr> errors(t);
    std::vector<std::thread> pool;
    auto run = [&](std::size_t k) {
        try {
            fn(n * k / t, n * (k + 1) / t, k);
        } catch (...) {
            errors[k] = std::current_exception();
        }
    };
    for (std::size_t k = 0; k + 1 < t; ++k) pool.emplace_back(run, k);
    run(t - 1);
    for (auto& th : pool) th.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

} // namespace scantag::structure::detail
