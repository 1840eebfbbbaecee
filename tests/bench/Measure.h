#pragma once
// Timing and memory probes of the import benchmark (Linux only: /proc/self).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace scantag::bench {

template <typename F>
double secondsOf(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v);

// The floor: the whole file with one fread into a fresh buffer, as readWholeFile would do. Returns
// the bytes read (the caller checks it against the size); the buffer is freed before returning.
std::size_t freadWholeFile(const std::filesystem::path& file);

// Peak resident memory of one operation: returns the rise of the process's resident set from just
// before it (after handing freed heap back to the system) to its high-water mark while it ran
// (/proc/self/clear_refs "5" resets VmHWM). nullopt when the kernel refuses the reset.
class PeakRss {
public:
    bool start();                        // trims the heap, resets the high-water mark
    std::optional<std::int64_t> riseBytes() const; // VmHWM now - VmRSS at start()

private:
    std::int64_t baseKb_ = -1;
};

} // namespace scantag::bench
