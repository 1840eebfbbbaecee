#include "core/rfid/ReaderCsv.h"

#include "core/rfid/CsvCells.h"
#include "core/rfid/HexBytes.h"
#include "core/rfid/TagPayload.h"

#include <algorithm>
#include <array>
#include <limits>

namespace scantag::rfid {

namespace {

using detail::trimBlanks;

enum class Role { None, Epc, Rssi, Antenna, First, Last, Count, UserMemory };

// Header names with case, blanks and punctuation removed. Vendors spell the same column many ways
// (Impinj ItemTest "EPC", Speedway Connect "epc_hex", LLRP-derived "FirstSeenTimestampUTC", sllurp
// "PeakRSSI"), so matching is on this normal form; the list is the documented set.
std::string normalise(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (c >= 'A' && c <= 'Z') out += char(c - 'A' + 'a');
        else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) out += c;
    }
    return out;
}

Role roleOf(std::string_view header) {
    const std::string n = normalise(header);
    auto in = [&](std::initializer_list<std::string_view> names) {
        return std::find(names.begin(), names.end(), n) != names.end();
    };
    if (in({"epc", "epchex", "epc96", "tagid", "tag", "tagepc", "epcid", "epcdata", "epcvalue", "epccode"})) return Role::Epc;
    if (in({"rssi", "peakrssi", "rssidbm", "peakrssidbm", "peakrssiindbm", "rssiindbm", "signal", "signaldbm"}))
        return Role::Rssi;
    if (in({"antenna", "antennaport", "antennaid", "ant", "antport", "antennanumber", "port"})) return Role::Antenna;
    if (in({"count", "tagseencount", "readcount", "seencount", "reads", "numreads"})) return Role::Count;
    if (in({"usermemory", "user", "userdata", "userhex", "usermemoryhex", "userbank", "membank3", "userbankhex",
            "readdata"}))
        return Role::UserMemory;
    if (in({"timestamp", "time", "datetime", "firstseen", "timeutc", "timestamputc", "readtime"}) ||
        n.rfind("firstseen", 0) == 0 || n.rfind("timestamp", 0) == 0)
        return Role::First;
    if (n.rfind("lastseen", 0) == 0) return Role::Last;
    return Role::None;
}

// The separator the header line uses most; ',' on a tie or when it has none.
char chooseSeparator(std::string_view header) {
    const std::array<char, 3> seps{',', ';', '\t'};
    char best = ',';
    std::ptrdiff_t bestCount = 0;
    for (char s : seps) {
        const auto n = std::count(header.begin(), header.end(), s);
        if (n > bestCount) { best = s; bestCount = n; }
    }
    return best;
}

struct Layout {
    char sep = ',';
    std::size_t cells = 0;
    std::vector<std::size_t> epc; // every EPC-like column, in header order: the first non-empty one wins
    std::optional<std::size_t> rssi, antenna, first, last, count, userMemory;
};

Layout layoutOf(std::string_view header, std::vector<std::string>& cells, bool& splitOk) {
    Layout l;
    l.sep = chooseSeparator(header);
    int bad = 0;
    splitOk = !detail::splitCsvRow(header, cells, bad, l.sep).has_value();
    if (!splitOk) return l;
    l.cells = cells.size();
    for (std::size_t i = 0; i < cells.size(); ++i) {
        auto set = [&](std::optional<std::size_t>& slot) { if (!slot) slot = i; };
        switch (roleOf(cells[i])) {
        case Role::Epc: l.epc.push_back(i); break;
        case Role::Rssi: set(l.rssi); break;
        case Role::Antenna: set(l.antenna); break;
        case Role::First: set(l.first); break;
        case Role::Last: set(l.last); break;
        case Role::Count: set(l.count); break;
        case Role::UserMemory: set(l.userMemory); break;
        case Role::None: break;
        }
    }
    return l;
}

// Lines of text: BOM dropped, '\r' dropped, 1-based numbers.
struct LineCursor {
    std::string_view text;
    std::size_t pos = 0, lineNo = 0;
    explicit LineCursor(std::string_view t) : text(t) {
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    }
    bool next(std::string_view& line) {
        if (pos >= text.size()) return false;
        const std::size_t nl = text.find('\n', pos);
        line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        return true;
    }
};

bool skippable(std::string_view line) {
    const std::string_view t = trimBlanks(line);
    return t.empty() || t.front() == '#';
}

