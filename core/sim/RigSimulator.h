#pragma once
// Simulated raw logs of the two 2D-LiDAR rigs of docs/formats/rig-logs.md, scanning a SceneSpec
// with the scene's RayCaster. The logs are what core/io/RigLogIO.h reads back.
//
// Rotating platform: one station per scanner set-up of the scene. The station frame is the
// set-up's floor point (x, y of the scanner, its yaw, z = scanner height - zRM), so the platform's
// rotation centre Trans(xRM, 0, zRM) sits next to where the terrestrial scanner stood. The platform
// steps theta2 = j * pi / scansPerStation (j = 0..scansPerStation-1) and holds still during each
// 2D scan; the log carries theta2 + N(0, potNoiseRad) from the potentiometer and theta2 +
// N(0, imuNoiseRad) from the IMU, and the header states their variances.
//
// Trolley: drives through the set-ups in order (turning on the spot at each, then straight at
// speedMps), starting at the first. Its true motion is linear between pose samples (poseRateHz),
// so the truth at a profile's time is the interpolation of the true poses; the log carries those
// poses plus N(0, poseNoiseM) per axis and N(0, poseNoiseRad) in heading. Profiles come at
// profileRateHz, all within the pose track.
//
// Both: beam i of a 2D scan looks at theta1 = -pi + (i + 0.5) * 2 pi / beams; ranges get
// N(0, rangeNoiseM) along the beam and are written with 4 decimals; a return outside
// (rangeMinM, rangeMaxM) after noise and rounding is written as 0 (no return). Everything is
// determined by the seed (noise from a hash of seed, station/profile, row, beam). Reentrant.
// Errors: InvalidArgument for options out of range or a scene without set-ups; Cancelled.
#include "core/base/Result.h"
#include "core/sim/SceneSpec.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace scantag::sim {

struct RotatingRigOptions {
    double xRM = 0.05;            // X_R: rotation centre's offset along the station x axis
    double zRM = 1.2;             // Z_R: rotation centre's height above the station frame
    int scansPerStation = 180;    // 2..10000
    int beamsPerScan = 720;       // 8..20000
    double scanPeriodS = 0.25;    // 4 Hz, as in seed 003
    double rangeNoiseM = 0.005;
    double potNoiseRad = 0.002;
    double imuNoiseRad = 0.001;
    double rangeMinM = 0.15;
    double rangeMaxM = 12.0;
    std::uint64_t seed = 0;       // 0: the scene seed
};

struct TrolleyRigOptions {
    double speedMps = 0.3;
    double turnRateRadps = 0.6;
    double poseRateHz = 10.0;
    double profileRateHz = 7.0;   // not a divisor of the pose rate, so profiles fall between poses
    int beamsPerProfile = 360;    // 8..20000
    double scannerZM = 0.5;       // height of the SLAM (horizontal scanner) frame
    Eigen::Vector3d mountXyzM{0.25, 0.0, 0.35};
    // The vertical profiler's scan plane is the trolley's y-z plane (across the direction of travel).
    Eigen::Vector3d mountRpyRad{std::numbers::pi / 2, 0.0, std::numbers::pi / 2};
    double rangeNoiseM = 0.005;
    double poseNoiseM = 0.003;
    double poseNoiseRad = 0.001;
    double rangeMinM = 0.15;
    double rangeMaxM = 12.0;
    std::uint64_t seed = 0;       // 0: the scene seed
};

// A log plus the truth of every return, in the order the reader emits the points (station by
// station in header order for the rotating platform; profile rows in file order for the trolley).
struct RigLog {
    std::string text;
    std::vector<Eigen::Vector3d> truthWorld;       // noise-free hit point, world frame
    std::vector<double> truthRangeM;               // noise-free range of that beam
    std::vector<std::int32_t> primitiveOfPoint;    // index into SceneSpec::primitives
};

Result<RigLog> simulateRotatingPlatformLog(const SceneSpec& scene, const RotatingRigOptions& options, const TaskContext& ctx = {});
Result<RigLog> simulateTrolleyLog(const SceneSpec& scene, const TrolleyRigOptions& options, const TaskContext& ctx = {});

// Writes log.text to file. IoError naming the file when it cannot be written.
Status writeRigLog(const std::filesystem::path& file, const RigLog& log);

} // namespace scantag::sim
