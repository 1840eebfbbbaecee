#include "core/sim/SimulationOutputs.h"

#include "core/base/FileIO.h"
#include "core/io/ScanIO.h"

#include <system_error>

namespace scantag::sim {

namespace {

Status writeText(const std::filesystem::path& file, const std::string& text) { return writeWholeFile(file, text, "simulator"); }

} // namespace

Status writeSimulation(const std::filesystem::path& dir, const SceneSpec& scene, const ScanOptions& scanOptions,
                       const std::vector<Scan>& scans, const OutputOptions& o, const TaskContext& ctx) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return makeError(ErrorCode::IoError, "simulator: " + dir.string() + ": cannot create folder: " + ec.message());
    const double files = double(scans.size()) * ((o.writePtx ? 1 : 0) + (o.writePly ? 1 : 0)) + 1;
    double done = 0;
    for (const Scan& scan : scans) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "simulator: writing cancelled before " + scan.name);
        if (o.writePtx) {
            const TaskContext sub = ctx.sub(done / files, (done + 1) / files);
            if (Status st = io::writePtx(dir / (scan.name + ".ptx"), {&scan}, sub); !st) return st;
            ++done;
        }
        if (o.writePly) {
            const TaskContext sub = ctx.sub(done / files, (done + 1) / files);
            if (Status st = io::writePly(dir / (scan.name + ".ply"), scan, true, sub); !st) return st;
            ++done;
        }
    }
    if (Status st = writeText(dir / "ground_truth.json", groundTruthJson(scene, scanOptions)); !st) return st;
    if (Status st = writeText(dir / "tags.csv", tagsCsv(scene)); !st) return st;
    if (Status st = writeText(dir / "picks.csv", picksCsv(scene, o.pickNoiseM, o.pickSeed)); !st) return st;
    ctx.report(1.0);
    return {};
}

} // namespace scantag::sim