// The first non-blank, non-comment line, or nothing.
std::optional<std::string_view> headerLine(std::string_view text, std::size_t& lineNo) {
    LineCursor c(text);
    std::string_view line;
    while (c.next(line)) {
        if (skippable(line)) continue;
        lineNo = c.lineNo;
        return line;
    }
    return std::nullopt;
}

bool looksBinary(std::string_view head) {
    return std::any_of(head.begin(), head.end(), [](char ch) {
        const auto u = static_cast<unsigned char>(ch);
        return u == 0 || (u < 0x20 && ch != '\n' && ch != '\r' && ch != '\t');
    });
}

constexpr std::size_t kMaxEpcBytes = 62; // Gen2's EPC field: at most 496 bits

std::optional<std::string> parseEpc(std::string_view cell, std::string& epc) {
    auto bytes = parseHexBytes(cell, "EPC");
    if (!bytes) return bytes.error().message;
    if (bytes->empty()) return std::string("EPC is empty");
    if (bytes->size() % 2 != 0)
        return "EPC '" + std::string(cell) + "' is not a whole number of 16-bit words";
    if (bytes->size() > kMaxEpcBytes)
        return "EPC '" + std::string(cell.substr(0, 40)) + "...' is longer than 496 bits";
    epc = toHexString(*bytes);
    return std::nullopt;
}

// "−62,5" in a ';'-separated export is a decimal comma; anywhere else a comma is not a number.
bool parseNumberCell(std::string_view s, char sep, double& out) {
    if (sep != ',' && std::count(s.begin(), s.end(), ',') == 1 && s.find('.') == std::string_view::npos) {
        std::string t(s);
        std::replace(t.begin(), t.end(), ',', '.');
        return detail::parseDouble(t, out);
    }
    return detail::parseDouble(s, out);
}

std::optional<std::string> parseIntCell(std::string_view s, long long lo, long long hi, const char* what, int& out) {
    long long v = 0;
    if (!detail::parseInt64(s, v)) return std::string(what) + " '" + std::string(s) + "' is not an integer";
    if (v < lo || v > hi)
        return std::string(what) + " " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi);
    out = int(v);
    return std::nullopt;
}

