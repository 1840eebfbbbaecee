#pragma once
// Stage 1 of structure detection: merge registered scans into the world frame, downsample them on
// a hashed voxel grid (one centroid per occupied voxel) and drop statistical outliers.
// Thread-safe (inputs are const); progress and cancel through the TaskContext.
// Errors: InvalidArgument (bad sizes, > 32 scans), Degenerate (no finite point), Cancelled.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/tasks/TaskContext.h"

#include <cstdint>
#include <span>
#include <vector>

namespace scantag::structure {

struct MergedCloud {
    Cloud cloud;                           // world frame (origin = first scanner, rounded to 1 m)
    std::vector<std::uint32_t> scanMask;   // per point: bit s set when scan s contributed
    // Per point, when statisticalInliers' relative test kept any: 1 where only it kept the point
    // (a sparse far or grazing surface). Empty otherwise.
    std::vector<std::uint8_t> sparse;
    std::vector<Eigen::Vector3d> scanners; // world position of each scanner
    std::size_t inputPoints = 0;
    std::size_t droppedNonFinite = 0;
};

inline constexpr std::size_t kMaxScans = 32;

// Voxel centroids of every finite point of every scan, after worldFromScan.
Result<MergedCloud> voxelMerge(std::span<const Scan> scans, double voxelSizeM, int threads, const TaskContext& ctx);

// Keep mask (1 = keep): a point is an outlier when the mean distance to its k nearest neighbours
// exceeds the cloud's mean of that distance by sigma standard deviations (as PCL's filter).
// k = 0 keeps every point. With `normals`, each point's normal (the least-variance direction of
// the same k neighbours and itself, z >= 0) comes out of the same searches; it stays empty when
// k = 0.
// relative > 0 also asks the point's neighbours: an outlier by the global test stays when its mean
// distance is at most `relative` times the median of its neighbours' own. A scanner's returns thin
// out with range and incidence, so a far wall, or a near one seen at a grazing angle, is sparse
// all over and fails the global test everywhere, while a stray return lies far from neighbours
// that are close to theirs; such a point's mask entry is 2. relative = 0 is PCL's filter.
Result<std::vector<std::uint8_t>> statisticalInliers(const Cloud& cloud, int k, double sigma, int threads,
                                                     const TaskContext& ctx, std::vector<Eigen::Vector3f>* normals = nullptr,
                                                     double relative = 0);

// Keeps the points whose mask entry is non-zero, in order (positions, normals when present, and the
// scan mask together); `sparse` marks those whose entry is 2.
void compact(MergedCloud& merged, const std::vector<std::uint8_t>& keep);

} // namespace scantag::structure
