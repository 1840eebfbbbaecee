#pragma once
// Per-point display colours for the 3D view, computed without any rendering library so they can be
// tested headless and reused by exporters or snapshots. Every function is pure and reentrant; the
// scene-level ones read the scans only and return new arrays (one Rgb8 per point, same order).
#include "core/geometry/Cloud.h"
#include "core/geometry/Scan.h"

#include <cstddef>
#include <span>
#include <vector>

namespace scantag::view {

enum class ColourMode {
    Intensity, // grey ramp over the robust (2nd..98th percentile) intensity range of all scans
    Rgb,       // the scanner's colour; scans without colour fall back to Intensity
    Scan,      // one distinct palette colour per scan
    Height,    // colour ramp over the robust range of world z of all scans
};

// A closed value interval; low == high is allowed (everything maps to the ramp's middle).
struct ValueRange {
    float low = 0.0f;
    float high = 1.0f;
};

// Robust range of `values`: the lowFraction and highFraction quantiles (e.g. 0.02 and 0.98), so a
// few outliers (a reflector, a bird) do not wash out the stretch. Non-finite values are ignored.
// At most maxSamples values, taken at an even stride, are examined. Empty input gives {0, 1}.
ValueRange robustRange(std::span<const float> values, double lowFraction = 0.02, double highFraction = 0.98,
                       std::size_t maxSamples = std::size_t(1) << 20);

// Position of v in range as 0..1, clamped. A degenerate range gives 0.5.
float normalise(float v, ValueRange range);

// Black (t = 0) to white (t = 1); t is clamped to 0..1.
Rgb8 greyRamp(float t);
// Blue, cyan, green, yellow, red for t = 0, .25, .5, .75, 1 (the ramp surveyors read as "low to
// high"); linear between stops, t clamped to 0..1.
Rgb8 heightRamp(float t);
// Distinct colours for scan indices: a fixed 10-colour table first, then golden-ratio hues. Any
// two indices below 10 differ by at least 60 in some channel. Negative indices are treated as 0.
Rgb8 scanPaletteColour(int scanIndex);

// The robust intensity range over every scan that has intensity (sampled across all of them).
// No intensity anywhere gives {0, 1}.
ValueRange sceneIntensityRange(std::span<const Scan* const> scans);
// The robust range of world z over all points of all scans. poses[i], when given, replaces
// scans[i]->worldFromScan (the view draws scans with a pose being edited); empty: the scans' own.
ValueRange sceneHeightRange(std::span<const Scan* const> scans, std::span<const Eigen::Isometry3d> poses = {});

// Colours for one scan. `range` is the intensity range for Intensity/Rgb (fallback) and the world-z
// range for Height; it is ignored for Scan. A scan without intensity shows light grey (200) in
// Intensity mode. `pose`, when not null, replaces scan.worldFromScan for Height.
std::vector<Rgb8> colourScan(const Scan& scan, int scanIndex, ColourMode mode, ValueRange range,
                             const Eigen::Isometry3d* pose = nullptr);

// Colours for every scan, with the ranges computed over the whole scene so scans agree.
// Result[i] belongs to scans[i]; null scans get an empty array. poses as for sceneHeightRange.
std::vector<std::vector<Rgb8>> colourScene(std::span<const Scan* const> scans, ColourMode mode,
                                           std::span<const Eigen::Isometry3d> poses = {});

} // namespace scantag::view
