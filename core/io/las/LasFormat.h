#pragma once
// Private to the LAS reader: the fixed facts of the ASPRS LAS specification (R15 for 1.4) that
// the header parser and the point decoder share, and a little-endian load that makes no alignment
// assumptions (records are packed at arbitrary offsets).
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>

namespace scantag::io::las {

inline constexpr std::string_view kLasReader = "LAS reader";

// Public header block sizes by minor version: 1.0-1.2 end after the bounds, 1.3 adds the waveform
// packet start, 1.4 the EVLR fields and 64-bit counts.
inline constexpr std::size_t kHeaderSize12 = 227;
inline constexpr std::size_t kHeaderSize13 = 235;
inline constexpr std::size_t kHeaderSize14 = 375;
inline constexpr std::size_t kVlrHeaderBytes = 54;
inline constexpr std::size_t kEvlrHeaderBytes = 60;
inline constexpr int kMaxPointFormat = 10;

struct PointFormatLayout {
    std::uint16_t minRecordBytes;
    int rgbOffset; // byte offset of the three uint16 colour channels, -1 if the format has none
};

// Formats 0-5 share the 20-byte legacy core (GPS time at 20 from format 1, colour after it);
// 6-10 the 30-byte extended core. X, Y, Z are int32 at 0, 4, 8 and intensity uint16 at 12 in all.
inline constexpr std::array<PointFormatLayout, kMaxPointFormat + 1> kPointFormats{{
    {20, -1}, {28, -1}, {26, 20}, {34, 28}, {57, -1}, {63, 28}, // 0-5
    {30, -1}, {36, 30}, {38, 30}, {59, -1}, {67, 30},           // 6-10
}};

inline constexpr std::size_t kXOffset = 0;
inline constexpr std::size_t kIntensityOffset = 12;

template <typename T>
inline T loadLe(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof v);
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        std::memcpy(&v, b, sizeof v);
    }
    return v;
}

} // namespace scantag::io::las
