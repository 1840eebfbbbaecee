#pragma once
// Private to the ASCII point reader: what the first lines of a point table say about the rest
// (separator, count line, header, which column is what). The rules are stated in core/io/AsciiIO.h.
#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace scantag::io::ascii {

inline constexpr std::string_view kAsciiReader = "ASCII point reader";

enum Column { CX, CY, CZ, CI, CR, CG, CB, CNX, CNY, CNZ, kColumnRoles };

struct AsciiLayout {
    char separator = ' ';      // ';', ',' or ' ' (blanks only)
    int columns = 0;           // numbers on every data line
    int column[kColumnRoles] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1}; // 0-based column of each role, -1 absent
    int neededColumns = 0;     // 1 + the largest role column: values past it are not kept
    bool countLine = false;    // PTS first line
    std::uint64_t declaredCount = 0;
    std::size_t headerLine = 0; // 1-based, 0 when there is none
    std::size_t dataOffset = 0; // first byte after the header / count line
    std::size_t dataLine = 1;   // line number at dataOffset
    double firstPoint[3] = {0, 0, 0}; // x y z of the first valid data line, for the origin

    bool has(Column c) const { return column[c] >= 0; }
    bool hasRgb() const { return has(CR) && has(CG) && has(CB); }
    bool hasNormals() const { return has(CNX) && has(CNY) && has(CNZ); }
};

// MalformedFile naming the line when the text is no point table (empty, fewer than 3 columns,
// header without x y z or with a duplicate, no numeric line near the top).
Result<AsciiLayout> detectAsciiLayout(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx);

} // namespace scantag::io::ascii
