#include "core/rfid/InventoryPositions.h"

#include "core/base/FileIO.h"
#include "core/rfid/CsvCells.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace scantag::rfid {

namespace {

using detail::trimBlanks;

// A small named-column table: the header names the columns (any order), every row has as many
// cells; `required` columns must exist and be filled, optional ones may be missing or empty.
struct Table {
    std::vector<std::string> header;
    std::vector<std::pair<std::size_t, std::vector<std::string>>> rows; // line number, cells
};

Result<Table> readTable(std::string_view text, const std::string& where) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    Table t;
    std::size_t pos = 0, lineNo = 0;
    bool haveHeader = false;
    std::vector<std::string> cells;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string_view trimmed = trimBlanks(line);
        if (trimmed.empty() || trimmed.front() == '#') continue;
        int bad = 0;
        if (auto problem = detail::splitCsvRow(line, cells, bad))
            return makeError(ErrorCode::MalformedFile,
                             where + "line " + std::to_string(lineNo) + ", column " + std::to_string(bad) + ": " + *problem);
        for (auto& c : cells) c = std::string(trimBlanks(c));
        if (!haveHeader) {
            t.header = cells;
            haveHeader = true;
            continue;
        }
        if (cells.size() != t.header.size())
            return makeError(ErrorCode::MalformedFile, where + "line " + std::to_string(lineNo) + ": expected " +
                                                           std::to_string(t.header.size()) + " cells, found " +
                                                           std::to_string(cells.size()));
        t.rows.emplace_back(lineNo, cells);
    }
    if (!haveHeader) return makeError(ErrorCode::MalformedFile, where + "empty file (no header)");
    return t;
}

std::optional<std::size_t> column(const Table& t, std::string_view name) {
    for (std::size_t i = 0; i < t.header.size(); ++i)
        if (t.header[i] == name) return i;
    return std::nullopt;
}

Error cellError(const std::string& where, std::size_t line, std::size_t col, std::string_view name, const std::string& why) {
    return makeError(ErrorCode::MalformedFile, where + "line " + std::to_string(line) + ", column " +
                                                   std::to_string(col + 1) + " (" + std::string(name) + "): " + why);
}

Result<std::string> readText(const std::filesystem::path& file, std::string_view who) {
    auto bytes = readWholeFile(file, who);
    if (!bytes) return bytes.error();
    return std::string(bytes->view());
}

// A finite number in a named column; `fallback` when the column is optional and missing or empty.
Status number(const Table& t, const std::vector<std::string>& row, std::size_t line, std::string_view name,
              const std::string& where, bool required, double& out) {
    const auto c = column(t, name);
    if (!c || row[*c].empty()) {
        if (required) return c ? cellError(where, line, *c, name, "is empty") : makeError(ErrorCode::MalformedFile, where + "no column '" + std::string(name) + "'");
        return {};
    }
    double v = 0;
    if (!detail::parseDouble(row[*c], v) || !std::isfinite(v))
        return cellError(where, line, *c, name, "'" + row[*c] + "' is not a finite number");
    out = v;
    return {};
}

Status requireColumns(const Table& t, std::initializer_list<std::string_view> names, const std::string& where) {
    for (auto n : names)
        if (!column(t, n)) return makeError(ErrorCode::MalformedFile, where + "line 1: the header has no '" + std::string(n) + "' column");
    return {};
}

} // namespace

Result<std::vector<Pose2D>> parsePoseLog(std::string_view text, std::string_view source) {
    const std::string where = "pose log: " + std::string(source) + ": ";
    auto t = readTable(text, where);
    if (!t) return t.error();
    if (auto st = requireColumns(*t, {"time_s", "x_m", "y_m", "heading_deg"}, where); !st) return st.error();
    std::vector<Pose2D> out;
    out.reserve(t->rows.size());
    for (const auto& [line, row] : t->rows) {
        Pose2D p;
        double headingDeg = 0;
        for (auto [name, slot] : {std::pair<std::string_view, double*>{"time_s", &p.tS}, {"x_m", &p.xM}, {"y_m", &p.yM},
                                  {"heading_deg", &headingDeg}})
            if (auto st = number(*t, row, line, name, where, true, *slot); !st) return st.error();
        // fmod first: a finite heading as large as 1e308 deg overflowed to an infinite angle.
        p.thetaRad = std::fmod(headingDeg, 360.0) * std::numbers::pi / 180.0;
        if (!out.empty() && !(p.tS > out.back().tS))
            return cellError(where, line, *column(*t, "time_s"), "time_s", "times must increase (previous row: " +
                                                                              detail::shortestDouble(out.back().tS) + ")");
        out.push_back(p);
    }
    if (out.size() < 2) return makeError(ErrorCode::MalformedFile, where + "needs at least 2 poses, found " + std::to_string(out.size()));
    return out;
}

Result<std::vector<Pose2D>> readPoseLog(const std::filesystem::path& file) {
    auto text = readText(file, "pose log");
    if (!text) return text.error();
    return parsePoseLog(*text, file.string());
}

