#pragma once
// Internal: locale-independent number formatting for the simulator's text outputs.
#include "core/geometry/Cloud.h"

#include <charconv>
#include <cstdio>
#include <string>

namespace scantag::sim::detail {

// Fixed notation with the given number of decimals.
inline std::string fixed(double v, int decimals) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    std::string s(buf, r.ptr);
    if (s.find_first_not_of("-0.") == std::string::npos) s = s.substr(s[0] == '-' ? 1 : 0); // no "-0.000"
    return s;
}

// Shortest text that reads back to exactly v.
inline std::string exact(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

inline std::string hexColour(const Rgb8& c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
    return buf;
}

} // namespace scantag::sim::detail
