#pragma once
// Shared by the structure tests: simulated rooms with known truth, scanned once per process, with
// the scans placed at their true poses (registration is another stage's job).
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"
#include "core/structure/StructureDetector.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace scantag::structure::testing {

struct Room {
    sim::SceneSpec scene;
    std::vector<Scan> scans;
    std::vector<rfid::TagRecord> tags; // the room's tags.csv, through the canonical reader
};

// The scene's scans (3 mm range noise), each placed at its true pose.
inline std::vector<Scan> scansAtTruePoses(const sim::SceneSpec& scene, double stepDeg = 0.2) {
    sim::ScanOptions so;
    so.stepDeg = stepDeg;
    so.rangeNoiseM = 0.003;
    auto scans = sim::simulateScans(scene, so);
    if (!scans) throw std::runtime_error(scans.error().describe());
    for (std::size_t k = 0; k < scans->size(); ++k) (*scans)[k].worldFromScan = scene.scanners[k].worldFromScan;
    return std::move(scans).value();
}

// detectStructure with default parameters and no tags; throws on failure.
inline StructureResult detectedWithDefaults(std::span<const Scan> scans) {
    auto res = detectStructure(scans, StructureParams{}, {});
    if (!res) throw std::runtime_error(res.error().describe());
    return std::move(res).value();
}

inline const Room& room(sim::RoomLayout layout, std::uint64_t seed, double stepDeg = 0.2, bool moldings = false) {
    static std::map<std::tuple<int, std::uint64_t, double, bool>, Room> cache;
    const auto key = std::make_tuple(int(layout), seed, stepDeg, moldings);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    Room r;
    sim::SceneOptions o;
    o.seed = seed;
    o.layout = layout;
    o.moldings = moldings;
    auto scene = sim::makeScene(o);
    if (!scene) throw std::runtime_error(scene.error().describe());
    r.scene = std::move(scene).value();
    r.scans = scansAtTruePoses(r.scene, stepDeg);
    auto tags = rfid::parseTagTable(sim::tagsCsv(r.scene), "tags.csv");
    if (!tags) throw std::runtime_error(tags.error().describe());
    r.tags = std::move(tags).value();
    // tags.csv holds positions in scan 0's frame (a real run's world); these scans sit at their
    // true poses in the room frame, so the tags go there too, or their positions mislead.
    for (auto& t : r.tags)
        if (t.position) t.position = r.scene.scanners.front().worldFromScan * *t.position;
    return cache.emplace(key, std::move(r)).first->second;
}

// detectStructure on room(layout, seed, 0.2, moldings) with default parameters, with or without
// the room's tags; once per process.
inline const StructureResult& detected(sim::RoomLayout layout, std::uint64_t seed, bool moldings, bool withTags) {
    static std::map<std::tuple<int, std::uint64_t, bool, bool>, StructureResult> cache;
    const auto key = std::make_tuple(int(layout), seed, moldings, withTags);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    const auto& r = room(layout, seed, 0.2, moldings);
    std::vector<rfid::TagRecord> none;
    auto res = detectStructure(r.scans, StructureParams{}, withTags ? std::span<const rfid::TagRecord>(r.tags)
                                                                    : std::span<const rfid::TagRecord>(none));
    if (!res) throw std::runtime_error(res.error().describe());
    return cache.emplace(key, std::move(res).value()).first->second;
}

inline double angleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// The detected wall that lies on the same line as the true one (same facing, close), or null.
inline const Wall* matchWall(const StructureResult& r, const sim::WallSpec& truth) {
    const Eigen::Vector2d n = truth.plane.head<2>();
    const Eigen::Vector2d mid = 0.5 * (truth.start + truth.end);
    const Wall* best = nullptr;
    double bestD = 0.25;
    for (const Wall& w : r.walls) {
        if (angleDeg(w.plane.head<2>(), n) > 5) continue;
        const double d = std::abs(w.plane.head<2>().dot(mid) + w.plane.w());
        const double u = (mid - w.start).dot((w.end - w.start).normalized());
        if (u < 0 || u > (w.end - w.start).norm()) continue;
        if (d < bestD) { bestD = d; best = &w; }
    }
    return best;
}

inline const Opening* matchOpening(const StructureResult& r, const sim::OpeningSpec& truth) {
    const Opening* best = nullptr;
    double bestD = 0.6;
    for (const Opening& o : r.openings) {
        const double d = (o.centre - truth.centre).head<2>().norm();
        if (d < bestD) { bestD = d; best = &o; }
    }
    return best;
}

// What the detected wall's label image holds under a true opening, for failure messages.
inline std::string labelsUnder(const StructureResult& r, const sim::SceneSpec& scene, const sim::OpeningSpec& to) {
    const sim::WallSpec* tw = nullptr;
    for (const auto& w : scene.walls) if (w.id == to.wall) tw = &w;
    const Wall* w = tw ? matchWall(r, *tw) : nullptr;
    if (!w) return "no detected wall";
    const auto& img = w->labels;
    const double u = (to.centre.head<2>() - w->start).dot((w->end - w->start).normalized());
    std::size_t n[4] = {0, 0, 0, 0};
    for (int row = int(to.sillM / img.cellM); row < int((to.sillM + to.heightM) / img.cellM) && row < img.rows; ++row)
        for (int col = int((u - 0.5 * to.widthM) / img.cellM); col < int((u + 0.5 * to.widthM) / img.cellM); ++col)
            if (col >= 0 && col < img.cols) ++n[int(img.at(col, row))];
    return w->id + " unseen " + std::to_string(n[0]) + " empty " + std::to_string(n[1]) + " occupied " + std::to_string(n[2]) +
           " occluded " + std::to_string(n[3]);
}

inline OpeningKind kindOf(sim::OpeningType t) {
    return t == sim::OpeningType::Door ? OpeningKind::Door : t == sim::OpeningType::Window ? OpeningKind::Window : OpeningKind::Hole;
}

} // namespace scantag::structure::testing
