#include "Measure.h"

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

namespace scantag::bench {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::size_t freadWholeFile(const std::filesystem::path& file) {
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return 0;
    std::fseek(f, 0, SEEK_END);
    const long size = std::ftell(f);
    std::rewind(f);
    std::size_t got = 0;
    if (size > 0) {
        auto buf = std::make_unique_for_overwrite<char[]>(std::size_t(size));
        got = std::fread(buf.get(), 1, std::size_t(size), f);
    }
    std::fclose(f);
    return got;
}

namespace {
std::int64_t statusKb(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::size_t n = std::strlen(key);
    while (std::getline(in, line))
        if (line.compare(0, n, key) == 0) return std::stoll(line.substr(n));
    return -1;
}
} // namespace

bool PeakRss::start() {
    malloc_trim(0);
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5";
    reset.close();
    if (!reset) return false;
    baseKb_ = statusKb("VmRSS:");
    return baseKb_ >= 0;
}

std::optional<std::int64_t> PeakRss::riseBytes() const {
    const std::int64_t hwm = statusKb("VmHWM:");
    if (baseKb_ < 0 || hwm < 0) return std::nullopt;
    return (hwm - baseKb_) * 1024;
}

} // namespace scantag::bench
