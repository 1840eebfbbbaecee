#pragma once
// Where an inventory tag is, from a moving reader (Rahman 2019, §3.3 and §4.12: a robot with
// antennas on its left and right sides at known heights; odometry gives X, Y, the antenna height
// gives Z). Inputs (docs/formats/robot-poses.md):
//   - the robot's pose log: time (s, on the robot's clock), x, y (m, world) and heading (deg,
//     counter-clockwise from +x);
//   - the antenna mounts: which side each antenna faces, its offset from the centre line, its
//     height, optionally its position along the robot and the expected reading distance;
//   - the clock offset: pose time = read time (UTC s) + timeOffsetS.
// Each usable read gives a candidate point: the antenna's position at the interpolated pose, moved
// rangeM along the direction it faces, at its height. A tag's estimate is the mean of its
// candidates weighted by received power (10^(RSSI/10) mW, times the read's count), or by count
// alone when any of its reads lacks RSSI: the strongest reads, taken closest to the tag, dominate.
// Pure and reentrant.
#include "core/base/Result.h"
#include "core/geometry/Pose2DTrack.h"
#include "core/rfid/TagReads.h"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::rfid {


enum class AntennaSide { Left, Right };

struct AntennaMount {
    int antenna = 1;
    AntennaSide side = AntennaSide::Left;
    double offsetM = 0;  // from the robot's centre line, towards `side`, >= 0
    double heightM = 0;  // above the floor (world z)
    double forwardM = 0; // along the heading from the pose point
    double rangeM = 0;   // assumed antenna-to-tag distance along the facing direction, >= 0
};

struct RobotTrack {
    std::vector<Pose2D> poses;     // strictly increasing tS, at least 2
    std::vector<AntennaMount> antennas; // unique antenna ids
    double timeOffsetS = 0;
};

// Readers of the two CSV formats. Errors (MalformedFile) name the file, line and column and stop at
// the first bad row: these are inputs the operator prepares, not reader output to salvage.
Result<std::vector<Pose2D>> parsePoseLog(std::string_view text, std::string_view source);
Result<std::vector<Pose2D>> readPoseLog(const std::filesystem::path& file);
Result<std::vector<AntennaMount>> parseAntennaConfig(std::string_view text, std::string_view source);
Result<std::vector<AntennaMount>> readAntennaConfig(const std::filesystem::path& file);

struct PositionEstimate {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    int readsUsed = 0;
    int readsUnused = 0; // no time, no or unconfigured antenna, or outside the pose log
};

struct PositionResult {
    std::map<std::string, PositionEstimate> byEpc; // tags with at least one usable read
    std::vector<std::string> problems;             // one per tag that was read but could not be placed
};

// InvalidArgument when the track has fewer than 2 poses, unordered times or duplicate antennas.
Result<PositionResult> estimatePositions(const std::vector<TagRead>& reads, const RobotTrack& track);

} // namespace scantag::rfid
