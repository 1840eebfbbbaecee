#pragma once
// A planar pose track over time (a trolley's SLAM output, a robot's odometry) and interpolation
// along it, with the heading wrapped. The one implementation for the rig readers, the rig
// simulator and the RFID inventory positions. Angles in radians, times in seconds, positions in
// metres. Pure functions, reentrant.
#include <optional>
#include <span>

namespace scantag {

struct Pose2D {
    double tS = 0;
    double xM = 0, yM = 0;
    double thetaRad = 0; // heading, counter-clockwise from +x
};

// The same angle in (-pi, pi].
double wrapAngle(double rad);

// The pose at time tS on a track whose times strictly increase (the caller checks): x and y
// linear, theta along the shorter arc between the neighbouring poses, result wrapped to (-pi, pi].
// nullopt when tS lies outside [first.tS, last.tS] (or is NaN) or the track is empty.
std::optional<Pose2D> interpolatePose(std::span<const Pose2D> track, double tS);

} // namespace scantag
