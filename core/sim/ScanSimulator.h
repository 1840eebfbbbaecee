#pragma once
// Simulated terrestrial laser scans of a SceneSpec, one per scanner set-up.
//
// Each scan is a full panorama on an organised grid: col c looks at azimuth (c + 0.5) * step
// counter-clockwise from the scanner's x axis; row r at elevation elevationMaxDeg - (r + 0.5) * step,
// so ROW 0 IS THE TOP (looking up). cols = round(360 / step), rows = round((max - min) / step).
// Points are in the scanner's local frame (scanner at the origin, x = its yaw direction, z up);
// the Scan's worldFromScan is IDENTITY on purpose: recovering the pose is registration's job, and
// the true pose is in SceneSpec::scanners. No return (beyond maxRangeM or into the sky) leaves the
// grid cell at -1. Intensity = albedo * |cos(incidence)| * (1 - 0.3 * range / maxRange), in 0..1.
//
// Results are bit-identical for the same inputs regardless of thread count: range noise comes from
// a hash of (noiseSeed, scan, row, col). Reentrant. Errors: InvalidArgument (bad options),
// Cancelled (ctx stop requested).
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/sim/SceneSpec.h"
#include "core/tasks/TaskContext.h"

#include <vector>

namespace scantag::sim {

struct ScanOptions {
    double stepDeg = 0.2;           // angular step in both directions, 0.01..5
    double rangeNoiseM = 0.003;     // Gaussian sigma along the ray, >= 0
    double maxRangeM = 60.0;
    double elevationMinDeg = -60.0;
    double elevationMaxDeg = 90.0;
    std::uint64_t noiseSeed = 0;    // 0: use the scene seed
    int threads = 2;                // 1..16; does not change the result
};

// A simulated scan plus what each point hit, for tests and for semantic ground truth.
struct SimulatedScan {
    Scan scan;
    std::vector<std::int32_t> primitiveOfPoint; // index into SceneSpec::primitives
    std::vector<SurfaceRole> roleOfPoint;
};

Result<std::vector<SimulatedScan>> simulateScansLabelled(const SceneSpec& scene, const ScanOptions& options,
                                                         const TaskContext& ctx = {});
Result<std::vector<Scan>> simulateScans(const SceneSpec& scene, const ScanOptions& options, const TaskContext& ctx = {});

} // namespace scantag::sim
