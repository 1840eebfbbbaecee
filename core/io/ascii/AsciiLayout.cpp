// Layout detection for point tables. Only the first lines are looked at; the parse loop then
// trusts the column count and checks every line against it.
#include "core/io/ascii/AsciiLayout.h"

#include "core/io/IoSupport.h"
#include "core/io/TextScanner.h"
#include "core/io/ascii/AsciiLine.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace scantag::io::ascii {

namespace fs = std::filesystem;
using detail::fileError;

namespace {

// Lines after the header searched for the first all-numbers line before giving up: a table that
// starts with this much junk is not a table.
constexpr int kSearchLines = 1000;
constexpr int kMaxKeptColumns = 64;

std::string_view trimBlanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

char separatorOf(std::string_view line) {
    if (line.find(';') != std::string_view::npos) return ';';
    if (line.find(',') != std::string_view::npos) return ',';
    return ' ';
}

std::vector<std::string> splitHeader(std::string_view line, char sep) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos <= line.size()) {
        std::size_t next = sep == ' ' ? line.find_first_of(" \t", pos) : line.find(sep, pos);
        if (next == std::string_view::npos) next = line.size();
        std::string_view tok = trimBlanks(line.substr(pos, next - pos));
        if (tok.size() >= 2 && (tok.front() == '"' || tok.front() == '\'') && tok.back() == tok.front()) tok = tok.substr(1, tok.size() - 2);
        tok = trimBlanks(tok);
        if (tok.starts_with("//")) tok.remove_prefix(2);
        else if (tok.starts_with("#")) tok.remove_prefix(1);
        tok = trimBlanks(tok);
        std::string name(tok);
        for (char& c : name)
            if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
        if (!(sep == ' ' && name.empty())) out.push_back(std::move(name));
        pos = next + 1;
    }
    while (!out.empty() && out.back().empty()) out.pop_back(); // "x,y,z," writers
    return out;
}

int roleOf(const std::string& n) {
    if (n == "x") return CX;
    if (n == "y") return CY;
    if (n == "z") return CZ;
    if (n == "intensity" || n == "i" || n == "inten" || n == "scalar_intensity" || n == "reflectance") return CI;
    if (n == "r" || n == "red") return CR;
    if (n == "g" || n == "green") return CG;
    if (n == "b" || n == "blue") return CB;
    if (n == "nx" || n == "normal_x" || n == "normalx") return CNX;
    if (n == "ny" || n == "normal_y" || n == "normaly") return CNY;
    if (n == "nz" || n == "normal_z" || n == "normalz") return CNZ;
    return -1;
}

bool allNumbers(const std::vector<std::string>& toks) {
    if (toks.empty()) return false;
    double v;
    for (const std::string& t : toks)
        if (!detail::TextScanner::toDouble(t, v)) return false;
    return true;
}

class LayoutDetector {
public:
    LayoutDetector(std::string_view bytes, const fs::path& file, const TaskContext& ctx) : bytes_(bytes), file_(file), ctx_(ctx) {}

    Result<AsciiLayout> run() {
        if (bytes_.empty()) return bad(0, "file is empty");
        std::size_t pos = bytes_.starts_with("\xEF\xBB\xBF") ? 3 : 0; // UTF-8 byte order mark
        std::size_t lineNo = 1;
        std::string_view first;
        std::size_t firstLine = 0, firstStart = 0, afterFirst = 0;
        while (pos < bytes_.size()) {
            const std::size_t eol = std::min(bytes_.find('\n', pos), bytes_.size());
            const std::string_view line = trimBlanks(bytes_.substr(pos, eol - pos));
            const std::size_t start = pos;
            pos = std::min(eol + 1, bytes_.size());
            if (!line.empty()) {
                first = line;
                firstLine = lineNo;
                firstStart = start;
                afterFirst = pos;
                ++lineNo;
                break;
            }
            ++lineNo;
        }
        if (firstLine == 0) return bad(0, "file holds only blank lines");

        std::vector<std::string> headerNames;
        const std::vector<std::string> toks = splitHeader(first, separatorOf(first));
        std::int64_t count = 0;
        if (toks.size() == 1 && detail::TextScanner::toInt64(toks[0], count) && count >= 0) {
            L_.countLine = true;
            L_.declaredCount = std::uint64_t(count);
            L_.dataOffset = afterFirst;
            L_.dataLine = firstLine + 1;
        } else if (allNumbers(toks)) {
            L_.dataOffset = firstStart;
            L_.dataLine = firstLine;
        } else {
            headerNames = toks;
            L_.headerLine = firstLine;
            L_.dataOffset = afterFirst;
            L_.dataLine = firstLine + 1;
        }
        if (auto s = firstDataLine(); !s) return s.error();
        if (!headerNames.empty()) {
            if (auto s = rolesFromHeader(headerNames); !s) return s.error();
        } else if (auto s = rolesFromCount(); !s) {
            return s.error();
        }
        int needed = 0;
        for (int c : L_.column) needed = std::max(needed, c + 1);
        L_.neededColumns = needed;
        L_.firstPoint[0] = values_[L_.column[CX]];
        L_.firstPoint[1] = values_[L_.column[CY]];
        L_.firstPoint[2] = values_[L_.column[CZ]];
        return L_;
    }

private:
    Error bad(std::size_t line, std::string_view what) const {
        return fileError(ErrorCode::MalformedFile, kAsciiReader, file_, line ? "line " + std::to_string(line) : "", what);
    }

