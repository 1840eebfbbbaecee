#pragma once
// Shared by the test_io_las*.cpp files: the synthetic LAS writer (tests/support/SynthLas.h), a
// point ramp and log capture for warnings.
#include "core/io/LasIO.h"
#include "test_io_common.h"
#include "tests/support/SynthLas.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace scantag::testlas {

// Collects ctx.warn messages.
struct LogCapture {
    std::vector<std::string> warnings;
    TaskContext ctx() {
        TaskContext c;
        c.log = [this](LogLevel level, std::string_view msg) {
            if (level == LogLevel::Warning) warnings.emplace_back(msg);
        };
        return c;
    }
    bool any(const std::string& needle) const {
        for (const auto& w : warnings)
            if (w.find(needle) != std::string::npos) return true;
        return false;
    }
};

inline std::vector<RawPoint> rampPoints(std::size_t n) {
    std::vector<RawPoint> pts(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = std::int32_t(i);
        pts[i] = {k * 7 - 300, -k * 3 + 12, k % 97, std::uint16_t(i * 131 % 65536), std::uint16_t(i % 256),
                  std::uint16_t((i * 3) % 256), std::uint16_t((i * 5) % 256)};
    }
    return pts;
}

} // namespace scantag::testlas
