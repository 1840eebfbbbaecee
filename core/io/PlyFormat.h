#pragma once
// Private to core/io: the PLY header model shared by the PLY reader and writer.
#include "core/base/Result.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io::detail {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::size_t plyTypeBytes(PlyType t);
bool plyTypeIsInteger(PlyType t);
// Accepts both the classic names (uchar, float, ...) and the sized aliases (uint8, float32, ...).
std::optional<PlyType> plyTypeFromName(std::string_view name);

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;      // the item type for lists
    bool isList = false;
    PlyType countType = PlyType::UInt8;   // lists only
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::size_t headerLine = 0;           // 1-based line of the "element" line, for errors
    std::vector<PlyProperty> props;

    bool hasLists() const;
    // Bytes of one binary record when there are no lists; with lists, the least a record can take.
    std::size_t minBinaryBytes() const;
    // The least one ASCII record can take: one character and one separator per number.
    std::size_t minAsciiBytes() const;
};

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::Ascii;
    std::vector<PlyElement> elements;
    std::size_t dataOffset = 0;           // first byte after the end_header line
    std::size_t dataLine = 0;             // line number of that byte, for ASCII errors

    // Our own comments (see ScanIO.h).
    std::optional<std::array<int, 2>> grid; // rows, cols
    std::optional<Eigen::Vector3d> scannerOrigin;
    std::optional<Eigen::Vector3d> origin;
    std::optional<std::array<double, 16>> worldFromScan; // row-major
};

// Validates the magic, format line, element and property declarations and our comments, and that
// the declared records can fit in the bytes after the header (so no count makes us allocate more
// than the file can fill). Errors are MalformedFile and name the file and line.
Result<PlyHeader> parsePlyHeader(std::string_view bytes, const std::filesystem::path& file);

inline constexpr std::string_view kPlyReader = "PLY reader";
inline constexpr std::string_view kPlyWriter = "PLY writer";

} // namespace scantag::io::detail
