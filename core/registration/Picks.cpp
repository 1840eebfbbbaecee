#include "core/registration/Picks.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace scantag::registration {

namespace {
std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    for (char c : line) {
        if (c == ',') { out.push_back(cell); cell.clear(); }
        else if (c != '\r') cell.push_back(c);
    }
    out.push_back(cell);
    for (auto& s : out) { // trim blanks so hand-edited files still parse
        const auto b = s.find_first_not_of(" \t");
        const auto e = s.find_last_not_of(" \t");
        s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }
    return out;
}
} // namespace

Result<std::vector<Pick>> parsePicksCsv(const std::string& text, const std::string& subject) {
    std::istringstream in(text);
    std::string line;
    std::size_t lineNo = 0;
    auto bad = [&](const std::string& what) {
        return makeError(ErrorCode::MalformedFile, "picks reader: " + subject + ": line " + std::to_string(lineNo) + ": " + what);
    };
    bool header = false;
    enum class Layout { TargetFirst, ScanFirst, Cell } layout = Layout::TargetFirst;
    std::vector<Pick> picks;
    std::set<std::pair<std::string, std::string>> seen;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
        auto cells = splitCsvLine(line);
        if (!header) {
            if (cells == std::vector<std::string>{"target", "scan", "x_m", "y_m", "z_m"}) layout = Layout::TargetFirst;
            else if (cells == std::vector<std::string>{"scan", "target", "x", "y", "z"}) layout = Layout::ScanFirst;
            else if (cells == std::vector<std::string>{"scan", "target", "row", "col"}) layout = Layout::Cell;
            else return bad("expected header 'target,scan,x_m,y_m,z_m', 'scan,target,x,y,z' or 'scan,target,row,col'");
            header = true;
            continue;
        }
        const std::size_t want = layout == Layout::Cell ? 4 : 5;
        if (cells.size() != want) return bad("expected " + std::to_string(want) + " cells, got " + std::to_string(cells.size()));
        if (cells[0].empty() || cells[1].empty()) return bad("empty target or scan name");
        Pick p = layout == Layout::TargetFirst ? Pick{cells[0], cells[1], {}} : Pick{cells[1], cells[0], {}};
        if (layout == Layout::Cell) {
            for (int k = 0; k < 2; ++k) {
                const std::string& c = cells[std::size_t(2 + k)];
                int v = 0;
                auto r = std::from_chars(c.data(), c.data() + c.size(), v);
                if (r.ec != std::errc() || r.ptr != c.data() + c.size() || v < 0)
                    return bad("'" + c + "' is not a grid index (a whole number >= 0)");
                (k == 0 ? p.row : p.col) = v;
            }
        } else {
            for (int k = 0; k < 3; ++k) {
                const std::string& c = cells[std::size_t(2 + k)];
                double v = 0;
                auto r = std::from_chars(c.data(), c.data() + c.size(), v);
                if (r.ec != std::errc() || r.ptr != c.data() + c.size() || !std::isfinite(v))
                    return bad("'" + c + "' is not a number");
                p.local[k] = v;
            }
        }
        if (!seen.insert({p.target, p.scan}).second) return bad("target " + p.target + " picked twice in scan " + p.scan);
        picks.push_back(std::move(p));
    }
    if (!header) return makeError(ErrorCode::MalformedFile, "picks reader: " + subject + ": empty file (no header)");
    return picks;
}

Result<std::vector<Pick>> readPicksCsv(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return makeError(ErrorCode::NotFound, "picks reader: " + file.string() + ": cannot open");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parsePicksCsv(ss.str(), file.string());
}

} // namespace scantag::registration
