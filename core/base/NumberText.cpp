#include "core/base/NumberText.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace scantag {

void appendShortest(std::string& out, double v) {
    // Plain digits for the coordinate-like range (headers stay readable: "500000", not "5e+05"),
    // exponent form outside it; both are the shortest text that reads back to exactly v.
    char buf[64];
    const double a = std::abs(v);
    const bool plain = a == 0 || (a >= 1e-5 && a < 1e15);
    auto r = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed) : std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

void appendShortest(std::string& out, float v) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

void appendFixed(std::string& out, double v, int decimals) {
    char buf[400]; // a fixed-format double can have 309 integer digits
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    if (r.ec != std::errc()) {
        appendShortest(out, v);
        return;
    }
    out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

} // namespace scantag
