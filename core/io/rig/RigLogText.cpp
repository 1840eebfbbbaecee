#include "core/io/rig/RigLogText.h"

#include "core/io/IoSupport.h"
#include "core/io/TextScanner.h"

#include <algorithm>
#include <cmath>

namespace scantag::io::rig {

namespace {

std::string_view trim(std::string_view s) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

std::string clip(std::string_view s) { return std::string(s.substr(0, 40)); }

} // namespace

bool parseMagicLine(std::string_view line, std::string& kind, long& version) {
    detail::TextScanner sc(line);
    if (sc.token() != "#") return false;
    if (sc.token() != kRigMagic) return false;
    const std::string_view k = sc.token();
    const std::string_view v = sc.token();
    std::int64_t n = 0;
    if (k.empty() || !detail::TextScanner::toInt64(v, n) || !sc.token().empty()) return false;
    kind.assign(k);
    version = long(n);
    return true;
}

Error RigHeader::error(ErrorCode code, std::size_t line, std::string_view what) const {
    return detail::fileError(code, reader_, file_, line ? "line " + std::to_string(line) : "", what);
}

Status RigHeader::parse(std::string_view bytes, std::string_view kind) {
    detail::TextScanner sc(bytes);
    if (bytes.empty()) return error(ErrorCode::MalformedFile, 0, "file is empty");
    const std::string_view first = sc.takeLine();
    std::string gotKind;
    long version = 0;
    if (!parseMagicLine(first, gotKind, version))
        return error(ErrorCode::MalformedFile, 1, "expected '# scantag-rig " + std::string(kind) + " 1', got '" + clip(first) + "'");
    if (gotKind != kind)
        return error(ErrorCode::UnsupportedFormat, 1, "this is a '" + clip(gotKind) + "' rig log, not " + std::string(kind));
    if (version != kRigVersion)
        return error(ErrorCode::UnsupportedFormat, 1, "version " + std::to_string(version) + " is not supported (only 1)");
    while (!sc.atEnd()) {
        const std::size_t line = sc.line();
        const std::size_t offset = sc.offset();
        std::string_view text = trim(sc.takeLine());
        if (text.empty()) continue;
        if (text.front() != '#') {
            body_ = bytes.substr(offset);
            bodyLine_ = line;
            return {};
        }
        text = trim(text.substr(1));
        const std::size_t eq = text.find('=');
        if (eq == std::string_view::npos) continue; // a plain comment
        HeaderEntry e{trim(text.substr(0, eq)), trim(text.substr(eq + 1)), line};
        if (e.key.empty()) return error(ErrorCode::MalformedFile, line, "header line has '=' but no key");
        if (e.key != "station")
            for (const HeaderEntry& other : entries_)
                if (other.key == e.key)
                    return error(ErrorCode::MalformedFile, line,
                                 "header key '" + clip(e.key) + "' repeats line " + std::to_string(other.line));
        entries_.push_back(e);
    }
    body_ = {};
    bodyLine_ = sc.line();
    return {};
}

const HeaderEntry* RigHeader::find(std::string_view key) const {
    for (const HeaderEntry& e : entries_)
        if (e.key == key) return &e;
    return nullptr;
}

std::vector<const HeaderEntry*> RigHeader::all(std::string_view key) const {
    std::vector<const HeaderEntry*> out;
    for (const HeaderEntry& e : entries_)
        if (e.key == key) out.push_back(&e);
    return out;
}

Status RigHeader::number(std::string_view key, double& out, bool required, double min, double max, bool* present) const {
    const HeaderEntry* e = find(key);
    if (present) *present = e != nullptr;
    if (!e) {
        if (required) return error(ErrorCode::MalformedFile, 0, "header lacks '# " + std::string(key) + "=...'");
        return {};
    }
    double v = 0;
    if (!finiteNumber(e->value, v))
        return error(ErrorCode::MalformedFile, e->line, std::string(key) + ": '" + clip(e->value) + "' is not a finite number");
    if (!(v >= min && v <= max))
        return error(ErrorCode::MalformedFile, e->line,
                     std::string(key) + " = " + clip(e->value) + " is outside " + std::to_string(min) + ".." + std::to_string(max));
    out = v;
    return {};
}

Status RigHeader::numbers(std::string_view key, double* out, int n, bool required, double maxAbs) const {
    const HeaderEntry* e = find(key);
    if (!e) {
        if (required) return error(ErrorCode::MalformedFile, 0, "header lacks '# " + std::string(key) + "=...'");
        return {};
    }
    std::vector<std::string_view> fields;
    splitFields(e->value, fields);
    if (int(fields.size()) != n)
        return error(ErrorCode::MalformedFile, e->line,
                     std::string(key) + ": expected " + std::to_string(n) + " comma-separated numbers, got " + std::to_string(fields.size()));
    for (int i = 0; i < n; ++i) {
        double v = 0;
        if (!finiteNumber(fields[std::size_t(i)], v) || std::abs(v) > maxAbs)
            return error(ErrorCode::MalformedFile, e->line,
                         std::string(key) + ": '" + clip(fields[std::size_t(i)]) + "' is not a finite number of magnitude <= " +
                             std::to_string(maxAbs));
        out[i] = v;
    }
    return {};
}

Status RigHeader::rangeAndUnits(double& rangeMin, double& rangeMax, bool readRange) const {
    constexpr double kMaxRangeM = 1e4;
    if (readRange) {
        if (Status s = number("range_min_m", rangeMin, false, 0, kMaxRangeM); !s) return s;
        if (Status s = number("range_max_m", rangeMax, false, 0, kMaxRangeM); !s) return s;
    }
    if (!(rangeMin >= 0 && rangeMin < rangeMax && rangeMax <= kMaxRangeM))
        return error(ErrorCode::MalformedFile, 0,
                     "valid range interval " + std::to_string(rangeMin) + ".." + std::to_string(rangeMax) + " m is empty or outside 0..10000 m");
    if (const HeaderEntry* u = find("units"); u && u->value != "m,rad,s")
        return error(ErrorCode::UnsupportedFormat, u->line, "units '" + std::string(u->value.substr(0, 40)) + "' are not m,rad,s");
    return {};
}

void RigHeader::warnUnknown(const std::vector<std::string_view>& known, const TaskContext& ctx) const {
    std::string list;
    for (const HeaderEntry& e : entries_) {
        if (std::find(known.begin(), known.end(), e.key) != known.end()) continue;
        list.append(list.empty() ? "" : ", ").append(clip(e.key));
    }
    if (!list.empty())
        ctx.warn(std::string(reader_) + ": " + file_.filename().string() + ": ignoring unknown header keys: " + list);
}

void splitFields(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t begin = 0;
    for (;;) {
        const std::size_t comma = line.find(',', begin);
        out.push_back(trim(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin)));
        if (comma == std::string_view::npos) break;
        begin = comma + 1;
    }
}

