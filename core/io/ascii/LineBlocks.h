#pragma once
// Private to core/io: the two-thread block parse of line-oriented text, shared by the ASCII point
// tables and PCD ascii. The text is cut into blocks of about 1 MiB at line ends. Two threads take
// blocks in turn and parse each into their own small staging (hot in cache), then append it when
// every earlier block has been appended. So the file is touched once, front to back by both
// threads together, the pages behind the last appended block can leave the resident set, and the
// result fills in file order: it does not depend on the thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <thread>

namespace scantag::io::detail {

inline constexpr std::size_t kLineBlockBytes = std::size_t(1) << 20;

// parse(begin, end, staging) runs on either thread with that thread's Staging; append(begin, end,
// staging) runs once per block, in file order, never two at a time, so what it touches needs no
// lock. append returns false to stop (cancel, or an error it keeps): the blocks after it are
// neither parsed nor appended. Returns whether every block was appended.
template <typename Staging, typename Parse, typename Append>
bool forEachLineBlock(const char* begin, const char* end, Parse&& parse, Append&& append) {
    std::mutex cutMutex;
    const char* next = begin; // start of the next block to cut (cutMutex)
    std::size_t blocksCut = 0; // (cutMutex)
    std::atomic<std::size_t> turn{0};
    std::atomic<bool> stopped{false};

    // Blocks are cut as the threads ask for them, never all up front: a cut touches the file
    // there, and where the page cache holds large folios (ext4 on Linux 6) one touch maps a whole
    // folio of up to 2 MiB, so cutting every block first made the whole file resident before
    // parsing began.
    auto take = [&](const char*& b, const char*& e, std::size_t& index) {
        std::lock_guard lock(cutMutex);
        if (next >= end) return false;
        const char* cut = next + std::min(kLineBlockBytes, std::size_t(end - next));
        if (cut < end) {
            const void* nl = std::memchr(cut, '\n', std::size_t(end - cut));
            cut = nl ? static_cast<const char*>(nl) + 1 : end;
        }
        b = next;
        e = cut;
        next = cut;
        index = blocksCut++;
        return true;
    };
    auto work = [&] {
        Staging st;
        const char *b = nullptr, *e = nullptr;
        std::size_t index = 0;
        while (take(b, e, index)) {
            if (!stopped.load()) parse(b, e, st);
            for (std::size_t t = turn.load(std::memory_order_acquire); t != index; t = turn.load(std::memory_order_acquire))
                turn.wait(t, std::memory_order_acquire);
            if (!stopped.load() && !append(b, e, const_cast<const Staging&>(st))) stopped.store(true);
            turn.store(index + 1, std::memory_order_release);
            turn.notify_all();
        }
    };
    if (std::size_t(end - begin) > kLineBlockBytes && std::thread::hardware_concurrency() >= 2) {
        std::thread worker(work);
        work();
        worker.join();
    } else {
        work();
    }
    return !stopped.load();
}

} // namespace scantag::io::detail
