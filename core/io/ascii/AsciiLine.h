#pragma once
// Private to the ASCII point reader: the per-line number scanner, shared by layout detection and
// the hot parse loop so both agree on what a valid line is.
#include "core/io/ParseDecimal.h"

#include <cstddef>
#include <string_view>

namespace scantag::io::ascii {

inline bool isFieldGap(char c, char sep) { return c == ' ' || c == '\t' || c == '\r' || c == sep || c == '\v' || c == '\f'; }

enum class LineKind { Blank, Numbers, Bad };

// Parses one line starting at p: up to maxOut numbers go to out, `count` receives how many the line
// holds. p ends past the line's '\n' (or at end). On a token that is not a number the kind is Bad
// and `bad` holds the token. A leading '+' is accepted (from_chars alone refuses it).
[[gnu::always_inline]] inline LineKind scanLine(const char*& p, const char* end, char sep, double* out, int maxOut, int& count, std::string_view& bad) {
    count = 0;
    while (p < end && isFieldGap(*p, sep)) ++p;
    if (p >= end) return LineKind::Blank;
    if (*p == '\n') {
        ++p;
        return LineKind::Blank;
    }
    for (;;) {
        const char* tok = p;
        if (*p == '+') ++p;
        double v;
        auto [q, ec] = detail::parseDecimal(p, end, v);
        if (ec != std::errc() || (q < end && !isFieldGap(*q, sep) && *q != '\n')) {
            while (p < end && !isFieldGap(*p, sep) && *p != '\n') ++p;
            bad = std::string_view(tok, std::size_t(p - tok));
            while (p < end && *p != '\n') ++p;
            if (p < end) ++p;
            return LineKind::Bad;
        }
        if (count < maxOut) out[count] = v;
        ++count;
        p = q;
        while (p < end && isFieldGap(*p, sep)) ++p;
        if (p >= end) return LineKind::Numbers;
        if (*p == '\n') {
            ++p;
            return LineKind::Numbers;
        }
    }
}

} // namespace scantag::io::ascii
