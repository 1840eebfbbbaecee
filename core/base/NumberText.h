#pragma once
// Locale-free number text for every writer in core (std::to_chars), so files read back exactly
// and do not change with the user's locale.
#include <string>

namespace scantag {

// Shortest text that parses back to exactly the same value.
void appendShortest(std::string& out, double v);
void appendShortest(std::string& out, float v);
// `decimals` after the point; falls back to appendShortest past the buffer (|v| > 1e308).
void appendFixed(std::string& out, double v, int decimals);
void appendInt(std::string& out, long long v);

} // namespace scantag
