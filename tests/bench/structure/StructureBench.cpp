// Structure detection benchmark: per-stage wall time on simulated rooms of growing size, our
// voxel grid against PCL's VoxelGrid on the same merged cloud in the same run, and accuracy
// against ground truth. Usage:
//   scantag-bench-structure [--steps 0.16,0.08] [--layout rect|L|skew] [--seed N] [--scans 2..4]
//                           [--voxel-peer 0.02] [--threads 2] [--moldings 0|1] [--check 1]
// With --check 1 (the CTest smoke run) the run fails, exit 3, when its accuracy against the ground
// truth or its agreement with PCL's voxel grid and outlier filter is worse than the limits in
// smokeChecks(); each limit is a small multiple of what the smoke run measures (docs/benchmarks.md).
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"
#include "core/sim/SimulationOutputs.h"
#include "core/structure/Preprocess.h"
#include "core/structure/StructureDetector.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace scantag;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Accuracy {
    double wallOffsetM = 0, wallAngleDeg = 0, endpointM = 0, floorM = 0, ceilingM = 0;
    double openingSizeM = 0, openingCentreM = 0, taggedSizeM = 0, taggedCentreM = 0, firmSizeM = 0, firmCentreM = 0;
    int taggedWallsWithEpc = 0;
    int wallsTruth = 0, wallsFound = 0, openingsTruth = 0, openingsMatched = 0, kindsRight = 0, openingsFound = 0;
    // Moldings: profile and depth errors; a run's length error beyond [length - hidden, length].
    int moldingsTruth = 0, moldingsMatched = 0, moldingsFound = 0;
    double moldingProfileM = 0, moldingDepthM = 0, moldingLengthM = 0;
};


