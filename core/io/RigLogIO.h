#pragma once
// Readers for raw logs of 2D-LiDAR rigs, turned into 3D scans. The two CSV layouts are documented in
// docs/formats/rig-logs.md; both start with a "# scantag-rig <kind> 1" line and a block of
// "# key=value" header lines, then one row per 2D scan. Units: metres, radians, seconds.
//
// Rotating platform (seed 003): a 2D scanner on a platform turned by a motor about the station's
// y axis. Each row's platform angle theta2 is fused from its potentiometer and IMU readings by the
// 1-D Kalman filter of Kalman1D (one filter per station, rows in time order), then every beam maps
// to S = Trans(X_R, 0, Z_R) * Rot(Y, theta2) * [r cos theta1, r sin theta1, 0] in the station frame
// (z up). One Scan per station: points in the station frame, worldFromScan = the station offset
// from the header (translation + yaw about z), scannerOrigin = (X_R, 0, Z_R). Format
// "rig-rotating-platform".
//
// Trolley (seed 002): SLAM poses (x, y, theta) from the horizontal scanner and profiles from the
// vertical scanner. Each profile takes the pose interpolated at its timestamp (linear in x, y;
// theta along the shorter arc), and maps to S = Trans(x, y, z) * Rot(z, theta) * S_mount *
// [r cos theta1, r sin theta1, 0] with z and S_mount from the header. One Scan in the world frame
// (worldFromScan identity, scannerOrigin = the vertical scanner's position at the first profile).
// Profiles outside the pose track's time span are skipped (one ctx.warn with the count). Format
// "rig-trolley".
//
// Both: a range r is a return only when rangeMin < r < rangeMax; anything else (0 is the usual
// marker) is no return. A data row that does not parse (wrong field count, non-number, NaN or
// infinity, unknown station) is skipped and reported once through ctx.warn with the count and the
// first such line; when more than half the rows are bad, or none is good, the read fails with
// MalformedFile naming the first bad line. Time going backwards (pose rows, or a station's scan
// rows) and bad header values are MalformedFile naming the line; an unknown version is
// UnsupportedFormat. Cancelled when ctx.stop is requested (checked every 256 rows). Reentrant.
#include "core/base/Result.h"
#include "core/io/ScanIO.h"
#include "core/params/ParameterSet.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace scantag::io {

// How the rotating-platform reader fuses theta2 and which ranges it keeps. The seed gives no
// numbers; the defaults describe a potentiometer good to ~2 mrad, an IMU angle good to ~1 mrad and
// the RPLIDAR's 6 m range from the seed. Each member is declared once, in rig/RigLogIO.cpp
// (parameter set "rig-rotating-platform"); the constructor gives those defaults.
struct RotatingPlatformParams {
    RotatingPlatformParams();
    double potVarianceRad2;      // Q of equation (4): potentiometer error variance
    double imuVarianceRad2;      // R: IMU angle error variance
    double processVarianceRad2;  // added to Q for platform motion between rows (0 = the seed's filter)
    double rangeMinM;            // returns need rangeMinM < r < rangeMaxM
    double rangeMaxM;
    // When the log header states pot/imu variances or the range interval, use those instead of the
    // values above (the header describes the rig that wrote the log).
    bool preferHeaderValues;
};

// The same parameters as a ParameterSet named "rig-rotating-platform": pot_variance_rad2,
// imu_variance_rad2, process_variance_rad2, range_min_m, range_max_m, prefer_header_values.
ParameterSet rotatingPlatformParameters();
// Reads the values back from such a set (InvalidArgument when range_min_m >= range_max_m).
Result<RotatingPlatformParams> rotatingPlatformParamsFrom(const ParameterSet& set);

Result<ReadOutcome> readRotatingPlatformLog(const std::filesystem::path& file, const RotatingPlatformParams& params,
                                            const TaskContext& ctx = {});
Result<ReadOutcome> readTrolleyLog(const std::filesystem::path& file, const TaskContext& ctx = {});

// The same over bytes in memory; `file` only names the scans and appears in messages.
Result<ReadOutcome> parseRotatingPlatformBytes(std::string_view bytes, const std::filesystem::path& file,
                                               const RotatingPlatformParams& params, const TaskContext& ctx = {});
Result<ReadOutcome> parseTrolleyBytes(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx = {});
// Picks the reader from the first line; UnsupportedFormat when it is not a rig log.
Result<ReadOutcome> parseRigLogBytes(std::string_view bytes, const std::filesystem::path& file,
                                     const RotatingPlatformParams& params = {}, const TaskContext& ctx = {});

// True when the bytes start with a rig log's first line ("# scantag-rig rotating-platform 1" or
// "# scantag-rig trolley 1", any version number); *kind receives "rotating-platform" or "trolley".
bool looksLikeRigLog(std::string_view firstBytes, std::string* kind = nullptr);

} // namespace scantag::io