bool finiteNumber(std::string_view field, double& out) {
    return detail::TextScanner::toDouble(field, out) && std::isfinite(out);
}

void RowTally::bad(std::size_t line, std::string why) {
    if (bad_ == 0) {
        firstBadLine_ = line;
        firstWhy_ = std::move(why);
    }
    ++bad_;
}

Status RowTally::finish(const RigHeader& header, const TaskContext& ctx, std::string_view rowNoun) const {
    const std::size_t total = good_ + bad_;
    if (good_ == 0 && bad_ == 0)
        return header.error(ErrorCode::MalformedFile, 0, "no " + std::string(rowNoun) + " rows after the header");
    if (good_ == 0 || bad_ * 2 > total)
        return header.error(ErrorCode::MalformedFile, firstBadLine_,
                            firstWhy_ + " (" + std::to_string(bad_) + " of " + std::to_string(total) + " rows are malformed)");
    if (bad_ > 0)
        ctx.warn(std::string(header.reader()) + ": " + header.file().filename().string() + ": skipped " + std::to_string(bad_) +
                 " malformed row" + (bad_ == 1 ? "" : "s") + " of " + std::to_string(total) + ", the first at line " +
                 std::to_string(firstBadLine_) + ": " + firstWhy_);
    return {};
}

} // namespace scantag::io::rig
