#pragma once
// Private to the PCD reader: the parsed header. Sizes and counts are validated here so the data
// decoders can trust field offsets and the record stride (but not the point count against the
// bytes present: that depends on the encoding and is checked by the decoders).
#include "core/base/Result.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io::pcd {

inline constexpr std::string_view kPcdReader = "PCD reader";

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

struct PcdField {
    std::string name;   // lower-cased
    char type = 'F';    // 'F', 'U' or 'I'
    int size = 4;       // bytes per element: 1, 2, 4 or 8
    int count = 1;      // elements per point
    std::size_t offset = 0; // bytes from the start of a packed record
    std::size_t bytes() const { return std::size_t(size) * std::size_t(count); }
};

struct PcdHeader {
    std::vector<PcdField> fields;
    std::uint64_t width = 0, height = 1, points = 0;
    std::array<double, 7> viewpoint{0, 0, 0, 1, 0, 0, 0}; // tx ty tz qw qx qy qz
    PcdEncoding encoding = PcdEncoding::Ascii;
    std::size_t recordBytes = 0;   // sum of field bytes
    std::size_t tokensPerPoint = 0; // sum of counts (ASCII)
    std::size_t dataOffset = 0;    // first byte after the DATA line's '\n'
    std::size_t dataLine = 0;      // 1-based line number of the first data line
    std::size_t fieldsLine = 0, pointsLine = 0, viewpointLine = 0;

    int find(std::string_view lowerName) const;
};

// Parses up to and including the DATA line. MalformedFile naming the line for anything that is not
// a PCD header; UnsupportedFormat for a type/size pair we do not decode.
Result<PcdHeader> parsePcdHeader(std::string_view bytes, const std::filesystem::path& file);

} // namespace scantag::io::pcd
