#pragma once
// Shared helpers for the simulator tests: a default scene scanned coarsely, cached per process so
// the suite stays fast.
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace scantag::sim::testing {

inline SceneSpec sceneOrDie(const SceneOptions& o) {
    auto s = makeScene(o);
    if (!s) throw std::runtime_error(s.error().describe());
    return std::move(s).value();
}

struct Scanned {
    SceneSpec scene;
    std::vector<SimulatedScan> scans;
};

// Scene for seed/layout scanned at stepDeg with rangeNoiseM; cached by all four.
inline const Scanned& scanned(std::uint64_t seed, RoomLayout layout, double stepDeg, double noiseM) {
    static std::map<std::tuple<std::uint64_t, int, double, double>, Scanned> cache;
    const auto key = std::make_tuple(seed, int(layout), stepDeg, noiseM);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Scanned s;
    SceneOptions o;
    o.seed = seed;
    o.layout = layout;
    s.scene = sceneOrDie(o);
    ScanOptions so;
    so.stepDeg = stepDeg;
    so.rangeNoiseM = noiseM;
    auto r = simulateScansLabelled(s.scene, so);
    if (!r) throw std::runtime_error(r.error().describe());
    s.scans = std::move(r).value();
    return cache.emplace(key, std::move(s)).first->second;
}

inline Eigen::Vector3d worldPoint(const SceneSpec& scene, std::size_t scan, const SimulatedScan& s, std::size_t i) {
    return scene.scanners[scan].worldFromScan * s.scan.cloud.pointD(i);
}

inline const Primitive& primitiveOf(const SceneSpec& scene, const SimulatedScan& s, std::size_t i) {
    return scene.primitives[std::size_t(s.primitiveOfPoint[i])];
}

inline std::size_t wallIndex(const SceneSpec& scene, const std::string& id) {
    for (std::size_t w = 0; w < scene.walls.size(); ++w)
        if (scene.walls[w].id == id) return w;
    throw std::runtime_error("no wall " + id);
}

inline double planeDistance(const Eigen::Vector4d& plane, const Eigen::Vector3d& p) {
    return plane.head<3>().dot(p) + plane[3];
}

inline std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::string cur;
    for (char c : line) {
        if (c == ',') { cells.push_back(cur); cur.clear(); }
        else cur += c;
    }
    cells.push_back(cur);
    return cells;
}

inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == '\n') { out.push_back(cur); cur.clear(); }
        else cur += c;
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

} // namespace scantag::sim::testing