void accuracy(const sim::SceneSpec& truth, const structure::StructureResult& r, const structure::StructureResult& tagged, Accuracy& a) {
    a.floorM = std::abs(r.floor.z - truth.floorZ);
    a.ceilingM = std::abs(r.ceiling.z - truth.ceilingZ);
    a.wallsTruth = int(truth.walls.size());
    a.wallsFound = int(r.walls.size());
    std::map<std::string, std::string> wallOf, openingOf; // truth id -> detected id
    for (const auto& tw : truth.walls) {
        const Eigen::Vector2d mid = 0.5 * (tw.start + tw.end);
        const structure::Wall* best = nullptr;
        double bestD = 0.25;
        for (const auto& w : r.walls) {
            if (w.plane.head<2>().dot(tw.plane.head<2>()) < std::cos(5 * M_PI / 180)) continue;
            const double d = std::abs(w.plane.head<2>().dot(mid) + w.plane.w());
            if (d < bestD) { bestD = d; best = &w; }
        }
        if (!best) continue;
        wallOf[tw.id] = best->id;
        const double ang = std::acos(std::min(1.0, best->plane.head<2>().dot(tw.plane.head<2>()))) * 180 / M_PI;
        a.wallAngleDeg = std::max(a.wallAngleDeg, ang);
        for (const auto& e : {tw.start, tw.end}) a.wallOffsetM = std::max(a.wallOffsetM, std::abs(best->plane.head<2>().dot(e) + best->plane.w()));
        a.endpointM = std::max({a.endpointM, (best->start - tw.start).norm(), (best->end - tw.end).norm()});
    }
    a.openingsTruth = int(truth.openings.size());
    a.taggedWallsWithEpc = 0;
    for (const auto& w : tagged.walls) a.taggedWallsWithEpc += !w.tag.empty();
    a.openingsFound = int(r.openings.size());
    for (const auto& to : truth.openings) {
        auto nearest = [&](const structure::StructureResult& res) -> const structure::Opening* {
            const structure::Opening* b = nullptr;
            double bd = 0.6;
            for (const auto& o : res.openings)
                if (double d = (o.centre - to.centre).head<2>().norm(); d < bd) { bd = d; b = &o; }
            return b;
        };
        const auto* o = nearest(r);
        const auto* t = nearest(tagged);
        if (!o) continue;
        openingOf[to.id] = o->id;
        ++a.openingsMatched;
        const bool kindRight = (to.type == sim::OpeningType::Door && o->kind == structure::OpeningKind::Door) ||
                               (to.type == sim::OpeningType::Window && o->kind == structure::OpeningKind::Window) ||
                               (to.type == sim::OpeningType::Hole && o->kind == structure::OpeningKind::Hole);
        a.kindsRight += kindRight;
        a.openingSizeM = std::max({a.openingSizeM, std::abs(o->widthM() - to.widthM), std::abs(o->heightM() - to.heightM)});
        a.openingCentreM = std::max(a.openingCentreM, (o->centre - to.centre).norm());
        if (o->firmLeft && o->firmRight && o->firmBottom && o->firmTop) {
            a.firmSizeM = std::max({a.firmSizeM, std::abs(o->widthM() - to.widthM), std::abs(o->heightM() - to.heightM)});
            a.firmCentreM = std::max(a.firmCentreM, (o->centre - to.centre).norm());
        }
        if (t) {
            a.taggedSizeM = std::max({a.taggedSizeM, std::abs(t->widthM() - to.widthM), std::abs(t->heightM() - to.heightM)});
            a.taggedCentreM = std::max(a.taggedCentreM, (t->centre - to.centre).norm());
        }
    }
    a.moldingsTruth = int(truth.moldings.size());
    a.moldingsFound = int(r.moldings.size());
    for (const auto& tm : truth.moldings) {
        const auto kind = structure::parseMoldingKind(tm.kind).value();
        const auto wall = wallOf.find(tm.wall);
        if (wall == wallOf.end()) continue;
        const structure::Molding* best = nullptr;
        double bestOverlap = 0;
        for (const auto& m : r.moldings) {
            if (m.wall != wall->second || m.kind != kind) continue;
            if (kind == structure::MoldingKind::Architrave) {
                if (auto o = openingOf.find(tm.opening); o != openingOf.end() && o->second == m.opening) best = &m;
                continue;
            }
            if (double overlap = std::min(m.u1, tm.u1) - std::max(m.u0, tm.u0); overlap > bestOverlap) { bestOverlap = overlap; best = &m; }
        }
        if (!best) continue;
        ++a.moldingsMatched;
        a.moldingProfileM = std::max(a.moldingProfileM, std::abs(best->profileM - tm.profileM));
        a.moldingDepthM = std::max(a.moldingDepthM, std::abs(best->depthM - tm.depthM));
        if (kind != structure::MoldingKind::Architrave)
            a.moldingLengthM = std::max({a.moldingLengthM, tm.lengthM - best->lengthM, best->lengthM - best->hiddenM - tm.lengthM});
    }
}

// One pass/fail line per limit; false when any failed.
class Checks {
public:
    void atMost(const char* what, double got, double limit) { line(what, got <= limit, got, "<=", limit); }
    void atLeast(const char* what, double got, double limit) { line(what, got >= limit, got, ">=", limit); }
    void exactly(const char* what, double got, double want) { line(what, got == want, got, "==", want); }
    bool ok() const { return failed_ == 0; }
    int failed() const { return failed_; }

private:
    void line(const char* what, bool pass, double got, const char* op, double limit) {
        std::printf("check %-34s %12.6g %s %-12.6g %s\n", what, got, op, limit, pass ? "ok" : "FAILED");
        failed_ += !pass;
    }
    int failed_ = 0;
};

