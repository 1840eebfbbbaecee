#include "core/rfid/TagTableCsv.h"

#include "core/base/FileIO.h"
#include "core/rfid/CsvCells.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace scantag::rfid {

namespace {

using detail::parseDouble;
using detail::parseInt64;
using detail::trimBlanks;

// Column indices of the canonical header.
enum Col : int {
    cEpc, cElement, cKind, cLength, cWidth, cHeight, cDepth, cArea, cVolume, cLegLength, cLegSep, cOpenings,
    cColour, cX, cY, cZ, cLabel, cRssi, cAntenna, cReadCount, cCount
};
constexpr std::string_view kColNames[cCount] = {
    "epc", "element", "kind", "length_m", "width_m", "height_m", "depth_m", "area_m2", "volume_m3", "leg_length_m",
    "leg_separation_m", "openings", "colour", "x", "y", "z", "label", "rssi_dbm", "antenna", "read_count"};

int columnIndex(std::string_view name) {
    for (int i = 0; i < cCount; ++i)
        if (kColNames[i] == name) return i;
    return 0;
}

struct RowError {
    int column; // 0-based
    std::string problem;
};

std::optional<RowError> parseInt(const std::string& cell, int col, std::optional<int>& out) {
    const std::string_view s = trimBlanks(cell);
    if (s.empty()) return std::nullopt;
    long long v = 0;
    if (!parseInt64(s, v) || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        return RowError{col, "'" + std::string(s) + "' is not an integer"};
    out = int(v);
    return std::nullopt;
}

std::optional<RowError> parseNumber(const std::string& cell, int col, std::optional<double>& out) {
    const std::string_view s = trimBlanks(cell);
    if (s.empty()) return std::nullopt;
    double v = 0;
    if (!parseDouble(s, v)) return RowError{col, "'" + std::string(s) + "' is not a number"};
    out = v;
    return std::nullopt;
}

std::optional<RowError> parseRow(const std::vector<std::string>& c, TagRecord& t) {
    std::string epc(trimBlanks(c[cEpc]));
    if (epc.empty()) return RowError{cEpc, "every tag needs an EPC"};
    for (char& ch : epc)
        if (ch >= 'A' && ch <= 'F') ch = char(ch - 'A' + 'a');
    t.epc = epc;
    const std::string_view el = trimBlanks(c[cElement]);
    const auto element = parseElement(el);
    if (!element) return RowError{cElement, "'" + std::string(el) + "' is not an element (wall, floor, ceiling, "
                                                                     "opening, molding, column, table, wardrobe, chair, sofa)"};
    t.element = *element;
    const std::string_view kd = trimBlanks(c[cKind]);
    const auto kind = parseKind(kd);
    if (!kind) return RowError{cKind, "'" + std::string(kd) + "' is not a kind"};
    t.kind = *kind;
    for (int i = 0; i < kFieldCount - 1; ++i)
        if (auto e = parseNumber(c[std::size_t(cLength + i)], cLength + i, t.dimension(Field(i)))) return e;
    if (auto e = parseInt(c[cOpenings], cOpenings, t.openings)) return e;
    const std::string_view colour = trimBlanks(c[cColour]);
    if (!colour.empty()) {
        t.colour = parseHexColour(colour);
        if (!t.colour) return RowError{cColour, "'" + std::string(colour) + "' is not a #rrggbb colour"};
    }
    std::optional<double> xyz[3];
    for (int i = 0; i < 3; ++i)
        if (auto e = parseNumber(c[std::size_t(cX + i)], cX + i, xyz[i])) return e;
    const int given = int(xyz[0].has_value()) + int(xyz[1].has_value()) + int(xyz[2].has_value());
    if (given == 3) t.position = Eigen::Vector3d(*xyz[0], *xyz[1], *xyz[2]);
    else if (given != 0)
        for (int i = 0; i < 3; ++i)
            if (!xyz[i]) return RowError{cX + i, "x, y and z are given together or not at all"};
    t.label = c[cLabel];
    if (auto e = parseNumber(c[cRssi], cRssi, t.rssiDbm)) return e;
    if (auto e = parseInt(c[cAntenna], cAntenna, t.antenna)) return e;
    if (auto e = parseInt(c[cReadCount], cReadCount, t.readCount)) return e;
    if (auto issue = validateTag(t)) return RowError{columnIndex(issue->column), issue->problem};
    return std::nullopt;
}

std::string optNumber(const std::optional<double>& v) { return v ? detail::shortestDouble(*v) : std::string(); }
std::string optInt(const std::optional<int>& v) { return v ? std::to_string(*v) : std::string(); }

} // namespace

Result<std::vector<TagRecord>> parseTagTable(std::string_view text, std::string_view source) {
    const std::string where = "tag table: " + std::string(source) + ": ";
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<TagRecord> tags;
    std::unordered_map<std::string, std::size_t> lineOfEpc;
    std::vector<std::string> cells;
    std::size_t lineNo = 0, pos = 0;
    bool sawHeader = false;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string ln = "line " + std::to_string(lineNo);
        if (!sawHeader) {
            if (line != kTagTableHeader)
                return makeError(ErrorCode::MalformedFile,
                                 where + ln + ": header is not the canonical tag header (" + std::string(kTagTableHeader) + ")");
            sawHeader = true;
            continue;
        }
        if (trimBlanks(line).empty()) continue;
        int badCell = 0;
        if (auto problem = detail::splitCsvRow(line, cells, badCell))
            return makeError(ErrorCode::MalformedFile, where + ln + ", column " + std::to_string(badCell) + ": " + *problem);
        if (cells.size() != std::size_t(cCount))
            return makeError(ErrorCode::MalformedFile, where + ln + ": expected " + std::to_string(int(cCount)) +
                                                           " cells, found " + std::to_string(cells.size()));
        TagRecord t;
        if (auto e = parseRow(cells, t))
            return makeError(ErrorCode::MalformedFile, where + ln + ", column " + std::to_string(e->column + 1) + " (" +
                                                           std::string(kColNames[e->column]) + "): " + e->problem);
        if (auto [it, fresh] = lineOfEpc.emplace(t.epc, lineNo); !fresh)
            return makeError(ErrorCode::MalformedFile, where + ln + ", column 1 (epc): EPC " + t.epc +
                                                           " already used on line " + std::to_string(it->second));
        tags.push_back(std::move(t));
    }
    if (!sawHeader) return makeError(ErrorCode::MalformedFile, where + "empty file (no header)");
    return tags;
}

