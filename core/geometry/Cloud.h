#pragma once
// Cloud: a point cloud as a structure of arrays, in the scan's local frame.
// Positions are float metres relative to a double-precision origin offset, so georeferenced
// coordinates (e.g. UTM, 10^6 m) keep sub-millimetre precision: world-of-scan point = origin + p.
// Attribute arrays are either empty (absent) or exactly size() long; validate() checks that.
// Not thread-safe for writing; share as const between threads.
#include "core/base/Result.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace scantag {

using Rgb8 = std::array<std::uint8_t, 3>;

// The scanner's organised grid: rows x cols cells, each holding the index of its point or -1
// (no return). Points are stored compactly; the grid maps cells to them.
struct GridLayout {
    int rows = 0;
    int cols = 0;
    std::vector<std::int32_t> cellToPoint; // rows*cols, row-major

    bool empty() const { return rows == 0 || cols == 0; }
    bool valid(int row, int col) const { return cellToPoint[std::size_t(row) * cols + col] >= 0; }
    std::int32_t pointAt(int row, int col) const { return cellToPoint[std::size_t(row) * cols + col]; }
    std::size_t validCount() const;
};

class Cloud {
public:
    std::size_t size() const { return positions.size(); }
    bool empty() const { return positions.empty(); }

    bool hasIntensity() const { return !intensity.empty(); }
    bool hasRgb() const { return !rgb.empty(); }
    bool hasNormals() const { return !normals.empty(); }
    bool isOrganised() const { return !grid.empty(); }

    // Reserves every present attribute; call before push-style filling.
    void reserve(std::size_t n, bool withIntensity, bool withRgb, bool withNormals);

    // Absolute coordinates in the scan frame (origin + float position), in double.
    Eigen::Vector3d pointD(std::size_t i) const { return origin + positions[i].cast<double>(); }

    // Axis-aligned bounds in the scan frame (origin applied). Empty cloud: min > max.
    Eigen::AlignedBox3d bounds() const;

    // Names of present fields, e.g. {"x","y","z","intensity","rgb"} (as reported by `info`).
    std::vector<std::string> fieldNames() const;

    // Every attribute array the right length, grid indices in range and unique.
    Status validate(const std::string& subject) const;

    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3f> positions;
    std::vector<float> intensity;       // scanner-specific units, typically 0..1 after import
    std::vector<Rgb8> rgb;
    std::vector<Eigen::Vector3f> normals;
    GridLayout grid;
};

} // namespace scantag
