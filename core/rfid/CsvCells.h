#pragma once
// Private to core/rfid: one CSV row split into cells and cells joined back, RFC 4180 style but one
// physical line per row (tag tables never hold line breaks inside a cell). Numbers are written with
// the shortest text that reads back to the same double, and read with from_chars, so nothing
// depends on the locale.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::rfid::detail {

// Splits `line` (no '\n'; a trailing '\r' is dropped) at `sep` (',' unless told). A cell that starts with '"' is
// quoted: "" stands for one quote and the closing quote must end the cell. Returns the problem on
// malformed quoting (the cell number, 1-based, is in `badCell`).
std::optional<std::string> splitCsvRow(std::string_view line, std::vector<std::string>& cells, int& badCell,
                                       char sep = ',');

// The cell as written: quoted when it holds a comma or quote, or begins or ends with a blank.
std::string quoteCsvCell(std::string_view cell);

// Shortest round-trip decimal (std::to_chars); "-0" stays "-0".
std::string shortestDouble(double v);

// Whole-cell parses; false on anything else (no blanks, no trailing text). A leading '+' is accepted.
bool parseDouble(std::string_view s, double& out);
bool parseInt64(std::string_view s, long long& out);

// s without leading and trailing blanks (space, tab).
std::string_view trimBlanks(std::string_view s);

} // namespace scantag::rfid::detail
