#pragma once
// A small LAS writer for synthetic files with known truth, written from the ASPRS specification
// independently of the reader (its own offsets, no shared tables). Shared by the reader tests
// (tests/core) and the import benchmark (tests/bench); no gtest here.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace scantag::testlas {

struct RawPoint {
    std::int32_t x = 0, y = 0, z = 0;
    std::uint16_t intensity = 0;
    std::uint16_t r = 0, g = 0, b = 0;
};

struct LasSpec {
    int minor = 2;
    int format = 3;
    int extraBytes = 0;                          // appended to each record, filled with 0xEE
    double scale[3] = {0.01, 0.01, 0.01};
    double offset[3] = {0, 0, 0};
    std::vector<RawPoint> points;
    int vlrs = 0;                                // VLRs of 10 payload bytes each
    std::optional<std::uint32_t> vlrCountField;  // overrides the VLR count written in the header
    std::optional<std::uint64_t> legacyCount;    // overrides the legacy (32-bit) point count
    std::optional<std::uint64_t> wideCount;      // overrides the 1.4 64-bit point count
    std::optional<std::uint32_t> pointOffsetField;
    bool evlr = false;                           // 1.4: one EVLR of 20 bytes after the points
    bool wrongBounds = false;                    // header bounds 1 m too large on every side
};

inline std::size_t headerSizeFor(int minor) { return minor <= 2 ? 227 : minor == 3 ? 235 : 375; }

inline std::size_t recordBytes(int format) {
    static const std::size_t sizes[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
    return sizes[format];
}

// Colour channel offset by format, -1 without colour (LAS 1.4 R15, tables 7-17).
inline int colourOffset(int format) {
    switch (format) {
    case 2: return 20;
    case 3: case 5: return 28;
    case 7: case 8: case 10: return 30;
    default: return -1;
    }
}

template <typename T>
void put(std::string& s, std::size_t at, T v) {
    if (s.size() < at + sizeof v) s.resize(at + sizeof v, '\0');
    std::memcpy(s.data() + at, &v, sizeof v); // the tests run on little-endian hosts only
}

inline std::string makeLas(const LasSpec& spec) {
    const std::size_t hs = headerSizeFor(spec.minor);
    const std::size_t rec = recordBytes(spec.format) + std::size_t(spec.extraBytes);
    std::string s(hs, '\0');
    std::memcpy(s.data(), "LASF", 4);
    s[24] = 1;
    s[25] = char(spec.minor);
    std::memcpy(s.data() + 26, "scantag test writer", 19);
    put<std::uint16_t>(s, 94, std::uint16_t(hs));
    put<std::uint32_t>(s, 100, spec.vlrCountField.value_or(std::uint32_t(spec.vlrs)));
    s[104] = char(spec.format);
    put<std::uint16_t>(s, 105, std::uint16_t(rec));
    const std::uint64_t n = spec.points.size();
    put<std::uint32_t>(s, 107, std::uint32_t(spec.legacyCount.value_or(spec.format >= 6 ? 0 : n)));
    for (int k = 0; k < 3; ++k) {
        put<double>(s, 131 + 8 * k, spec.scale[k]);
        put<double>(s, 155 + 8 * k, spec.offset[k]);
    }
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (std::size_t i = 0; i < spec.points.size(); ++i) {
        const std::int32_t v[3] = {spec.points[i].x, spec.points[i].y, spec.points[i].z};
        for (int k = 0; k < 3; ++k) {
            const double w = v[k] * spec.scale[k] + spec.offset[k];
            lo[k] = i ? std::min(lo[k], w) : w;
            hi[k] = i ? std::max(hi[k], w) : w;
        }
    }
    for (int k = 0; k < 3; ++k) {
        put<double>(s, 179 + 16 * k, hi[k] + (spec.wrongBounds ? 1.0 : 0.0));
        put<double>(s, 187 + 16 * k, lo[k] - (spec.wrongBounds ? 1.0 : 0.0));
    }
    for (int i = 0; i < spec.vlrs; ++i) {
        std::string v(54, '\0');
        std::memcpy(v.data() + 2, "scantag_test", 12);
        put<std::uint16_t>(v, 18, std::uint16_t(i));
        put<std::uint16_t>(v, 20, std::uint16_t(10));
        v += std::string(10, char(0x5A));
        s += v;
    }
    s += std::string(2, '\xCC'); // LAS 1.0-style padding between the VLRs and the points is legal
    put<std::uint32_t>(s, 96, spec.pointOffsetField.value_or(std::uint32_t(s.size())));
    const int rgb = colourOffset(spec.format);
    // Records are written in place (no string per record): the benchmark writes tens of millions.
    std::size_t at = s.size();
    s.resize(at + spec.points.size() * rec, '\0');
    for (const RawPoint& p : spec.points) {
        put<std::int32_t>(s, at + 0, p.x);
        put<std::int32_t>(s, at + 4, p.y);
        put<std::int32_t>(s, at + 8, p.z);
        put<std::uint16_t>(s, at + 12, p.intensity);
        s[at + 15] = 2; // classification: ground; the reader must ignore it
        if (rgb >= 0) {
            put<std::uint16_t>(s, at + std::size_t(rgb), p.r);
            put<std::uint16_t>(s, at + std::size_t(rgb) + 2, p.g);
            put<std::uint16_t>(s, at + std::size_t(rgb) + 4, p.b);
        }
        for (int e = 0; e < spec.extraBytes; ++e) s[at + recordBytes(spec.format) + std::size_t(e)] = char(0xEE);
        at += rec;
    }
    if (spec.minor >= 4) {
        put<std::uint64_t>(s, 247, spec.wideCount.value_or(n));
        if (spec.evlr) {
            put<std::uint64_t>(s, 235, std::uint64_t(s.size()));
            put<std::uint32_t>(s, 243, 1);
            std::string e(60, '\0');
            std::memcpy(e.data() + 2, "scantag_test", 12);
            put<std::uint64_t>(e, 20, 20);
            s += e + std::string(20, 'E');
        }
    }
    return s;
}

} // namespace scantag::testlas
