#pragma once
// A planar fiducial plate seen by a scanner at the origin, for testing the planar target fits with a
// known centre: a square plate (side plateSideM) carrying either a bright disc on a dark ground or a
// 2x2 checkerboard (two bright squares on one diagonal, the crossing at the centre), scanned on a
// regular azimuth/elevation grid around the plate's direction with Gaussian range noise. Only plate
// hits are returned (no background), in the scanner frame. Intensity = albedo * |cos(incidence)|,
// as ScanSimulator makes it. Deterministic for the same inputs (noise from a hash of seed and cell).
#include "core/geometry/Cloud.h"

#include <Eigen/Core>

#include <cstdint>

namespace scantag::sim {

enum class PlatePattern { Disc, Checkerboard };

struct PlateSpec {
    PlatePattern pattern = PlatePattern::Checkerboard;
    Eigen::Vector3d centre = Eigen::Vector3d(2.5, 1.0, 0.4); // scanner frame, metres
    Eigen::Vector3d normal = -Eigen::Vector3d(2.5, 1.0, 0.4); // need not be unit; the facing side
    double inPlaneRotationRad = 0;  // turns the pattern about the normal
    double plateSideM = 0.30;
    double discRadiusM = 0.06;      // Disc only
    double brightAlbedo = 0.85, darkAlbedo = 0.12;
};

struct PlateScanOptions {
    double stepDeg = 0.1;
    double rangeNoiseM = 0.003;
    std::uint64_t seed = 1;
};

Cloud scanPlate(const PlateSpec& plate, const PlateScanOptions& options);

} // namespace scantag::sim
