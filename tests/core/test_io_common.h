#pragma once
// Shared by the test_io_*.cpp files: data paths, scratch files and a synthetic organised scan with
// known truth.
#include "core/io/ScanIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace scantag::testio {

namespace fs = std::filesystem;

inline fs::path sharedData(const std::string& rel) { return fs::path(SCANTAG_SHARED_DATA) / rel; }

inline fs::path tmpPath(const std::string& name) {
    const fs::path dir = fs::path(SCANTAG_TEST_TMP) / "io";
    fs::create_directories(dir);
    return dir / name;
}

inline void writeBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    ASSERT_TRUE(f.good()) << p;
}

// A file a test cannot open fails the test: the robustness loops over an empty seed would
// otherwise pass having checked nothing.
inline std::string readBytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) {
        ADD_FAILURE() << "cannot open " << p;
        return {};
    }
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// A seed file for a truncation or mutation loop: present and not empty, or the test fails.
inline std::string readSeed(const fs::path& p) {
    std::string bytes = readBytes(p);
    if (bytes.empty()) ADD_FAILURE() << "seed file missing or empty: " << p;
    return bytes;
}

inline Eigen::Isometry3d makePose(double yawRad, double pitchRad, const Eigen::Vector3d& t) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitchRad, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
    pose.translation() = t;
    return pose;
}

// rows x cols organised scan; every 7th cell (by row-major index, offset 3) has no return. Points are
// stored in reverse traversal order so readers cannot get away with assuming storage order = cells.
inline Scan makeSyntheticScan(int rows, int cols, const Eigen::Vector3d& origin, bool attributes = true) {
    Scan s;
    s.name = "synthetic";
    s.scannerOrigin = {0.125, -0.25, 1.5};
    s.worldFromScan = makePose(0.7, 0.05, {1000.5, -250.25, 3.0});
    Cloud& c = s.cloud;
    c.origin = origin;
    c.grid.rows = rows;
    c.grid.cols = cols;
    c.grid.cellToPoint.assign(std::size_t(rows) * std::size_t(cols), -1);
    int valid = 0;
    for (int i = 0; i < rows * cols; ++i)
        if (i % 7 != 3) ++valid;
    c.positions.resize(std::size_t(valid));
    if (attributes) {
        c.intensity.resize(std::size_t(valid));
        c.rgb.resize(std::size_t(valid));
        c.normals.resize(std::size_t(valid));
    }
    int next = valid - 1;
    for (int r = 0; r < rows; ++r)
        for (int col = 0; col < cols; ++col) {
            const int cell = r * cols + col;
            if (cell % 7 == 3) continue;
            const std::size_t i = std::size_t(next--);
            c.grid.cellToPoint[std::size_t(cell)] = std::int32_t(i);
            const double az = 6.283185307179586 * col / cols, el = -0.6 + 1.2 * r / rows;
            const double range = 3.0 + 0.5 * std::sin(3 * az) + 0.01 * r;
            c.positions[i] = Eigen::Vector3f(float(range * std::cos(el) * std::cos(az)), float(range * std::cos(el) * std::sin(az)),
                                             float(range * std::sin(el) + 1.5));
            if (attributes) {
                c.intensity[i] = float(cell) / float(rows * cols);
                c.rgb[i] = {std::uint8_t(r * 9 % 256), std::uint8_t(col * 5 % 256), std::uint8_t((r + col) % 256)};
                c.normals[i] = -c.positions[i].normalized();
            }
        }
    return s;
}

// A tiny deterministic generator (splitmix64), so failures reproduce exactly.
struct SplitMix {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
};

} // namespace scantag::testio