// One row into a read, or the reason it is skipped; `r` is only meaningful without a reason.
std::optional<std::string> parseRow(const std::vector<std::string>& c, const Layout& l, TagRead& r) {
    std::string_view epcCell;
    for (std::size_t i : l.epc)
        if (!trimBlanks(c[i]).empty()) { epcCell = trimBlanks(c[i]); break; }
    if (epcCell.empty()) return std::string("no EPC");
    if (auto e = parseEpc(epcCell, r.epc)) return e;
    auto cell = [&](const std::optional<std::size_t>& col) {
        return col ? trimBlanks(c[*col]) : std::string_view();
    };
    if (auto s = cell(l.rssi); !s.empty()) {
        double v = 0;
        if (!parseNumberCell(s, l.sep, v)) return "RSSI '" + std::string(s) + "' is not a number";
        if (!(v >= -150.0 && v <= 50.0)) return "RSSI " + std::string(s) + " dBm is outside -150..50";
        r.rssiDbm = v;
    }
    if (auto s = cell(l.antenna); !s.empty()) {
        int a = 0;
        if (auto e = parseIntCell(s, 1, 65535, "antenna", a)) return e;
        r.antenna = a;
    }
    if (auto s = cell(l.count); !s.empty()) {
        if (auto e = parseIntCell(s, 1, 1'000'000'000, "count", r.count)) return e;
    }
    if (auto s = cell(l.first); !s.empty()) {
        auto t = parseReadTimeUs(s);
        if (!t) return "time: " + t.error().message;
        r.firstUs = *t;
    }
    if (auto s = cell(l.last); !s.empty()) {
        auto t = parseReadTimeUs(s);
        if (!t) return "last-seen time: " + t.error().message;
        r.lastUs = *t;
        if (r.firstUs && *r.firstUs > *t) return std::string("last-seen time is before the first-seen time");
    }
    if (auto s = cell(l.userMemory); !s.empty()) {
        auto bytes = parseHexBytes(s, "user memory");
        if (!bytes) return bytes.error().message;
        auto payload = decodeTagPayload(*bytes);
        if (!payload) return "user memory: " + payload.error().message;
        r.payload = std::move(*payload);
    }
    return std::nullopt;
}

std::string_view who(ReaderCsvMode mode) { return mode == ReaderCsvMode::Reads ? "reader CSV" : "user-memory log"; }

constexpr std::string_view kEpcNames = "EPC, Tag ID, epc_hex, EPC96, TagEPC";
constexpr std::string_view kUserNames = "UserMemory, User, UserData, user_hex, MemBank3, ReadData";

} // namespace

Result<ReadLog> parseReaderCsv(std::string_view text, const std::filesystem::path& file, ReaderCsvMode mode,
                               const TaskContext& ctx) {
    const std::string where = std::string(who(mode)) + ": " + file.string() + ": ";
    LineCursor cur(text);
    std::string_view line;
    std::vector<std::string> cells;
    std::optional<Layout> layout;
    ReadLog log;

    while (cur.next(line)) {
        if ((cur.lineNo & 4095) == 0) {
            if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, where + "cancelled");
            ctx.report(double(cur.pos) / double(std::max<std::size_t>(1, cur.text.size())));
        }
        if (skippable(line)) continue;
        const std::string ln = "line " + std::to_string(cur.lineNo);
        if (!layout) {
            bool ok = false;
            Layout l = layoutOf(line, cells, ok);
            if (!ok) return makeError(ErrorCode::MalformedFile, where + ln + ": the header line has broken quoting");
            if (l.epc.empty())
                return makeError(ErrorCode::MalformedFile, where + ln + ": no EPC column in the header (expected one of " +
                                                               std::string(kEpcNames) + ")");
            if (mode == ReaderCsvMode::UserMemory && !l.userMemory)
                return makeError(ErrorCode::MalformedFile, where + ln + ": no user-memory column in the header (expected one of " +
                                                               std::string(kUserNames) + ")");
            layout = l;
            continue;
        }

        auto skip = [&](std::string problem) {
            log.skipped.push_back(ReadProblem{file.string(), cur.lineNo, -1, std::move(problem)});
        };
        int bad = 0;
        if (auto problem = detail::splitCsvRow(line, cells, bad, layout->sep)) {
            skip("cell " + std::to_string(bad) + ": " + *problem);
            continue;
        }
        // Some exporters end every row with a separator: extra cells are fine while they are empty.
        while (cells.size() > layout->cells && trimBlanks(cells.back()).empty()) cells.pop_back();
        if (cells.size() != layout->cells) {
            skip("expected " + std::to_string(layout->cells) + " cells, found " + std::to_string(cells.size()));
            continue;
        }
        TagRead r;
        if (auto problem = parseRow(cells, *layout, r)) {
            skip(*problem);
            continue;
        }
        r.line = cur.lineNo;
        log.reads.push_back(std::move(r));
    }
    if (!layout) return makeError(ErrorCode::MalformedFile, where + "no header line");
    ctx.report(1.0);
    return log;
}

double readerCsvConfidence(const std::filesystem::path& /*file*/, std::string_view head, ReaderCsvMode mode) {
    if (looksBinary(head)) return 0;
    std::size_t lineNo = 0;
    const auto header = headerLine(head, lineNo);
    if (!header) return 0;
    std::vector<std::string> cells;
    bool ok = false;
    const Layout l = layoutOf(*header, cells, ok);
    if (!ok || l.epc.empty()) return 0;
    if (mode == ReaderCsvMode::UserMemory) return l.userMemory ? 0.95 : 0;
    return l.userMemory ? 0.6 : 0.9;
}

namespace {


// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t daysFromCivil(int y, int m, int d) {
    y -= m <= 2;
    const int era = (y >= 0 ? y : y - 399) / 400;
    const int yoe = y - era * 400;
    const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return std::int64_t(era) * 146097 + doe - 719468;
}

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

// Reads exactly n digits at s[i..], advancing i.
bool digits(std::string_view s, std::size_t& i, int n, int& out) {
    if (i + std::size_t(n) > s.size()) return false;
    out = 0;
    for (int k = 0; k < n; ++k) {
        const char c = s[i + std::size_t(k)];
        if (c < '0' || c > '9') return false;
        out = out * 10 + (c - '0');
    }
    i += std::size_t(n);
    return true;
}

Error timeError(std::string_view text, std::string_view why) {
    return makeError(ErrorCode::MalformedFile, "'" + std::string(text.substr(0, 40)) + "' " + std::string(why));
}