Result<std::vector<TagRecord>> readTagTable(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return makeError(ErrorCode::NotFound, "tag table: " + file.string() + ": cannot open");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) return makeError(ErrorCode::IoError, "tag table: " + file.string() + ": read failed");
    return parseTagTable(ss.str(), file.string());
}

Result<std::string> formatTagTable(std::span<const TagRecord> tags) {
    std::string out(kTagTableHeader);
    out += '\n';
    for (std::size_t i = 0; i < tags.size(); ++i) {
        const TagRecord& t = tags[i];
        const std::string row = "tag table writer: record " + std::to_string(i + 1) + " (epc '" + t.epc + "'): ";
        if (t.epc.empty()) return makeError(ErrorCode::InvalidArgument, row + "epc: every tag needs an EPC");
        if (auto issue = validateTag(t)) return makeError(ErrorCode::InvalidArgument, row + issue->column + ": " + issue->problem);
        std::string epc = t.epc;
        for (char& ch : epc)
            if (ch >= 'A' && ch <= 'F') ch = char(ch - 'A' + 'a');
        out += epc + ',' + std::string(toString(t.element)) + ',' + std::string(toString(t.kind));
        for (int f = 0; f < kFieldCount - 1; ++f) out += ',' + optNumber(t.dimension(Field(f)));
        out += ',' + optInt(t.openings);
        out += ',' + (t.colour ? toHex(*t.colour) : std::string());
        for (int k = 0; k < 3; ++k) out += ',' + (t.position ? detail::shortestDouble((*t.position)[k]) : std::string());
        out += ',' + detail::quoteCsvCell(t.label);
        out += ',' + optNumber(t.rssiDbm) + ',' + optInt(t.antenna) + ',' + optInt(t.readCount) + '\n';
    }
    return out;
}

Status writeTagTable(const std::filesystem::path& file, std::span<const TagRecord> tags) {
    auto text = formatTagTable(tags);
    if (!text) return text.error();
    return writeWholeFile(file, *text, "tag table writer");
}

} // namespace scantag::rfid
