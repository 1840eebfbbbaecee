// scantag-sim: generate a furnished room from a seed, scan it from 2..4 set-ups and write the
// survey folder. Exit codes: 0 ok, 1 failure (one line on stderr naming the problem), 2 usage.
#include "core/sim/RigSimulator.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/SimulationOutputs.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

int fail(const scantag::Error& e) {
    std::cerr << "scantag-sim: " << e.describe() << "\n";
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    using namespace scantag;
    CLI::App app{"ScanTag scene simulator: a furnished room, its laser scans, RFID tags and ground truth"};
    std::string outDir, layoutText = "rect", formats = "ptx,ply";
    std::uint64_t seed = 1;
    int scans = 3;
    double stepDeg = 0.2, noiseMm = 3.0, pickNoiseMm = 2.0;
    bool noFurniture = false, moldings = false, quiet = false;
    std::string rig = "none";
    app.add_option("--out", outDir, "Output folder (created if missing)")->required();
    app.add_option("--seed", seed, "Scene seed; the same seed gives identical output");
    app.add_option("--layout", layoutText, "Room layout")->check(CLI::IsMember({"rect", "L", "skew"}));
    app.add_option("--scans", scans, "Number of scanner set-ups")->check(CLI::Range(2, 4));
    app.add_option("--step-deg", stepDeg, "Angular step in degrees")->check(CLI::Range(0.01, 5.0));
    app.add_option("--noise-mm", noiseMm, "Range noise sigma in millimetres")->check(CLI::Range(0.0, 100.0));
    app.add_option("--pick-noise-mm", pickNoiseMm, "Target pick noise sigma in millimetres")->check(CLI::Range(0.0, 100.0));
    app.add_option("--formats", formats, "Scan file formats, comma separated: ptx, ply");
    app.add_flag("--no-furniture", noFurniture, "Empty room: walls, openings, targets only");
    app.add_flag("--moldings", moldings, "Add skirting boards, a crown molding (most rooms) and architraves");
    app.add_flag("--quiet", quiet, "No progress on stderr");
    app.add_option("--rig", rig, "Also write raw 2D-LiDAR rig logs (rig_rotating.csv, rig_trolley.csv)")
        ->check(CLI::IsMember({"none", "rotating", "trolley", "both"}));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

    sim::OutputOptions out;
    out.writePtx = out.writePly = false;
    std::stringstream list(formats);
    for (std::string f; std::getline(list, f, ',');) {
        if (f == "ptx") out.writePtx = true;
        else if (f == "ply") out.writePly = true;
        else {
            std::cerr << "scantag-sim: --formats: '" << f << "' is not ptx or ply\n";
            return 2;
        }
    }
    out.pickNoiseM = pickNoiseMm * 1e-3;

    const auto started = std::chrono::steady_clock::now();
    sim::SceneOptions sceneOptions;
    sceneOptions.seed = seed;
    sceneOptions.layout = sim::parseLayout(layoutText).value(); // already checked by CLI11
    sceneOptions.scannerCount = scans;
    sceneOptions.furnished = !noFurniture;
    sceneOptions.moldings = moldings;
    auto scene = sim::makeScene(sceneOptions);
    if (!scene) return fail(scene.error());

    sim::ScanOptions scanOptions;
    scanOptions.stepDeg = stepDeg;
    scanOptions.rangeNoiseM = noiseMm * 1e-3;
    TaskContext ctx;
    int lastPercent = -1;
    if (!quiet)
        ctx.progress = [&lastPercent](double f) {
            const int p = int(f * 100);
            if (p != lastPercent) {
                lastPercent = p;
                std::fprintf(stderr, "\rscantag-sim: %3d%%", p);
                if (p == 100) std::fputc('\n', stderr);
            }
        };
    auto simulated = sim::simulateScans(*scene, scanOptions, ctx.sub(0.0, 0.7));
    if (!simulated) return fail(simulated.error());
    if (Status st = sim::writeSimulation(outDir, *scene, scanOptions, *simulated, out, ctx.sub(0.7, 1.0)); !st)
        return fail(st.error());

    // After the survey folder, so the other outputs are the same with and without --rig.
    if (rig == "rotating" || rig == "both") {
        auto log = sim::simulateRotatingPlatformLog(*scene, sim::RotatingRigOptions{});
        if (!log) return fail(log.error());
        if (Status st = sim::writeRigLog(std::filesystem::path(outDir) / "rig_rotating.csv", *log); !st) return fail(st.error());
        std::printf("scantag-sim: rig_rotating.csv, %zu returns\n", log->truthWorld.size());
    }
    if (rig == "trolley" || rig == "both") {
        auto log = sim::simulateTrolleyLog(*scene, sim::TrolleyRigOptions{});
        if (!log) return fail(log.error());
        if (Status st = sim::writeRigLog(std::filesystem::path(outDir) / "rig_trolley.csv", *log); !st) return fail(st.error());
        std::printf("scantag-sim: rig_trolley.csv, %zu returns\n", log->truthWorld.size());
    }

    std::size_t points = 0;
    for (const auto& s : *simulated) points += s.cloud.size();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf("scantag-sim: %zu scans, %zu points, %.2f s -> %s\n", simulated->size(), points, seconds,
                outDir.c_str());
    return 0;
}
