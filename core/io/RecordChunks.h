#pragma once
// Private to core/io: fixed-size binary records (PCD binary, PLY vertices) decoded by two threads.
// The records are cut in chunks of 8192, small enough to stay in cache while a chunk is decoded,
// and the threads take them in file order, so both move front to back together as the progress
// hint (which lets the pages behind leave the resident set) assumes.
#include "core/tasks/TaskContext.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>

namespace scantag::io::detail {

// decode(first, n) handles records [first, first + n) and runs on either thread; the records it
// writes must not overlap another call's. Progress is reported as the bytes behind the slower
// thread, from dataOffset in a file of fileBytes. Returns false when cancelled (checked before
// any record, then every eighth chunk the calling thread takes).
template <typename Decode>
bool forEachRecordChunk(std::size_t count, std::size_t recordBytes, std::size_t dataOffset, std::size_t fileBytes, const TaskContext& ctx,
                        Decode&& decode) {
    if (ctx.cancelled()) return false; // the worker might take every chunk before the caller checks
    constexpr std::size_t kChunk = 8192;
    const std::size_t chunks = (count + kChunk - 1) / kChunk;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    auto work = [&](bool caller) {
        std::size_t taken = 0;
        for (std::size_t c = next++; c < chunks && !stop.load(std::memory_order_relaxed); c = next++) {
            if (caller && taken++ % 8 == 0) {
                // The other thread is at most a chunk or two behind this one.
                ctx.report(double(dataOffset + (c > 2 ? c - 2 : 0) * kChunk * recordBytes) / double(fileBytes));
                if (ctx.cancelled()) {
                    stop.store(true);
                    break;
                }
            }
            const std::size_t first = c * kChunk;
            decode(first, std::min(kChunk, count - first));
        }
    };
    if (chunks > 1 && std::thread::hardware_concurrency() >= 2) {
        std::thread worker(work, false);
        work(true);
        worker.join();
    } else {
        work(true);
    }
    return !stop.load();
}

} // namespace scantag::io::detail
