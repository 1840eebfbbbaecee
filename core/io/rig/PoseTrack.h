#pragma once
// A planar pose track (SLAM output) and interpolation along it. Angles in radians, times in
// seconds, positions in metres. Pure functions, reentrant.
#include <optional>
#include <span>

namespace scantag::io::rig {

struct Pose2D {
    double tS = 0;
    double xM = 0, yM = 0;
    double thetaRad = 0;
};

// The same angle in (-pi, pi].
double wrapAngle(double rad);

// The pose at time tS on a track whose times strictly increase (the caller checks): x and y
// linear, theta along the shorter arc between the neighbouring poses, result wrapped to (-pi, pi].
// nullopt when tS lies outside [first.tS, last.tS] or the track is empty.
std::optional<Pose2D> interpolatePose(std::span<const Pose2D> track, double tS);

} // namespace scantag::io::rig
