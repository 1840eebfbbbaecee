// scantag-bench-import: import throughput of our readers against PCL, Open3D and the fread floor,
// side by side on the same files in the same run.
//
//   scantag-bench-import [--points N] [--runs R] [--dir D] [--no-peers] [--only SUBSTRING]
//
// Every round reads every file with every tool (floor, ours, PCL, Open3D) in turn, so machine noise
// hits all of them alike; the table gives the median of the rounds. Files are written once into D
// (default /tmp/scantag-bench) and warmed into the page cache before the first round. Then one more
// load per reader measures its peak resident memory rise. Exit 0 when every file was read by our
// readers with the right point count, 1 otherwise, 2 for bad arguments.
#include "BenchFiles.h"
#include "Measure.h"
#include "PeerOpen3d.h"
#include "PeerPcl.h"
#include "core/io/ScanIO.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <thread>

using namespace scantag;
using namespace scantag::bench;
namespace fs = std::filesystem;

namespace {

struct Options {
    std::size_t points = 10'000'000;
    int runs = 3;
    fs::path dir = "/tmp/scantag-bench";
    bool peers = true;
    std::string only;
};

int usage(const char* why) {
    std::fprintf(stderr, "scantag-bench-import: %s\nusage: scantag-bench-import [--points N] [--runs R] [--dir D] [--no-peers] [--only SUBSTRING]\n", why);
    return 2;
}

std::optional<Options> parseArgs(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--points" || a == "--runs" || a == "--dir" || a == "--only") {
            const char* v = value();
            if (!v) return std::nullopt;
            if (a == "--points") o.points = std::strtoull(v, nullptr, 10);
            else if (a == "--runs") o.runs = std::atoi(v);
            else if (a == "--dir") o.dir = v;
            else o.only = v;
        } else if (a == "--no-peers") {
            o.peers = false;
        } else {
            return std::nullopt;
        }
    }
    if (o.points == 0 || o.runs < 1) return std::nullopt;
    return o;
}

// Seconds of each round, per tool, and what each tool returned.
struct Timings {
    std::map<std::string, std::vector<double>> seconds;
    std::map<std::string, std::optional<std::int64_t>> peakRise;
    std::map<std::string, std::string> problems;
};

const char* kFloor = "fread floor";
const char* kOurs = "ours";
const char* kPclBlob = "PCL blob";
const char* kPclTyped = "PCL XYZI";
const char* kOpen3d = "Open3D";

bool pclReads(const BenchFile& f) { return f.kind == "ply" || f.kind == "pcd"; }
bool open3dReads(const BenchFile& f) { return f.kind == "ply" || f.kind == "pcd" || f.kind == "pts" || f.kind == "xyz"; }

void note(Timings& t, const std::string& tool, const std::string& what) {
    if (!t.problems.count(tool)) t.problems[tool] = what;
}

// One timed load by our readers; false (and a problem noted) when it fails or loses points.
bool timeOurs(const BenchFile& f, Timings& t) {
    std::size_t got = 0;
    std::string error;
    const double s = secondsOf([&] {
        auto r = io::readScanFile(f.path);
        if (!r) error = r.error().describe();
        else
            for (const auto& scan : r->scans) got += scan.cloud.size();
    });
    if (!error.empty() || got != f.points) {
        note(t, kOurs, error.empty() ? "read " + std::to_string(got) + " of " + std::to_string(f.points) + " points" : error);
        return false;
    }
    t.seconds[kOurs].push_back(s);
    return true;
}

void timePcl(const BenchFile& f, Timings& t, bool typed) {
    const char* tool = typed ? kPclTyped : kPclBlob;
    Result<std::uint64_t> r = std::uint64_t(0);
    const double s = secondsOf([&] { r = typed ? pclLoadTyped(f.path, f.kind == "ply") : pclLoadBlob(f.path, f.kind == "ply"); });
    if (!r) return note(t, tool, r.error().message);
    if (r.value() != f.points) note(t, tool, "read " + std::to_string(r.value()) + " points");
    t.seconds[tool].push_back(s);
}

void timeOpen3d(const BenchFile& f, Timings& t) {
    const auto r = open3dRead(f.path);
    if (!r) return note(t, kOpen3d, "read_point_cloud failed");
    if (r->points != f.points) note(t, kOpen3d, "read " + std::to_string(r->points) + " points");
    t.seconds[kOpen3d].push_back(r->seconds);
    if (r->peakRiseBytes) t.peakRise[kOpen3d] = r->peakRiseBytes; // the last round's
}

template <typename F>
std::optional<std::int64_t> peakOf(F&& f) {
    PeakRss probe;
    if (!probe.start()) return std::nullopt;
    f();
    return probe.riseBytes();
}

std::string cell(double v, const char* fmt) {
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

} // namespace