    Status firstDataLine() {
        const char* p = bytes_.data() + L_.dataOffset;
        const char* end = bytes_.data() + bytes_.size();
        std::size_t line = L_.dataLine;
        std::string_view badTok;
        std::size_t firstBadLine = 0;
        for (int seen = 0; p < end && seen < kSearchLines; ++line) {
            const char* lineStart = p;
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
            if (!eol) eol = end;
            const char sep = separatorOf(std::string_view(lineStart, std::size_t(eol - lineStart)));
            int n = 0;
            const LineKind kind = scanLine(p, end, sep, values_, kMaxKeptColumns, n, badTok);
            if (kind == LineKind::Blank) continue;
            ++seen;
            if (kind == LineKind::Numbers) {
                L_.separator = sep;
                L_.columns = n;
                firstNumbersLine_ = line;
                return {};
            }
            if (!firstBadLine) firstBadLine = line;
        }
        if (firstBadLine) return bad(firstBadLine, "'" + std::string(badTok.substr(0, 40)) + "' is not a number, and no line of numbers follows it");
        return bad(L_.headerLine ? L_.headerLine : L_.dataLine - 1, "no point lines follow");
    }

    Status rolesFromHeader(const std::vector<std::string>& names) {
        if (int(names.size()) != L_.columns)
            return bad(L_.headerLine, "header names " + std::to_string(names.size()) + " columns, but line " + std::to_string(firstNumbersLine_) +
                                          " has " + std::to_string(L_.columns) + " numbers");
        for (int c = 0; c < int(names.size()); ++c) {
            const int role = roleOf(names[std::size_t(c)]);
            if (role < 0) continue;
            if (L_.column[role] >= 0)
                return bad(L_.headerLine, "header names '" + names[std::size_t(c)] + "' twice (columns " + std::to_string(L_.column[role] + 1) +
                                              " and " + std::to_string(c + 1) + ")");
            if (c >= kMaxKeptColumns) {
                ctx_.warn(std::string(kAsciiReader) + ": " + file_.filename().string() + ": line " + std::to_string(L_.headerLine) + ": column '" +
                          names[std::size_t(c)] + "' is past column " + std::to_string(kMaxKeptColumns) + " and is not read");
                continue;
            }
            L_.column[role] = c;
        }
        for (int r : {CX, CY, CZ})
            if (L_.column[r] < 0) return bad(L_.headerLine, std::string("header has no ") + "xyz"[r] + " column");
        if (!L_.hasRgb()) L_.column[CR] = L_.column[CG] = L_.column[CB] = -1;
        if (!L_.hasNormals()) L_.column[CNX] = L_.column[CNY] = L_.column[CNZ] = -1;
        return {};
    }

    Status rolesFromCount() {
        const int n = L_.columns;
        if (n < 3)
            return bad(firstNumbersLine_, std::to_string(n) + (n == 1 ? " number" : " numbers") +
                                              " per line; a point table needs at least x y z (angle/range or other 2-column data is not points)");
        L_.column[CX] = 0;
        L_.column[CY] = 1;
        L_.column[CZ] = 2;
        if (n == 4 || n == 7) L_.column[CI] = 3;
        if (n == 6 || n == 7) {
            L_.column[CR] = n - 3;
            L_.column[CG] = n - 2;
            L_.column[CB] = n - 1;
        }
        if (n == 5 || n > 7)
            ctx_.warn(std::string(kAsciiReader) + ": " + file_.filename().string() + ": line " + std::to_string(firstNumbersLine_) + ": " +
                      std::to_string(n) + " columns and no header; reading x y z from the first three and ignoring the rest");
        return {};
    }

    std::string_view bytes_;
    const fs::path& file_;
    const TaskContext& ctx_;
    AsciiLayout L_;
    double values_[kMaxKeptColumns] = {};
    std::size_t firstNumbersLine_ = 0;
};

} // namespace

Result<AsciiLayout> detectAsciiLayout(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    return LayoutDetector(bytes, file, ctx).run();
}

} // namespace scantag::io::ascii