// The smoke run's limits (rect seed 1, 3 scans, 0.4 deg, voxel 0.02 m); the figure it measured
// (commit of this change) beside each, so a regression several times smaller than a failure shows.
namespace smoke {
constexpr double kWallOffsetM = 0.0012;     // measured 0.4 mm
constexpr double kWallAngleDeg = 0.025;     // 0.008 deg
constexpr double kEndpointM = 0.0012;       // 0.4 mm
constexpr double kFloorM = 0.0003;          // 0.1 mm
constexpr double kCeilingM = 0.0024;        // 0.8 mm
constexpr double kTaggedSizeM = 0.0015;     // 0.5 mm (tags.csv holds millimetres)
constexpr double kTaggedCentreM = 0.012;    // 4.4 mm
constexpr double kVoxelCountShare = 1e-5;   // 1 voxel in 333,086 (3e-6)
constexpr double kOutlierAgreement = 0.9999; // 100 % of 333,085 voxels
} // namespace smoke

void smokeChecks(const Accuracy& a, Checks& c) {
    c.exactly("walls found", a.wallsFound, a.wallsTruth);
    c.exactly("openings found", a.openingsFound, a.openingsTruth);
    c.exactly("openings matched", a.openingsMatched, a.openingsTruth);
    c.exactly("opening kinds right", a.kindsRight, a.openingsTruth);
    c.atMost("wall offset m", a.wallOffsetM, smoke::kWallOffsetM);
    c.atMost("wall angle deg", a.wallAngleDeg, smoke::kWallAngleDeg);
    c.atMost("wall endpoint m", a.endpointM, smoke::kEndpointM);
    c.atMost("floor m", a.floorM, smoke::kFloorM);
    c.atMost("ceiling m", a.ceilingM, smoke::kCeilingM);
    c.atMost("tagged opening size m", a.taggedSizeM, smoke::kTaggedSizeM);
    c.atMost("tagged opening centre m", a.taggedCentreM, smoke::kTaggedCentreM);
    c.exactly("walls with an EPC", a.taggedWallsWithEpc, a.wallsTruth);
}