int main(int argc, char** argv) {
    const auto opt = parseArgs(argc, argv);
    if (!opt) return usage("bad arguments");
    auto prepared = prepareFiles(opt->dir, opt->points);
    if (!prepared) {
        std::fprintf(stderr, "scantag-bench-import: %s\n", prepared.error().describe().c_str());
        return 1;
    }
    std::vector<BenchFile> files;
    for (const auto& f : prepared.value())
        if (opt->only.empty() || f.label.find(opt->only) != std::string::npos) files.push_back(f);
    const bool withOpen3d = opt->peers && open3dAvailable();
    if (opt->peers && !withOpen3d) std::fprintf(stderr, "bench: python3-open3d not importable by /usr/bin/python3; Open3D skipped\n");

    std::vector<Timings> timings(files.size());
    for (const auto& f : files) (void)freadWholeFile(f.path); // into the page cache
    bool ok = true;
    for (int round = 0; round < opt->runs; ++round) {
        std::fprintf(stderr, "bench: round %d of %d\n", round + 1, opt->runs);
        for (std::size_t k = 0; k < files.size(); ++k) {
            const BenchFile& f = files[k];
            Timings& t = timings[k];
            const std::size_t size = fs::file_size(f.path);
            std::size_t got = 0;
            t.seconds[kFloor].push_back(secondsOf([&] { got = freadWholeFile(f.path); }));
            if (got != size) note(t, kFloor, "fread got " + std::to_string(got) + " of " + std::to_string(size) + " bytes");
            ok = timeOurs(f, t) && ok;
            if (opt->peers && pclReads(f)) {
                timePcl(f, t, false);
                timePcl(f, t, true);
            }
            if (withOpen3d && open3dReads(f)) timeOpen3d(f, t);
        }
    }
    // Peak memory: one more load each, after the timed rounds.
    for (std::size_t k = 0; k < files.size(); ++k) {
        const BenchFile& f = files[k];
        Timings& t = timings[k];
        t.peakRise[kFloor] = peakOf([&] { (void)freadWholeFile(f.path); });
        t.peakRise[kOurs] = peakOf([&] { (void)io::readScanFile(f.path); });
        if (opt->peers && pclReads(f)) t.peakRise[kPclBlob] = peakOf([&] { (void)pclLoadBlob(f.path, f.kind == "ply"); });
    }

    std::printf("\n%zu points (xyz float + intensity + RGB), median of %d rounds, files warm in the page cache, %u hardware threads\n\n",
                opt->points, opt->runs, std::thread::hardware_concurrency());
    std::printf("| format | file MB | floor Mpt/s | ours Mpt/s | PCL blob Mpt/s | PCL XYZI Mpt/s | Open3D Mpt/s | ours / floor (time) | "
                "PCL best / ours (time) | Open3D / ours (time) | ours peak B/pt | PCL blob peak B/pt | Open3D peak B/pt |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    const double n = double(opt->points);
    for (std::size_t k = 0; k < files.size(); ++k) {
        const BenchFile& f = files[k];
        Timings& t = timings[k];
        auto med = [&](const char* tool) -> std::optional<double> {
            auto it = t.seconds.find(tool);
            if (it == t.seconds.end() || it->second.empty()) return std::nullopt;
            return median(it->second);
        };
        auto rate = [&](const char* tool) { auto m = med(tool); return m ? cell(n / *m / 1e6, "%.1f") : std::string("-"); };
        auto perPoint = [&](const char* tool) {
            auto it = t.peakRise.find(tool);
            return it != t.peakRise.end() && it->second ? cell(double(*it->second) / n, "%.1f") : std::string("-");
        };
        const auto ours = med(kOurs), floor = med(kFloor), o3d = med(kOpen3d);
        std::optional<double> pcl = med(kPclBlob);
        if (auto typed = med(kPclTyped); typed && (!pcl || *typed < *pcl)) pcl = typed;
        auto ratio = [&](std::optional<double> a, std::optional<double> b) { return a && b ? cell(*a / *b, "%.2f") : std::string("-"); };
        std::printf("| %s | %.1f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", f.label.c_str(),
                    double(fs::file_size(f.path)) / 1e6, rate(kFloor).c_str(), rate(kOurs).c_str(), rate(kPclBlob).c_str(),
                    rate(kPclTyped).c_str(), rate(kOpen3d).c_str(), ratio(ours, floor).c_str(), ratio(pcl, ours).c_str(),
                    ratio(o3d, ours).c_str(), perPoint(kOurs).c_str(), perPoint(kPclBlob).c_str(), perPoint(kOpen3d).c_str());
    }
    std::printf("\n");
    for (std::size_t k = 0; k < files.size(); ++k)
        for (const auto& [tool, what] : timings[k].problems) std::printf("note: %s, %s: %s\n", files[k].label.c_str(), tool.c_str(), what.c_str());
    return ok ? 0 : 1;
}
