#pragma once
// Shared by the project-file tests and the crash-test child: a full ProjectContent built from the
// simulator (scans, tags, picks, a registration solved from them) plus records for the tables
// later stages fill, and a bit-exact comparison of two contents.
#include "core/project/ProjectStore.h"
#include "core/registration/PickRegistration.h"
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"

#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

namespace scantag::project::testing {

template <typename T>
T orThrow(Result<T> r) {
    if (!r) throw std::runtime_error(r.error().describe());
    return std::move(r).value();
}

// An unorganised scan with every optional attribute, a large origin offset and a tilted pose, so
// the fields the simulator does not produce are covered too.
inline Scan syntheticScan(const std::string& name, std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(-20.f, 20.f);
    Scan s;
    s.name = name;
    s.sourceFile = "/data/site/" + name + ".e57";
    s.worldFromScan = Eigen::Translation3d(512345.125, 5401234.5, 101.25) *
                      Eigen::AngleAxisd(0.3 + double(seed % 7), Eigen::Vector3d(0.2, -0.4, 1).normalized());
    s.scannerOrigin = {0.01, -0.02, 1.55};
    s.cloud.origin = {512300, 5401200, 100};
    s.cloud.reserve(n, true, true, true);
    for (std::size_t i = 0; i < n; ++i) {
        s.cloud.positions.emplace_back(u(rng), u(rng), u(rng) * 0.1f);
        s.cloud.intensity.push_back(float(rng() % 4096) / 4095.f);
        s.cloud.rgb.push_back({std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())});
        s.cloud.normals.push_back(Eigen::Vector3f(u(rng), u(rng), 1).normalized());
    }
    return s;
}

// A scene scanned coarsely (organised xyz + intensity), its tags and picks, and a registration.
inline ProjectContent simulatedContent(std::uint64_t seed, double stepDeg) {
    sim::SceneOptions o;
    o.seed = seed;
    const auto scene = orThrow(sim::makeScene(o));
    sim::ScanOptions so;
    so.stepDeg = stepDeg;
    ProjectContent c;
    auto scans = orThrow(sim::simulateScans(scene, so));
    for (auto& s : scans) {
        s.sourceFile = "/survey/" + s.name + ".ptx";
        c.sourceChecksums[s.name] = "xxh64:00000000000000" + std::to_string(10 + (&s - scans.data()));
        c.scans.push_back(std::make_shared<const Scan>(std::move(s)));
    }
    c.tags = orThrow(rfid::parseTagTable(sim::tagsCsv(scene), "tags.csv"));
    c.tags.front().firstSeenUs = 1765600000000000; // no CSV column: the project must keep them anyway
    c.tags.front().lastSeenUs = 1765600000123456;
    c.picks = orThrow(registration::parsePicksCsv(sim::picksCsv(scene, 0.002, seed), "picks.csv"));
    std::vector<std::string> names;
    for (const auto& s : c.scans) names.push_back(s->name);
    const auto reg = orThrow(registration::registerFromPicks(names, c.picks));
    RegistrationRecord r{0, "picks, " + std::to_string(names.size()) + " scans", "pick-chain", reg.rmsM, {}, reg.targets};
    for (std::size_t i = 0; i < names.size(); ++i) r.poses.push_back({names[i], reg.worldFromScan[i], ""});
    r.poses.push_back({"scan_missing", std::nullopt, "scan_missing: no picks"});
    c.registrations.push_back(r);
    for (const auto& t : reg.targets) c.targets.push_back({t.id, t.id == "T2" ? "north corner" : "", t.id == "T3"});
    c.metadata = {{"name", "Simulated room " + std::to_string(seed)}, {"operator", "Zoë"}, {"units", "m"}};
    c.elements = {{1, "wall", R"({"id":"W1","plane":[1,0,0,-2.5]})"}, {2, "wall", R"({"id":"W2"})"},
                  {3, "opening", R"({"kind":"door","wall":"W1"})"}};
    c.corrections = {{1, 1, "move-wall", R"({"offset_m":0.012})"}, {2, 3, "delete-opening", "{}"}};
    c.fittedObjects = {{10, "table", R"({"length_m":1.6,"width_m":0.8})"}, {11, "chair", R"({"legs":4})"}};
    c.reviewDecisions = {{10, Decision::Accepted, ""}, {11, Decision::Rejected, "wrong height"}};
    ParameterSet p("detection", {ParamSpec::real("voxel_size_m", "Voxel size", "m", 0.02, 0.001, 1),
                                 ParamSpec::integer("min_points", "Minimum points", "", 500, 1, 1000000)});
    (void)p.set("voxel_size_m", 0.035);
    c.parameterSets[p.name()] = p.toJson();
    std::string bytes(300, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 7);
    c.undoCheckpoints = {{1, "Rename target T2", bytes}, {2, "Exclude target T3", std::string("\0\x01\xff", 3)}};
    return c;
}

