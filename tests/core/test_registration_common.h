#pragma once
// Shared helpers for the registration tests: simulated rooms with known poses, scanned finely enough
// for snapping (cached per process), and pose-error measures.
#include "core/registration/Observation.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

namespace scantag::registration::testing {

struct Room {
    sim::SceneSpec scene;
    std::vector<Scan> scans;
};

// seed, scanner count, step, range noise: the set-up is 3-4 scans, 3 mm noise.
inline const Room& room(std::uint64_t seed, int scanners, double stepDeg = 0.2, double noiseM = 0.003) {
    static std::map<std::tuple<std::uint64_t, int, double, double>, Room> cache;
    const auto key = std::make_tuple(seed, scanners, stepDeg, noiseM);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    Room r;
    sim::SceneOptions o;
    o.seed = seed;
    o.scannerCount = scanners;
    auto scene = sim::makeScene(o);
    if (!scene) throw std::runtime_error(scene.error().describe());
    r.scene = std::move(scene).value();
    sim::ScanOptions so;
    so.stepDeg = stepDeg;
    so.rangeNoiseM = noiseM;
    auto scans = sim::simulateScans(r.scene, so);
    if (!scans) throw std::runtime_error(scans.error().describe());
    r.scans = std::move(scans).value();
    return cache.emplace(key, std::move(r)).first->second;
}

// Truth in the registration's frame (scan 0 = world): scan0_from_scanK.
inline Eigen::Isometry3d truePose(const sim::SceneSpec& scene, std::size_t k) {
    return scene.scanners[0].worldFromScan.inverse() * scene.scanners[k].worldFromScan;
}
inline Eigen::Vector3d trueLocalCentre(const sim::SceneSpec& scene, std::size_t target, std::size_t k) {
    return scene.scanners[k].worldFromScan.inverse() * scene.targets[target].centre;
}

inline double angleRad(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}
inline double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// A random offset of exactly `lengthM` (a click that far from the centre).
inline Eigen::Vector3d offset(std::mt19937_64& rng, double lengthM) {
    std::normal_distribution<double> n(0, 1);
    Eigen::Vector3d d(n(rng), n(rng), n(rng));
    return d.normalized() * lengthM;
}

// A scene with this many scanners and targets (default set-up otherwise).
inline sim::SceneSpec sceneWith(std::uint64_t seed, int scanners, int targets) {
    sim::SceneOptions o;
    o.seed = seed;
    o.scannerCount = scanners;
    o.targetCount = targets;
    auto s = sim::makeScene(o);
    if (!s) throw std::runtime_error(s.error().describe());
    return std::move(s).value();
}

// Every visible target in every scan, true local centre plus Gaussian noise sigmaM per axis.
inline std::vector<Observation> noisyObservations(const sim::SceneSpec& scene, double sigmaM, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0, sigmaM);
    std::vector<Observation> out;
    for (std::size_t t = 0; t < scene.targets.size(); ++t)
        for (std::size_t k = 0; k < scene.scanners.size(); ++k)
            if (sim::targetVisible(scene, t, k))
                out.push_back({k, scene.targets[t].id, trueLocalCentre(scene, t, k) + Eigen::Vector3d(n(rng), n(rng), n(rng)), false});
    return out;
}

} // namespace scantag::registration::testing