Result<std::int64_t> parseIso(std::string_view s) {
    std::size_t i = 0;
    int y, mo, d, h, mi, sec = 0;
    if (!digits(s, i, 4, y) || i >= s.size() || s[i++] != '-' || !digits(s, i, 2, mo) || i >= s.size() ||
        s[i++] != '-' || !digits(s, i, 2, d))
        return timeError(s, "is not an ISO 8601 date (YYYY-MM-DD)");
    if (i >= s.size() || (s[i] != 'T' && s[i] != 't' && s[i] != ' '))
        return timeError(s, "has a date but no time (expected YYYY-MM-DDThh:mm:ss)");
    ++i;
    if (!digits(s, i, 2, h) || i >= s.size() || s[i++] != ':' || !digits(s, i, 2, mi))
        return timeError(s, "has no hh:mm time");
    std::int64_t fracUs = 0;
    if (i < s.size() && s[i] == ':') {
        ++i;
        if (!digits(s, i, 2, sec)) return timeError(s, "has no seconds after ':'");
        if (i < s.size() && (s[i] == '.' || s[i] == ',')) {
            ++i;
            int n = 0;
            std::int64_t scale = 100000;
            while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
                if (n < 6) fracUs += (s[i] - '0') * scale;
                scale /= 10;
                ++i;
                if (++n > 9) return timeError(s, "has more than 9 fraction digits");
            }
            if (n == 0) return timeError(s, "has a decimal point without digits");
        }
    }
    int zoneMin = 0;
    if (i < s.size()) {
        if (s[i] == 'Z' || s[i] == 'z') {
            ++i;
        } else if (s[i] == '+' || s[i] == '-') {
            const int sign = s[i++] == '-' ? -1 : 1;
            int zh = 0, zm = 0;
            if (!digits(s, i, 2, zh)) return timeError(s, "has a bad zone offset");
            if (i < s.size() && s[i] == ':') ++i;
            if (i < s.size() && !digits(s, i, 2, zm)) return timeError(s, "has a bad zone offset");
            if (zh > 23 || zm > 59) return timeError(s, "has a zone offset out of range");
            zoneMin = sign * (zh * 60 + zm);
        }
    }
    if (i != s.size()) return timeError(s, "has text after the time");
    static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (y < 1900 || mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] + (mo == 2 && leap(y)) || h > 23 || mi > 59 ||
        sec > 60)
        return timeError(s, "is not a valid date and time (years 1900..9999)");
    const std::int64_t secs = daysFromCivil(y, mo, d) * 86400 + h * 3600 + mi * 60 + sec - zoneMin * 60;
    return secs * 1'000'000 + fracUs;
}

Result<std::int64_t> parseEpochNumber(std::string_view s) {
    std::string_view intPart = s, frac;
    if (const auto dot = s.find('.'); dot != std::string_view::npos) {
        intPart = s.substr(0, dot);
        frac = s.substr(dot + 1);
        if (frac.empty()) return timeError(s, "has a decimal point without digits");
    }
    if (!intPart.empty() && intPart.front() == '+') intPart.remove_prefix(1);
    if (intPart.empty() || intPart.size() > 17) return timeError(s, "is not a time (ISO 8601 or epoch s/ms/µs)");
    std::int64_t whole = 0;
    for (char c : intPart) {
        if (c < '0' || c > '9') return timeError(s, "is not a time (ISO 8601 or epoch s/ms/µs)");
        whole = whole * 10 + (c - '0');
    }
    for (char c : frac)
        if (c < '0' || c > '9') return timeError(s, "is not a time (ISO 8601 or epoch s/ms/µs)");
    // The unit follows from the size: a seconds count reaches 1e11 only in the year 5138, a
    // milliseconds count 1e14 in 5138 too, so the ranges cannot be confused for real clocks.
    std::int64_t unitUs;
    if (whole < 100'000'000'000LL) unitUs = 1'000'000;
    else if (whole < 100'000'000'000'000LL) unitUs = 1'000;
    else if (whole < 100'000'000'000'000'000LL) unitUs = 1;
    else return timeError(s, "is too large for an epoch time in s, ms or µs");
    std::int64_t fracUs = 0, scale = unitUs / 10;
    for (char c : frac) {
        if (scale == 0) break; // below a microsecond: truncated
        fracUs += (c - '0') * scale;
        scale /= 10;
    }
    return whole * unitUs + fracUs;
}

} // namespace

Result<std::int64_t> parseReadTimeUs(std::string_view text) {
    const std::string_view s = trimBlanks(text);
    if (s.empty()) return timeError(s, "is empty");
    if (s.size() >= 5 && s[4] == '-') return parseIso(s);
    return parseEpochNumber(s);
}

} // namespace scantag::rfid
