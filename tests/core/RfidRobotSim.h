#pragma once
// Test-only: a simulated inventory run with known tag positions, after the AdvanRobot of Rahman
// 2019 (§3.3, §4.12): a robot drives 12 m along +x, turns left in place and drives 4 m along +y,
// with three antennas per side at 0.4, 1.0 and 1.6 m. Tags sit on shelves 0.9-1.1 m either side
// of its path at heights 0.3-1.7 m. Each antenna reads 10 times a second; a tag in front of an
// antenna answers with RSSI = -30 dBm - 40 log10(d) (the two-way path loss of a backscatter link)
// + a cos² antenna pattern, twice + N(0, 1.5 dB), if that is above -70 dBm and a 80 % coin
// falls right. The reader's clock runs kReaderLagS behind the robot's, so read times need the
// offset +kReaderLagS to meet the poses. Deterministic for a seed.
#include "core/rfid/InventoryPositions.h"
#include "core/rfid/TagReads.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace scantag::testing {

struct SimTag {
    std::string epc;
    Eigen::Vector3d position;
};

struct SimRun {
    std::vector<Pose2D> poses;
    std::vector<rfid::AntennaMount> antennas;
    std::vector<SimTag> tags;
    std::vector<rfid::TagRead> reads;
};

inline constexpr double kReaderLagS = 2.5;
inline constexpr double kPoseClockStartS = 1765620000.0;

inline SimRun simulateRobotRun(unsigned seed) {
    SimRun run;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0, 1);
    std::normal_distribution<double> noise(0, 1.5);
    const double pi = std::numbers::pi;
    // Path: 30 s along +x at 0.4 m/s, a 4 s turn in place, 10 s along +y; poses at 10 Hz.
    for (int i = 0; i <= 440; ++i) {
        const double t = i * 0.1;
        Pose2D p;
        p.tS = kPoseClockStartS + t;
        if (t <= 30) { p.xM = 0.4 * t; p.yM = 0; p.thetaRad = 0; }
        else if (t <= 34) { p.xM = 12; p.yM = 0; p.thetaRad = (t - 30) / 4 * pi / 2; }
        else { p.xM = 12; p.yM = 0.4 * (t - 34); p.thetaRad = pi / 2; }
        run.poses.push_back(p);
    }
    const double heights[3] = {0.4, 1.0, 1.6};
    for (int k = 0; k < 6; ++k)
        run.antennas.push_back({k + 1, k < 3 ? rfid::AntennaSide::Left : rfid::AntennaSide::Right, 0.25, heights[k % 3], 0.0,
                                0.75});
    // Tags along the first leg (left y>0, right y<0) and the second (left x<12, right x>12).
    int serial = 0;
    auto addTag = [&](double x, double y) {
        char epc[32];
        std::snprintf(epc, sizeof epc, "3039606%017x", ++serial);
        run.tags.push_back({epc, Eigen::Vector3d(x, y, 0.3 + 1.4 * u01(rng))});
    };
    for (double x = 1.0; x <= 11.0; x += 1.25) {
        addTag(x + 0.2 * u01(rng), 0.9 + 0.2 * u01(rng));
        addTag(x + 0.2 * u01(rng), -(0.9 + 0.2 * u01(rng)));
    }
    for (double y = 1.0; y <= 3.0; y += 1.0) {
        addTag(12 - (0.9 + 0.2 * u01(rng)), y);
        addTag(12 + (0.9 + 0.2 * u01(rng)), y);
    }
    // Reads: antenna k fires at t = j/10 + k/60 on the robot's clock.
    for (int j = 0; j < 440; ++j) {
        for (const auto& a : run.antennas) {
            const double t = kPoseClockStartS + j * 0.1 + (a.antenna - 1) / 60.0;
            const auto pose = interpolatePose(run.poses, t);
            if (!pose) continue;
            const double c = std::cos(pose->thetaRad), s = std::sin(pose->thetaRad);
            const double side = a.side == rfid::AntennaSide::Left ? 1.0 : -1.0;
            const Eigen::Vector3d at(pose->xM - s * side * a.offsetM, pose->yM + c * side * a.offsetM, a.heightM);
            const Eigen::Vector3d facing(-s * side, c * side, 0);
            for (const SimTag& tag : run.tags) {
                const Eigen::Vector3d v = tag.position - at;
                const double d = v.norm();
                const double cosOff = v.dot(facing) / d;
                if (cosOff <= 0.05) continue;
                const double rssi = -30 - 40 * std::log10(d) + 2 * 20 * std::log10(cosOff) + noise(rng);
                if (rssi < -70 || u01(rng) > 0.8) continue;
                rfid::TagRead r;
                r.epc = tag.epc;
                r.rssiDbm = std::round(rssi * 10) / 10;
                r.antenna = a.antenna;
                r.firstUs = std::int64_t(std::llround((t - kReaderLagS) * 1e6));
                run.reads.push_back(r);
            }
        }
    }
    return run;
}

inline std::string posesCsv(const SimRun& run) {
    std::string s = "time_s,x_m,y_m,heading_deg\n";
    char buf[128];
    for (const auto& p : run.poses) {
        std::snprintf(buf, sizeof buf, "%.3f,%.4f,%.4f,%.3f\n", p.tS, p.xM, p.yM, p.thetaRad * 180 / std::numbers::pi);
        s += buf;
    }
    return s;
}

inline std::string antennasCsv(const SimRun& run) {
    std::string s = "antenna,side,offset_m,height_m,forward_m,range_m\n";
    char buf[128];
    for (const auto& a : run.antennas) {
        std::snprintf(buf, sizeof buf, "%d,%s,%g,%g,%g,%g\n", a.antenna, a.side == rfid::AntennaSide::Left ? "left" : "right",
                      a.offsetM, a.heightM, a.forwardM, a.rangeM);
        s += buf;
    }
    return s;
}

inline std::string readsCsv(const SimRun& run) {
    std::string s = "EPC,PeakRSSI,AntennaPort,FirstSeenTimestampUTC\n";
    char buf[128];
    for (const auto& r : run.reads) {
        std::snprintf(buf, sizeof buf, "%s,%.1f,%d,%lld\n", r.epc.c_str(), *r.rssiDbm, *r.antenna, (long long)*r.firstUs);
        s += buf;
    }
    return s;
}

} // namespace scantag::testing