std::vector<double> parseList(const char* s) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
    return v;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<double> steps{0.16, 0.08};
    std::string layout = "rect";
    std::uint64_t seed = 1;
    int scansN = 3, threads = 2;
    double peerVoxel = 0.02;
    bool moldings = false, check = false;
    Checks checks;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--steps")) steps = parseList(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--layout")) layout = argv[i + 1];
        else if (!std::strcmp(argv[i], "--seed")) seed = std::stoull(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--scans")) scansN = std::stoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--voxel-peer")) peerVoxel = std::stod(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--threads")) threads = std::stoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--moldings")) moldings = std::stoi(argv[i + 1]) != 0;
        else if (!std::strcmp(argv[i], "--check")) check = std::stoi(argv[i + 1]) != 0;
        else { std::fprintf(stderr, "unknown option %s\n", argv[i]); return 2; }
    }
    auto lay = sim::parseLayout(layout);
    if (!lay) { std::fprintf(stderr, "%s\n", lay.error().describe().c_str()); return 2; }
    sim::SceneOptions so;
    so.seed = seed;
    so.layout = *lay;
    so.scannerCount = scansN;
    so.moldings = moldings;
    auto scene = sim::makeScene(so);
    if (!scene) { std::fprintf(stderr, "%s\n", scene.error().describe().c_str()); return 1; }
    auto tags = rfid::parseTagTable(sim::tagsCsv(*scene), "tags.csv");
    if (!tags) { std::fprintf(stderr, "%s\n", tags.error().describe().c_str()); return 1; }

    std::printf("structure benchmark: layout %s seed %llu, %d scans, %d threads, voxel %.3f m\n", layout.c_str(),
                (unsigned long long)seed, scansN, threads, peerVoxel);
    for (double step : steps) {
        sim::ScanOptions opt;
        opt.stepDeg = step;
        opt.threads = threads;
        auto t0 = Clock::now();
        auto scans = sim::simulateScans(*scene, opt);
        if (!scans) { std::fprintf(stderr, "%s\n", scans.error().describe().c_str()); return 1; }
        for (std::size_t k = 0; k < scans->size(); ++k) (*scans)[k].worldFromScan = scene->scanners[k].worldFromScan;
        std::size_t points = 0;
        for (const auto& s : *scans) points += s.cloud.size();
        std::printf("\n== step %.3f deg: %zu points (simulated in %.1f s, not timed below)\n", step, points, since(t0));

        structure::StructureParams p;
        p.threads = threads;
        p.voxelSizeM = peerVoxel;
        t0 = Clock::now();
        auto res = structure::detectStructure(*scans, p, {});
        const double total = since(t0);
        if (!res) { std::fprintf(stderr, "%s\n", res.error().describe().c_str()); return 1; }
        const auto& tm = res->times;
        std::printf("stage            s\n");
        std::printf("preprocess    %6.3f  (merge + voxel grid %.3f s + outliers %.3f s; %zu -> %zu points)\n", tm.preprocessS, tm.voxelS,
                    tm.outliersS, res->inputPoints, res->cloud.size());
        std::printf("floor/ceiling %6.3f\n", tm.floorCeilingS);
        std::printf("walls         %6.3f\n", tm.wallsS);
        std::printf("labelling     %6.3f\n", tm.labellingS);
        std::printf("openings      %6.3f\n", tm.openingsS);
        std::printf("opening edges %6.3f  (full-resolution reveals)\n", tm.openingEdgesS);
        std::printf("moldings      %6.3f  (%zu found)\n", tm.moldingsS, res->moldings.size());
        std::printf("columns       %6.3f\n", tm.columnsS);
        std::printf("total         %6.3f  (paper: 31.57 s for all walls of a 30-40 M point room)\n", total);
        std::printf("walls..openings after preprocessing: %.3f s\n", tm.floorCeilingS + tm.wallsS + tm.labellingS + tm.openingsS + tm.openingEdgesS);
        std::printf("TABLE points %zu voxels %zu | voxel %.3f outliers %.3f floor %.3f walls %.3f labels %.3f openings %.3f columns %.3f | "
                    "total %.3f\n",
                    res->inputPoints, res->cloud.size(), tm.voxelS, tm.outliersS, tm.floorCeilingS, tm.wallsS, tm.labellingS,
                    tm.openingsS, tm.columnsS, total);

        auto tagged = structure::detectStructure(*scans, p, *tags);
        if (!tagged) { std::fprintf(stderr, "%s\n", tagged.error().describe().c_str()); return 1; }
        Accuracy a;
        accuracy(*scene, *res, *tagged, a);
        std::printf("accuracy: walls %d/%d found; max offset %.1f mm, angle %.3f deg, endpoint %.1f mm; floor %.1f mm, ceiling %.1f mm\n",
                    a.wallsFound, a.wallsTruth, a.wallOffsetM * 1000, a.wallAngleDeg, a.endpointM * 1000, a.floorM * 1000, a.ceilingM * 1000);
        std::printf("          openings %d found, %d/%d matched, %d kinds right; max size err %.1f mm, centre %.1f mm (all firm edges: "
                    "%.1f mm, %.1f mm); with tags %.1f mm, %.1f mm; walls with EPC %d\n",
                    a.openingsFound, a.openingsMatched, a.openingsTruth, a.kindsRight, a.openingSizeM * 1000, a.openingCentreM * 1000,
                    a.firmSizeM * 1000, a.firmCentreM * 1000, a.taggedSizeM * 1000, a.taggedCentreM * 1000, a.taggedWallsWithEpc);
        if (a.moldingsTruth > 0 || a.moldingsFound > 0)
            std::printf("          moldings %d found, %d/%d matched; max profile err %.1f mm, depth %.1f mm, run length beyond its hidden "
                        "share %.1f mm\n",
                        a.moldingsFound, a.moldingsMatched, a.moldingsTruth, a.moldingProfileM * 1000, a.moldingDepthM * 1000,
                        a.moldingLengthM * 1000);
        if (check) smokeChecks(a, checks);

        // Voxel grid, side by side: ours (merge + transform included) and PCL's on the merged cloud.
        t0 = Clock::now();
        auto ours = structure::voxelMerge(*scans, peerVoxel, threads, {});
        const double oursS = since(t0);
        if (!ours) { std::fprintf(stderr, "%s\n", ours.error().describe().c_str()); return 1; }
        pcl::PointCloud<pcl::PointXYZ>::Ptr merged(new pcl::PointCloud<pcl::PointXYZ>);
        merged->reserve(points);
        for (const auto& s : *scans)
            for (const auto& q : s.cloud.positions) {
                const Eigen::Vector3f w = (s.worldFromScan * (s.cloud.origin + q.cast<double>())).cast<float>();
                merged->push_back(pcl::PointXYZ(w.x(), w.y(), w.z()));
            }
        pcl::PointCloud<pcl::PointXYZ> filtered;
        pcl::VoxelGrid<pcl::PointXYZ> vg;
        vg.setInputCloud(merged);
        vg.setLeafSize(float(peerVoxel), float(peerVoxel), float(peerVoxel));
        t0 = Clock::now();
        vg.filter(filtered);
        const double pclS = since(t0);
        std::printf("voxel grid %.3f m: ours %.3f s -> %zu points; PCL VoxelGrid %.3f s -> %zu points; PCL/ours %.2f\n", peerVoxel,
                    oursS, ours->cloud.size(), pclS, filtered.size(), pclS / oursS);
        // Both grids put one point in each occupied voxel; they may differ only where a point lies
        // on a voxel boundary and float rounding puts it on the other side.
        if (check)
            checks.atMost("voxel count |ours - PCL| / PCL", std::abs(double(ours->cloud.size()) - double(filtered.size())) / double(std::max<std::size_t>(1, filtered.size())),
                          smoke::kVoxelCountShare);

        // Outlier removal, side by side on our voxelised cloud (same k and sigma).
        t0 = Clock::now();
        auto keep = structure::statisticalInliers(ours->cloud, p.outlierNeighbours, p.outlierSigma, threads, {});
        const double oursSor = since(t0);
        if (!keep) { std::fprintf(stderr, "%s\n", keep.error().describe().c_str()); return 1; }
        pcl::PointCloud<pcl::PointXYZ>::Ptr vox(new pcl::PointCloud<pcl::PointXYZ>);
        vox->reserve(ours->cloud.size());
        for (const auto& q : ours->cloud.positions) vox->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
        pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
        sor.setInputCloud(vox);
        sor.setMeanK(p.outlierNeighbours); // PCL also searches k + 1 and skips the query point
        sor.setStddevMulThresh(p.outlierSigma);
        pcl::Indices kept;
        t0 = Clock::now();
        sor.filter(kept);
        const double pclSor = since(t0);
        std::vector<std::uint8_t> pclKeep(ours->cloud.size(), 0);
        for (auto i : kept) pclKeep[std::size_t(i)] = 1;
        std::size_t oursKept = 0, agree = 0;
        for (std::size_t i = 0; i < pclKeep.size(); ++i) { oursKept += (*keep)[i]; agree += (*keep)[i] == pclKeep[i]; }
        std::printf("outliers k=%d sigma %.1f on %zu voxels: ours %.3f s keeps %zu; PCL StatisticalOutlierRemoval %.3f s keeps %zu; "
                    "same decision for %.4f%% of points; PCL/ours %.2f\n",
                    p.outlierNeighbours, p.outlierSigma, ours->cloud.size(), oursSor, oursKept, pclSor, kept.size(),
                    100.0 * double(agree) / double(std::max<std::size_t>(1, pclKeep.size())), pclSor / oursSor);
        if (check)
            checks.atLeast("outliers: same decision as PCL", double(agree) / double(std::max<std::size_t>(1, pclKeep.size())), smoke::kOutlierAgreement);
    }
    if (check && !checks.ok()) {
        std::printf("%d check(s) FAILED\n", checks.failed());
        return 3;
    }
    return 0;
}
