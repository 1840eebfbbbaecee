// Project-file throughput against our binary PLY writer and reader on the same points, side by
// side in one run (docs/formats/project.md quotes its output). Not a test: run it by hand.
//   bench_project [--points N] [--dir DIR] [--runs R]
// Points: a simulated furnished room (3 scans), merged into one world-frame cloud of xyz float
// + intensity, cut to N points (default 20,000,000). Every figure is the median of R runs
// (default 3) with the files warm in the page cache; MB/s counts raw point bytes (16 per point).
#include "core/io/ScanIO.h"
#include "core/project/ProjectStore.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace scantag;
using Clock = std::chrono::steady_clock;

namespace {

double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

// Median wall seconds of `runs` runs; `cpu` gets the median process CPU seconds (all threads),
// which tells a CPU-bound step from one waiting on a machine other processes are loading.
double medianSeconds(int runs, const std::function<void()>& body, double& cpu) {
    std::vector<double> t, c;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = Clock::now();
        const double c0 = cpuSeconds();
        body();
        c.push_back(cpuSeconds() - c0);
        t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    std::sort(c.begin(), c.end());
    cpu = c[c.size() / 2];
    return t[t.size() / 2];
}

[[noreturn]] void die(const Error& e) {
    std::fprintf(stderr, "bench_project: %s\n", e.describe().c_str());
    std::exit(1);
}

Scan roomCloud(std::size_t wanted) {
    sim::SceneOptions so;
    so.seed = 1;
    auto scene = sim::makeScene(so);
    if (!scene) die(scene.error());
    sim::ScanOptions opt;
    // Panoramic scans over 150 degrees of elevation: 3 scans give about 3 * (360/s) * (150/s) rays.
    opt.stepDeg = std::sqrt(3.0 * 360.0 * 150.0 / (double(wanted) * 1.05));
    const auto t0 = Clock::now();
    auto scans = sim::simulateScans(*scene, opt);
    if (!scans) die(scans.error());
    std::fprintf(stderr, "simulated 3 scans at %.4f deg in %.1f s\n", opt.stepDeg,
                 std::chrono::duration<double>(Clock::now() - t0).count());
    Scan merged;
    merged.name = "room";
    for (const auto& s : *scans)
        for (std::size_t i = 0; i < s.cloud.size() && merged.cloud.size() < wanted; ++i) {
            merged.cloud.positions.push_back((s.worldFromScan * s.cloud.pointD(i)).cast<float>());
            merged.cloud.intensity.push_back(s.cloud.intensity[i]);
        }
    return merged;
}

} // namespace

int main(int argc, char** argv) {
    std::size_t points = 20000000;
    fs::path dir = fs::temp_directory_path() / "scantag-bench-project";
    int runs = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--points") points = std::stoull(argv[i + 1]);
        else if (a == "--dir") dir = argv[i + 1];
        else if (a == "--runs") runs = std::stoi(argv[i + 1]);
    }
    fs::create_directories(dir);
    const Scan scan = roomCloud(points);
    const double rawMB = double(scan.cloud.size()) * 16 / 1e6;
    std::printf("points: %zu (xyz float + intensity), raw %.1f MB\n", scan.cloud.size(), rawMB);

    const fs::path proj = dir / "bench.stproj", ply = dir / "bench.ply";
    auto removeProject = [&] {
        for (const char* s : {"", "-wal", "-shm"}) fs::remove(proj.string() + s);
    };
    project::ProjectContent content;
    content.scans.push_back(std::make_shared<const Scan>(scan));
    double saveSCpu = 0;
    const double saveS = medianSeconds(runs, [&] {
        removeProject();
        if (auto st = project::saveProject(proj, content); !st) die(st.error());
    }, saveSCpu);
    const auto projBytes = fs::file_size(proj);
    std::size_t loaded = 0;
    double openSCpu = 0;
    const double openS = medianSeconds(runs, [&] {
        auto store = project::ProjectStore::open(proj, project::Access::ReadOnly);
        if (!store) die(store.error());
        auto s = (*store)->loadScan("room");
        if (!s) die(s.error());
        loaded = s->cloud.size();
    }, openSCpu);
    double plyWriteSCpu = 0;
    const double plyWriteS = medianSeconds(runs, [&] {
        if (auto st = io::writePly(ply, scan); !st) die(st.error());
    }, plyWriteSCpu);
    const auto plyBytes = fs::file_size(ply);
    double plyReadSCpu = 0;
    const double plyReadS = medianSeconds(runs, [&] {
        auto r = io::readPly(ply);
        if (!r) die(r.error());
        loaded = r->scans[0].cloud.size();
    }, plyReadSCpu);
    (void)loaded;

    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) < 0) load[0] = -1;
    std::printf("load average during the run: %.1f (2 cores)\n", load[0]);
    std::printf("%-24s %8s %8s %9s %8s %12s %9s\n", "operation", "wall s", "cpu s", "MB/s raw", "MB/cpu-s", "file bytes",
                "bytes/pt");
    auto row = [&](const char* what, double wall, double cpu, std::uintmax_t bytes) {
        std::printf("%-24s %8.3f %8.3f %9.0f %8.0f", what, wall, cpu, rawMB / wall, rawMB / cpu);
        if (bytes) std::printf(" %12ju %9.2f", bytes, double(bytes) / double(scan.cloud.size()));
        std::printf("\n");
    };
    row("project save (.stproj)", saveS, saveSCpu, std::uintmax_t(projBytes));
    row("project open + load", openS, openSCpu, 0);
    row("PLY write (binary)", plyWriteS, plyWriteSCpu, std::uintmax_t(plyBytes));
    row("PLY read", plyReadS, plyReadSCpu, 0);
    std::printf("project / PLY size: %.3f; save / PLY write time: %.2f; open / PLY read time: %.2f\n",
                double(projBytes) / double(plyBytes), saveS / plyWriteS, openS / plyReadS);
    removeProject();
    fs::remove(ply);
    return 0;
}
