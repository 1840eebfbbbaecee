#pragma once
// The import benchmark's input: one seeded synthetic room cloud (xyz float, intensity, RGB) and
// the same points written once in every format the benchmark reads. Files are named after the
// point count and kept, so repeated runs (and the peers) read the same bytes.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace scantag::bench {

// n points on the floor, ceiling and walls of a 9 x 6.5 x 3 m room and on a few furniture boxes,
// with 2 mm noise off each surface; intensity 0..1 and colour by surface. Same seed, same cloud.
Scan makeRoomCloud(std::size_t n, std::uint64_t seed = 20261213);

struct BenchFile {
    std::string label;          // "PLY binary", "PCD binary_compressed", ...
    std::string kind;           // "ply", "pcd", "e57", "las", "pts", "xyz": which peers can read it
    std::filesystem::path path;
    std::size_t points = 0;     // what every reader must return
};

// Writes the files that are missing into `dir` and returns them all. PLY through our writer, PCD
// through PCL's writer (ascii, binary and binary_compressed, fields x y z intensity rgb), E57 and LAS
// through the synthetic writers in tests/support, PTS (x y z i r g b) and XYZ (x y z) as text.
Result<std::vector<BenchFile>> prepareFiles(const std::filesystem::path& dir, std::size_t n);

} // namespace scantag::bench