inline bool sameBytes(const void* a, const void* b, std::size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; }

// Bit-exact equality of two clouds; a description of the first difference, or empty.
inline std::string cloudDifference(const Cloud& a, const Cloud& b) {
    if (a.size() != b.size()) return "point count " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    if (!sameBytes(a.origin.data(), b.origin.data(), 24)) return "origin";
    if (!sameBytes(a.positions.data(), b.positions.data(), a.size() * 12)) return "positions";
    if (a.intensity.size() != b.intensity.size() || !sameBytes(a.intensity.data(), b.intensity.data(), a.intensity.size() * 4))
        return "intensity";
    if (a.rgb.size() != b.rgb.size() || !sameBytes(a.rgb.data(), b.rgb.data(), a.rgb.size() * 3)) return "rgb";
    if (a.normals.size() != b.normals.size() || !sameBytes(a.normals.data(), b.normals.data(), a.normals.size() * 12))
        return "normals";
    if (a.grid.rows != b.grid.rows || a.grid.cols != b.grid.cols || a.grid.cellToPoint != b.grid.cellToPoint) return "grid";
    return {};
}

inline std::string scanDifference(const Scan& a, const Scan& b) {
    if (a.name != b.name) return "name " + a.name + " vs " + b.name;
    if (a.sourceFile != b.sourceFile) return a.name + ": source file";
    if (!sameBytes(a.worldFromScan.matrix().data(), b.worldFromScan.matrix().data(), 128)) return a.name + ": pose";
    if (!sameBytes(a.scannerOrigin.data(), b.scannerOrigin.data(), 24)) return a.name + ": scanner origin";
    const auto d = cloudDifference(a.cloud, b.cloud);
    return d.empty() ? d : a.name + ": " + d;
}

inline bool samePose(const std::optional<Eigen::Isometry3d>& a, const std::optional<Eigen::Isometry3d>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || sameBytes(a->matrix().data(), b->matrix().data(), 128);
}

// Empty when equal; otherwise what differs first.
inline std::string contentDifference(const ProjectContent& a, const ProjectContent& b) {
    if (a.metadata != b.metadata) return "metadata";
    if (a.scans.size() != b.scans.size()) return "scan count";
    for (std::size_t i = 0; i < a.scans.size(); ++i)
        if (auto d = scanDifference(*a.scans[i], *b.scans[i]); !d.empty()) return d;
    if (a.sourceChecksums != b.sourceChecksums) return "source checksums";
    if (a.picks.size() != b.picks.size()) return "pick count";
    for (std::size_t i = 0; i < a.picks.size(); ++i)
        if (a.picks[i].target != b.picks[i].target || a.picks[i].scan != b.picks[i].scan ||
            !sameBytes(a.picks[i].local.data(), b.picks[i].local.data(), 24))
            return "pick " + std::to_string(i);
    if (a.targets != b.targets) return "targets";
    if (a.registrations.size() != b.registrations.size()) return "registration count";
    for (std::size_t i = 0; i < a.registrations.size(); ++i) {
        const auto &x = a.registrations[i], &y = b.registrations[i];
        if (x.label != y.label || x.method != y.method || !sameBytes(&x.rmsM, &y.rmsM, 8)) return "registration header";
        if (x.poses.size() != y.poses.size() || x.targets.size() != y.targets.size()) return "registration sizes";
        for (std::size_t k = 0; k < x.poses.size(); ++k)
            if (x.poses[k].scan != y.poses[k].scan || x.poses[k].reason != y.poses[k].reason ||
                !samePose(x.poses[k].worldFromScan, y.poses[k].worldFromScan))
                return "registration pose " + std::to_string(k);
        for (std::size_t k = 0; k < x.targets.size(); ++k)
            if (x.targets[k].id != y.targets[k].id || x.targets[k].observations != y.targets[k].observations ||
                !sameBytes(&x.targets[k].residualM, &y.targets[k].residualM, 8))
                return "registration target " + std::to_string(k);
    }
    if (a.tags != b.tags) return "tags";
    for (std::size_t i = 0; i < a.tags.size(); ++i)
        if (a.tags[i].firstSeenUs != b.tags[i].firstSeenUs || a.tags[i].lastSeenUs != b.tags[i].lastSeenUs)
            return "tag seen times";
    if (a.elements != b.elements) return "elements";
    if (a.corrections != b.corrections) return "corrections";
    if (a.fittedObjects != b.fittedObjects) return "fitted objects";
    if (a.reviewDecisions != b.reviewDecisions) return "review decisions";
    if (a.parameterSets != b.parameterSets) return "parameter sets";
    if (a.undoCheckpoints != b.undoCheckpoints) return "undo checkpoints";
    return {};
}

} // namespace scantag::project::testing
