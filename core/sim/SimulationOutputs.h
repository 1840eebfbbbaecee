#pragma once
// The simulator's files: ground truth JSON, RFID tag CSV, target picks CSV, and the writer that
// puts them next to the scan files. Formats are documented in docs/formats/simulator.md.
// All functions are reentrant; numbers are written locale-independently.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SceneSpec.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <vector>

namespace scantag::sim {

// The exact header of tags.csv.
inline constexpr const char* kTagsCsvHeader =
    "epc,element,kind,length_m,width_m,height_m,depth_m,area_m2,volume_m3,leg_length_m,leg_separation_m,openings,"
    "colour,x,y,z,label,rssi_dbm,antenna,read_count";
inline constexpr const char* kPicksCsvHeader = "target,scan,x_m,y_m,z_m";

// Everything known about the scene, including the scan parameters used, as a JSON document.
std::string groundTruthJson(const SceneSpec& scene, const ScanOptions& scanOptions);
std::string tagsCsv(const SceneSpec& scene);

// True when the straight line from scanner k to the target's centre meets nothing opaque except
// the target itself and its mount.
bool targetVisible(const SceneSpec& scene, std::size_t target, std::size_t scanner);
// One row per visible (target, scan): the centre in the scan's local frame plus Gaussian noise of
// sigma pickNoiseM per axis, drawn from a hash of (seed, target, scan). Numbers round-trip exactly.
std::string picksCsv(const SceneSpec& scene, double pickNoiseM, std::uint64_t seed);

struct OutputOptions {
    bool writePtx = true;
    bool writePly = true;
    double pickNoiseM = 0.002;
    std::uint64_t pickSeed = 0; // 0: the scene seed
};

// Writes scan_NN.ptx / scan_NN.ply per scan, ground_truth.json, tags.csv and picks.csv into dir
// (created if missing). Errors: IoError naming the file that could not be written; Cancelled.
Status writeSimulation(const std::filesystem::path& dir, const SceneSpec& scene, const ScanOptions& scanOptions,
                       const std::vector<Scan>& scans, const OutputOptions& outputOptions, const TaskContext& ctx = {});

} // namespace scantag::sim
