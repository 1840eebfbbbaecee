#pragma once
// Open3D as a peer: o3d.io.read_point_cloud in a child /usr/bin/python3 (Debian's python3-open3d),
// timing only the read inside Python, so interpreter start-up and the import are not counted.
#include <cstdint>
#include <filesystem>
#include <optional>

namespace scantag::bench {

struct Open3dRun {
    double seconds = 0;
    std::uint64_t points = 0;
    std::optional<std::int64_t> peakRiseBytes; // as PeakRss, measured inside the child
};

// False when python3-open3d cannot be imported (the benchmark then skips this peer).
bool open3dAvailable();
// One timed read of `file`; nullopt when the child fails or prints nothing usable.
std::optional<Open3dRun> open3dRead(const std::filesystem::path& file);

} // namespace scantag::bench
