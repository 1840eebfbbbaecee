#include "core/sim/ScanSimulator.h"

#include "core/sim/RayCaster.h"
#include "core/sim/SimRandom.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

namespace scantag::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct RowOut {
    std::vector<std::int32_t> cols;
    std::vector<Eigen::Vector3f> positions;
    std::vector<float> intensity;
    std::vector<Rgb8> rgb;
    std::vector<std::int32_t> primitive;
    std::vector<SurfaceRole> role;
};

Status checkOptions(const ScanOptions& o) {
    auto bad = [](const std::string& what) { return makeError(ErrorCode::InvalidArgument, "scan simulator: " + what); };
    if (!(o.stepDeg >= 0.01 && o.stepDeg <= 5)) return bad("step " + std::to_string(o.stepDeg) + " deg is outside 0.01..5");
    if (!(o.rangeNoiseM >= 0 && o.rangeNoiseM < 1)) return bad("range noise " + std::to_string(o.rangeNoiseM) + " m is outside 0..1");
    if (!(o.maxRangeM > 0)) return bad("max range must be positive");
    if (!(o.elevationMinDeg >= -90 && o.elevationMaxDeg <= 90 && o.elevationMinDeg < o.elevationMaxDeg))
        return bad("elevation range must lie within -90..90 deg and be increasing");
    if (o.threads < 1 || o.threads > 16) return bad("thread count " + std::to_string(o.threads) + " is outside 1..16");
    return {};
}

} // namespace

Result<std::vector<SimulatedScan>> simulateScansLabelled(const SceneSpec& scene, const ScanOptions& options,
                                                         const TaskContext& ctx) {
    if (Status st = checkOptions(options); !st) return st.error();
    const int cols = int(std::lround(360.0 / options.stepDeg));
    const int rows = int(std::lround((options.elevationMaxDeg - options.elevationMinDeg) / options.stepDeg));
    const std::uint64_t noiseSeed = options.noiseSeed ? options.noiseSeed : scene.options.seed;
    const RayCaster caster(scene.primitives);

    // Per-column azimuth terms are shared by every row.
    std::vector<double> cosAz(static_cast<std::size_t>(cols)), sinAz(static_cast<std::size_t>(cols));
    for (int c = 0; c < cols; ++c) {
        const double az = (c + 0.5) * options.stepDeg * kDeg;
        cosAz[std::size_t(c)] = std::cos(az);
        sinAz[std::size_t(c)] = std::sin(az);
    }

    std::vector<SimulatedScan> out;
    const std::size_t scanCount = scene.scanners.size();
    for (std::size_t k = 0; k < scanCount; ++k) {
        const Eigen::Isometry3d& pose = scene.scanners[k].worldFromScan;
        const Eigen::Matrix3d rot = pose.linear();
        const Eigen::Vector3d origin = pose.translation();
        std::vector<RowOut> rowOut(static_cast<std::size_t>(rows));
        std::atomic<bool> stopped{false};
        std::atomic<int> rowsDone{0};

        auto work = [&](int firstRow, int stride, bool reporter) {
            for (int r = firstRow; r < rows; r += stride) {
                if (stopped.load(std::memory_order_relaxed)) return;
                if (ctx.cancelled()) {
                    stopped = true;
                    return;
                }
                const double el = (options.elevationMaxDeg - (r + 0.5) * options.stepDeg) * kDeg;
                const double ce = std::cos(el), se = std::sin(el);
                RowOut& ro = rowOut[std::size_t(r)];
                for (int c = 0; c < cols; ++c) {
                    const Eigen::Vector3d local(ce * cosAz[std::size_t(c)], ce * sinAz[std::size_t(c)], se);
                    const Eigen::Vector3d dir = rot * local;
                    const auto hit = caster.cast(origin, dir, options.maxRangeM);
                    if (!hit) continue;
                    const Primitive& prim = scene.primitives[std::size_t(hit->primitive)];
                    double range = hit->t;
                    if (options.rangeNoiseM > 0)
                        range += options.rangeNoiseM * gaussianFromKey(hashKey(noiseSeed, k, std::uint64_t(r), std::uint64_t(c)));
                    const double cosInc = std::abs(hit->normal.dot(dir));
                    const double falloff = 1.0 - 0.3 * std::min(1.0, hit->t / options.maxRangeM);
                    ro.cols.push_back(c);
                    ro.positions.push_back((range * local).cast<float>());
                    ro.intensity.push_back(float(std::clamp(prim.material.albedo * cosInc * falloff, 0.0, 1.0)));
                    ro.rgb.push_back(prim.material.colour);
                    ro.primitive.push_back(hit->primitive);
                    SurfaceRole role = prim.role;
                    if (prim.kind == PrimitiveKind::HoledSlab && !hit->mainFace) role = SurfaceRole::WallOther;
                    ro.role.push_back(role);
                }
                const int done = ++rowsDone;
                if (reporter) ctx.report((double(k) + double(done) / rows) / double(scanCount));
            }
        };
        // Rows are interleaved between threads for balance; each row's output has its own slot, so
        // the merged result does not depend on scheduling. The calling thread reports progress.
        std::vector<std::thread> helpers;
        for (int t = 1; t < options.threads; ++t) helpers.emplace_back(work, t, options.threads, false);
        work(0, options.threads, true);
        for (auto& h : helpers) h.join();
        if (stopped || ctx.cancelled())
            return makeError(ErrorCode::Cancelled, "scan simulator: cancelled during " + scene.scanners[k].name);

        SimulatedScan s;
        s.scan.name = scene.scanners[k].name;
        s.scan.worldFromScan = Eigen::Isometry3d::Identity();
        s.scan.scannerOrigin = Eigen::Vector3d::Zero();
        Cloud& cloud = s.scan.cloud;
        std::size_t total = 0;
        for (const auto& ro : rowOut) total += ro.positions.size();
        cloud.reserve(total, true, true, false);
        s.primitiveOfPoint.reserve(total);
        s.roleOfPoint.reserve(total);
        cloud.grid.rows = rows;
        cloud.grid.cols = cols;
        cloud.grid.cellToPoint.assign(std::size_t(rows) * std::size_t(cols), -1);
        for (int r = 0; r < rows; ++r) {
            RowOut& ro = rowOut[std::size_t(r)];
            for (std::size_t i = 0; i < ro.cols.size(); ++i) {
                cloud.grid.cellToPoint[std::size_t(r) * cols + std::size_t(ro.cols[i])] = std::int32_t(cloud.positions.size());
                cloud.positions.push_back(ro.positions[i]);
                cloud.intensity.push_back(ro.intensity[i]);
                cloud.rgb.push_back(ro.rgb[i]);
                s.primitiveOfPoint.push_back(ro.primitive[i]);
                s.roleOfPoint.push_back(ro.role[i]);
            }
            ro = RowOut{}; // release as we go: full-resolution scans are large
        }
        out.push_back(std::move(s));
    }
    ctx.report(1.0);
    return out;
}

Result<std::vector<Scan>> simulateScans(const SceneSpec& scene, const ScanOptions& options, const TaskContext& ctx) {
    auto labelled = simulateScansLabelled(scene, options, ctx);
    if (!labelled) return labelled.error();
    std::vector<Scan> scans;
    scans.reserve(labelled->size());
    for (auto& s : *labelled) scans.push_back(std::move(s.scan));
    return scans;
}

} // namespace scantag::sim
