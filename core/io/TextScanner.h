#pragma once
// Private to core/io: a forward-only cursor over text held in memory, for the ASCII readers.
// Numbers go through parseDecimal / std::from_chars, so parsing never depends on the C or C++ locale.
// The cursor counts lines (1-based) so errors can say where they happened.
#include "core/io/ParseDecimal.h"

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace scantag::io::detail {

class TextScanner {
public:
    explicit TextScanner(std::string_view text, std::size_t firstLine = 1) : text_(text), line_(firstLine) {}

    bool atEnd() const { return pos_ >= text_.size(); }
    std::size_t line() const { return line_; }
    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return text_.size() - pos_; }

    // Spaces, tabs and carriage returns; stops at '\n' so callers can see line structure.
    void skipBlanks() {
        while (pos_ < text_.size() && isBlank(text_[pos_])) ++pos_;
    }
    // Blanks and newlines alike, counting lines.
    void skipWhitespace() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') ++line_;
            else if (!isBlank(c)) break;
            ++pos_;
        }
    }
    // True at '\n' or the end of the text, after skipping blanks.
    bool atEol() {
        skipBlanks();
        return pos_ >= text_.size() || text_[pos_] == '\n';
    }
    // Moves past the next '\n' (or to the end).
    void nextLine() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        if (pos_ < text_.size()) {
            ++pos_;
            ++line_;
        }
    }
    // The rest of the current line without its '\n' or trailing '\r'; the cursor moves past the '\n'.
    std::string_view takeLine() {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        std::size_t end = pos_;
        if (end > begin && text_[end - 1] == '\r') --end;
        if (pos_ < text_.size()) {
            ++pos_;
            ++line_;
        }
        return text_.substr(begin, end - begin);
    }
    // The next run of non-whitespace characters on this line (empty at end of line).
    std::string_view token() {
        skipBlanks();
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && !isBlank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
        return text_.substr(begin, pos_ - begin);
    }

    // Parses a whole token as a number; false (and nothing consumed beyond the token) if it is not one.
    static bool toDouble(std::string_view tok, double& out) {
        if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
        if (tok.empty()) return false;
        const char* end = tok.data() + tok.size();
        auto [p, ec] = parseDecimal(tok.data(), end, out);
        return ec == std::errc() && p == end;
    }
    static bool toInt64(std::string_view tok, std::int64_t& out) {
        if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
        if (tok.empty()) return false;
        const char* end = tok.data() + tok.size();
        auto [p, ec] = std::from_chars(tok.data(), end, out);
        return ec == std::errc() && p == end;
    }

    // Reads the numbers on the current line into out[0..maxCount) and moves to the next line.
    // Returns how many numbers the line holds (it keeps counting past maxCount), or -1 if a token
    // is not a number, in which case `bad` holds it.
    int lineNumbers(double* out, int maxCount, std::string_view& bad) {
        int n = 0;
        for (;;) {
            std::string_view tok = token();
            if (tok.empty()) break;
            double v = 0;
            if (!toDouble(tok, v)) {
                bad = tok;
                nextLine();
                return -1;
            }
            if (n < maxCount) out[n] = v;
            ++n;
        }
        nextLine();
        return n;
    }

private:
    static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

} // namespace scantag::io::detail