Result<std::vector<AntennaMount>> parseAntennaConfig(std::string_view text, std::string_view source) {
    const std::string where = "antenna config: " + std::string(source) + ": ";
    auto t = readTable(text, where);
    if (!t) return t.error();
    if (auto st = requireColumns(*t, {"antenna", "side", "height_m"}, where); !st) return st.error();
    std::vector<AntennaMount> out;
    std::set<int> ids;
    for (const auto& [line, row] : t->rows) {
        AntennaMount a;
        const std::size_t ca = *column(*t, "antenna"), cs = *column(*t, "side");
        long long id = 0;
        if (!detail::parseInt64(row[ca], id) || id < 1 || id > 65535)
            return cellError(where, line, ca, "antenna", "'" + row[ca] + "' is not an antenna id (1..65535)");
        a.antenna = int(id);
        if (!ids.insert(a.antenna).second) return cellError(where, line, ca, "antenna", "antenna " + row[ca] + " is listed twice");
        if (row[cs] == "left") a.side = AntennaSide::Left;
        else if (row[cs] == "right") a.side = AntennaSide::Right;
        else return cellError(where, line, cs, "side", "'" + row[cs] + "' is not a side (left or right)");
        if (auto st = number(*t, row, line, "height_m", where, true, a.heightM); !st) return st.error();
        for (auto [name, slot] : {std::pair<std::string_view, double*>{"offset_m", &a.offsetM}, {"forward_m", &a.forwardM},
                                  {"range_m", &a.rangeM}})
            if (auto st = number(*t, row, line, name, where, false, *slot); !st) return st.error();
        if (a.offsetM < 0) return cellError(where, line, *column(*t, "offset_m"), "offset_m", "must be >= 0 (the side gives the direction)");
        if (a.rangeM < 0) return cellError(where, line, *column(*t, "range_m"), "range_m", "must be >= 0");
        out.push_back(a);
    }
    if (out.empty()) return makeError(ErrorCode::MalformedFile, where + "no antennas");
    return out;
}

Result<std::vector<AntennaMount>> readAntennaConfig(const std::filesystem::path& file) {
    auto text = readText(file, "antenna config");
    if (!text) return text.error();
    return parseAntennaConfig(*text, file.string());
}

Result<PositionResult> estimatePositions(const std::vector<TagRead>& reads, const RobotTrack& track) {
    if (track.poses.size() < 2)
        return makeError(ErrorCode::InvalidArgument, "inventory positions: the pose log needs at least 2 poses");
    for (std::size_t i = 1; i < track.poses.size(); ++i)
        if (!(track.poses[i].tS > track.poses[i - 1].tS))
            return makeError(ErrorCode::InvalidArgument, "inventory positions: pose times must increase");
    std::map<int, const AntennaMount*> mounts;
    for (const auto& a : track.antennas)
        if (!mounts.emplace(a.antenna, &a).second)
            return makeError(ErrorCode::InvalidArgument, "inventory positions: antenna " + std::to_string(a.antenna) + " is configured twice");
    if (!std::isfinite(track.timeOffsetS))
        return makeError(ErrorCode::InvalidArgument, "inventory positions: the time offset must be finite");

    struct Acc {
        Eigen::Vector3d sumPower = Eigen::Vector3d::Zero(), sumCount = Eigen::Vector3d::Zero();
        double power = 0, counts = 0;
        bool allRssi = true;
        int used = 0, unused = 0;
    };
    std::map<std::string, Acc> acc;
    std::vector<std::string> order; // first-read order, for stable problem messages
    for (const TagRead& r : reads) {
        auto [it, fresh] = acc.try_emplace(r.epc);
        if (fresh) order.push_back(r.epc);
        Acc& a = it->second;
        const auto mount = r.antenna ? mounts.find(*r.antenna) : mounts.end();
        const auto pose = r.firstUs ? interpolatePose(track.poses, double(*r.firstUs) * 1e-6 + track.timeOffsetS) : std::nullopt;
        if (mount == mounts.end() || !pose) {
            ++a.unused;
            continue;
        }
        const AntennaMount& m = *mount->second;
        const double sign = m.side == AntennaSide::Left ? 1.0 : -1.0;
        const double c = std::cos(pose->thetaRad), s = std::sin(pose->thetaRad);
        // Robot frame: x forward, y to the left. The antenna faces straight out of its side.
        const double lateral = sign * (m.offsetM + m.rangeM);
        const Eigen::Vector3d candidate(pose->xM + c * m.forwardM - s * lateral, pose->yM + s * m.forwardM + c * lateral,
                                        m.heightM);
        const double n = double(r.count);
        a.sumCount += n * candidate;
        a.counts += n;
        if (r.rssiDbm) {
            const double w = n * std::pow(10.0, *r.rssiDbm / 10.0);
            a.sumPower += w * candidate;
            a.power += w;
        } else {
            a.allRssi = false;
        }
        ++a.used;
    }
    PositionResult out;
    for (const std::string& epc : order) {
        const Acc& a = acc.at(epc);
        if (a.used == 0) {
            out.problems.push_back("EPC " + epc + ": none of its " + std::to_string(a.unused) +
                                   " reads has a time inside the pose log and a configured antenna; no position");
            continue;
        }
        PositionEstimate e;
        // Power weights need every read's RSSI and a sum that did not underflow.
        e.position = a.allRssi && a.power > 0 ? Eigen::Vector3d(a.sumPower / a.power) : Eigen::Vector3d(a.sumCount / a.counts);
        e.readsUsed = a.used;
        e.readsUnused = a.unused;
        out.byEpc.emplace(epc, e);
    }
    return out;
}

} // namespace scantag::rfid
