#pragma once
// Shared by the PCD/ASCII reader tests: a small PCD writer for synthetic files (so tests control
// every header field and type), literal-only LZF packing, and log capture.
#include "core/io/AsciiIO.h"
#include "core/io/PcdIO.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace scantag::testio {

// One PCD field for the synthetic writer: values are given per point as doubles and stored in the
// declared type.
struct SynthField {
    std::string name;
    char type = 'F';
    int size = 4;
    int count = 1;
};

inline void appendValue(std::string& out, char type, int size, double v) {
    char buf[8];
    if (type == 'F' && size == 4) { float f = float(v); std::memcpy(buf, &f, 4); }
    else if (type == 'F') { std::memcpy(buf, &v, 8); }
    else if (type == 'U' && size == 1) { std::uint8_t x = std::uint8_t(v); std::memcpy(buf, &x, 1); }
    else if (type == 'U' && size == 2) { std::uint16_t x = std::uint16_t(v); std::memcpy(buf, &x, 2); }
    else if (type == 'U' && size == 4) { std::uint32_t x = std::uint32_t(v); std::memcpy(buf, &x, 4); }
    else if (type == 'U') { std::uint64_t x = std::uint64_t(v); std::memcpy(buf, &x, 8); }
    else if (size == 1) { std::int8_t x = std::int8_t(v); std::memcpy(buf, &x, 1); }
    else if (size == 2) { std::int16_t x = std::int16_t(v); std::memcpy(buf, &x, 2); }
    else if (size == 4) { std::int32_t x = std::int32_t(v); std::memcpy(buf, &x, 4); }
    else { std::int64_t x = std::int64_t(v); std::memcpy(buf, &x, 8); }
    out.append(buf, std::size_t(size));
}

inline std::string pcdHeader(const std::vector<SynthField>& fields, std::size_t width, std::size_t height, const std::string& data,
                             const std::string& viewpoint = "0 0 0 1 0 0 0") {
    std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
    for (const auto& f : fields) h += " " + f.name;
    h += "\nSIZE";
    for (const auto& f : fields) h += " " + std::to_string(f.size);
    h += "\nTYPE";
    for (const auto& f : fields) h += std::string(" ") + f.type;
    h += "\nCOUNT";
    for (const auto& f : fields) h += " " + std::to_string(f.count);
    h += "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT " + viewpoint + "\nPOINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
    return h;
}

// values[point][element] with elements laid out field by field (a COUNT 3 field takes 3).
inline std::string pcdBinary(const std::vector<SynthField>& fields, const std::vector<std::vector<double>>& values, std::size_t width,
                             std::size_t height, const std::string& viewpoint = "0 0 0 1 0 0 0") {
    std::string out = pcdHeader(fields, width, height, "binary", viewpoint);
    for (const auto& point : values) {
        std::size_t e = 0;
        for (const auto& f : fields)
            for (int c = 0; c < f.count; ++c) appendValue(out, f.type, f.size, point[e++]);
    }
    return out;
}

// LZF made of literal runs only (valid liblzf input), so the test does not need a compressor.
inline std::string lzfLiterals(const std::string& raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); i += 32) {
        const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
        out.push_back(char(n - 1));
        out.append(raw, i, n);
    }
    return out;
}

// `compress` defaults to literal runs only; tests of back-references pass a real compressor.
inline std::string pcdCompressed(const std::vector<SynthField>& fields, const std::vector<std::vector<double>>& values, std::size_t width,
                                 std::size_t height, std::string (*compress)(const std::string&) = lzfLiterals) {
    // PCL's planar layout: all values of field 0, then of field 1, ...
    std::string raw;
    std::size_t first = 0;
    for (const auto& f : fields) {
        for (const auto& point : values)
            for (int c = 0; c < f.count; ++c) appendValue(raw, f.type, f.size, point[first + std::size_t(c)]);
        first += std::size_t(f.count);
    }
    const std::string packed = compress(raw);
    std::string out = pcdHeader(fields, width, height, "binary_compressed");
    const std::uint32_t sizes[2] = {std::uint32_t(packed.size()), std::uint32_t(raw.size())};
    out.append(reinterpret_cast<const char*>(sizes), 8);
    return out + packed;
}

struct LogCapture {
    std::vector<std::string> warnings;
    TaskContext ctx() {
        TaskContext c;
        c.log = [this](LogLevel level, std::string_view m) {
            if (level == LogLevel::Warning) warnings.emplace_back(m);
        };
        return c;
    }
    bool any(const std::string& needle) const {
        for (const auto& w : warnings)
            if (w.find(needle) != std::string::npos) return true;
        return false;
    }
};

// The i-th point in the scan frame (origin applied) equals (x, y, z) within tol metres.
inline void expectPoint(const Cloud& c, std::size_t i, double x, double y, double z, double tol = 1e-5) {
    ASSERT_LT(i, c.size());
    const Eigen::Vector3d p = c.pointD(i);
    EXPECT_NEAR(p.x(), x, tol) << "point " << i;
    EXPECT_NEAR(p.y(), y, tol) << "point " << i;
    EXPECT_NEAR(p.z(), z, tol) << "point " << i;
}

} // namespace scantag::testio
