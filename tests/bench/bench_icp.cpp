// bench_icp: our point-to-plane ICP against Open3D's registration_icp (python3-open3d, run as a
// child process on the same PLY files) on two simulated scans with a known true pose, side by side in
// one run. Prints a table: normals and ICP seconds, iterations, fitness, inlier RMSE and the mean
// point shift from the true pose. Not a unit test: figures only.
//   bench_icp [--step-deg 0.2] [--dir /tmp/bench_icp] [--python /usr/bin/python3] [--iterations 30]
#include "core/io/ScanIO.h"
#include "core/registration/Icp.h"
#include "core/registration/detail/PointSearch.h" // to time the normals on their own
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

using namespace scantag;
namespace fs = std::filesystem;

namespace {

double meanShift(const Cloud& src, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < src.size(); i += 10, ++n) sum += (a * src.pointD(i) - b * src.pointD(i)).norm();
    return n ? sum / double(n) : 0;
}

std::string runCapture(const std::string& cmd) {
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return out;
    char buf[4096];
    while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    pclose(p);
    return out;
}

const char* kOpen3d = R"PY(
import json, sys, time
import numpy as np
import open3d as o3d
src = o3d.io.read_point_cloud(sys.argv[1]); tgt = o3d.io.read_point_cloud(sys.argv[2])
init = np.array(json.loads(sys.argv[3])).reshape(4, 4)
k = int(sys.argv[4]); dmax = float(sys.argv[5]); iters = int(sys.argv[6])
t0 = time.perf_counter()
tgt.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(k))
t1 = time.perf_counter()
r = o3d.pipelines.registration.registration_icp(src, tgt, dmax, init,
    o3d.pipelines.registration.TransformationEstimationPointToPlane(),
    o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=iters))
t2 = time.perf_counter()
print(json.dumps({"normals_s": t1 - t0, "icp_s": t2 - t1, "fitness": r.fitness, "inlier_rmse": r.inlier_rmse,
                  "T": np.asarray(r.transformation).reshape(-1).tolist(), "src": len(src.points), "tgt": len(tgt.points)}))
)PY";

} // namespace

int main(int argc, char** argv) {
    double stepDeg = 0.2;
    int iterations = 30;
    fs::path dir = "/tmp/bench_icp";
    std::string python = "/usr/bin/python3";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--step-deg") stepDeg = std::atof(argv[i + 1]);
        else if (a == "--dir") dir = argv[i + 1];
        else if (a == "--python") python = argv[i + 1];
        else if (a == "--iterations") iterations = std::atoi(argv[i + 1]);
        else { std::cerr << "bench_icp: unknown option " << a << '\n'; return 2; }
    }
    fs::create_directories(dir);
    sim::SceneOptions so;
    so.seed = 11;
    so.scannerCount = 3;
    auto scene = sim::makeScene(so);
    if (!scene) { std::cerr << scene.error().describe() << '\n'; return 1; }
    sim::ScanOptions opt;
    opt.stepDeg = stepDeg;
    auto scans = sim::simulateScans(*scene, opt);
    if (!scans) { std::cerr << scans.error().describe() << '\n'; return 1; }
    const Scan& tgt = (*scans)[0];
    const Scan& src = (*scans)[1];
    const Eigen::Isometry3d truth = scene->scanners[0].worldFromScan.inverse() * scene->scanners[1].worldFromScan;
    // A start like a rough target solution: 30 mm and 0.5 degrees off.
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.linear() = Eigen::AngleAxisd(0.5 * std::numbers::pi / 180, Eigen::Vector3d(0.3, -0.5, 1).normalized()).toRotationMatrix();
    d.translation() = Eigen::Vector3d(1, 2, -0.5).normalized() * 0.03;
    const Eigen::Isometry3d init = d * truth;

    const fs::path srcPly = dir / "source.ply", tgtPly = dir / "target.ply";
    if (auto st = io::writePly(srcPly, src); !st) { std::cerr << st.error().describe() << '\n'; return 1; }
    if (auto st = io::writePly(tgtPly, tgt); !st) { std::cerr << st.error().describe() << '\n'; return 1; }
    std::cout << "source " << src.cloud.size() << " points, target " << tgt.cloud.size() << " points, step " << stepDeg
              << " deg, start " << meanShift(src.cloud, init, truth) * 1000 << " mm mean shift from the truth\n";

    registration::IcpOptions o;
    o.voxelM = 0;
    o.maxIterations = iterations;
    o.maxCorrespondenceM = 0.05;
    o.normalNeighbours = 12;
    o.convergenceM = 0; // the same iteration count as Open3D's unless it converges by its own test
    o.convergenceRad = 0;

    struct Row { std::string name; double normalsS, icpS, fitness, rmse, shift; int iters; std::size_t s, t; };
    std::vector<Row> rows;
    {
        registration::IcpCloud a, b;
        a.origin = src.cloud.origin;
        a.points = src.cloud.positions;
        b.origin = tgt.cloud.origin;
        b.points = tgt.cloud.positions;
        b.viewpoint = tgt.scannerOrigin;
        // Normals timed on their own, as Open3D's are; the ICP call then builds its own kd-tree, as
        // registration_icp does.
        const auto t0 = std::chrono::steady_clock::now();
        {
            const registration::detail::KdIndex idx(b.points);
            registration::detail::estimateNormals(b.points, idx, 12, (b.viewpoint - b.origin).cast<float>(), b.normals, {});
        }
        const auto t1 = std::chrono::steady_clock::now();
        auto r = registration::icpPointToPlane(a, init, b, o);
        const auto t2 = std::chrono::steady_clock::now();
        if (!r) { std::cerr << "ours failed: " << r.error().message << '\n'; return 1; }
        rows.push_back({"scantag (all points)", std::chrono::duration<double>(t1 - t0).count(),
                        std::chrono::duration<double>(t2 - t1).count(), r->fitness, r->inlierRmseM,
                        meanShift(src.cloud, r->worldFromSource, truth), r->iterations, a.points.size(), b.points.size()});
    }
    {
        registration::IcpOptions v = registration::IcpOptions{};
        v.maxCorrespondenceM = 0.05;
        const auto t0 = std::chrono::steady_clock::now();
        auto r = registration::refineScan(src, init, {{&tgt, Eigen::Isometry3d::Identity()}}, v);
        const auto t1 = std::chrono::steady_clock::now();
        if (!r) { std::cerr << "ours (voxel) failed: " << r.error().message << '\n'; return 1; }
        rows.push_back({"scantag (2 cm voxels, default)", 0, std::chrono::duration<double>(t1 - t0).count(), r->fitness, r->inlierRmseM,
                        meanShift(src.cloud, r->worldFromSource, truth), r->iterations, r->sourcePoints, r->targetPoints});
    }
    {
        const fs::path script = dir / "o3d_icp.py";
        std::ofstream(script) << kOpen3d;
        const auto m = toRowMajor(init);
        std::ostringstream js;
        js.precision(17);
        js << '[';
        for (int i = 0; i < 16; ++i) js << (i ? "," : "") << m[std::size_t(i)];
        js << ']';
        const std::string cmd = python + " " + script.string() + " " + srcPly.string() + " " + tgtPly.string() + " '" +
                                js.str() + "' 12 0.05 " + std::to_string(iterations);
        const auto t0 = std::chrono::steady_clock::now();
        const std::string out = runCapture(cmd);
        const auto t1 = std::chrono::steady_clock::now();
        try {
            auto j = nlohmann::json::parse(out);
            std::array<double, 16> t{};
            for (std::size_t k = 0; k < 16; ++k) t[k] = j["T"][k].get<double>();
            auto pose = fromRowMajor(t, "open3d");
            rows.push_back({"Open3D 0.16 registration_icp", j["normals_s"], j["icp_s"], j["fitness"], j["inlier_rmse"],
                            pose ? meanShift(src.cloud, *pose, truth) : -1, iterations, j["src"], j["tgt"]});
            std::cout << "(Open3D process incl. PLY reads: " << std::chrono::duration<double>(t1 - t0).count() << " s)\n";
        } catch (const std::exception& e) {
            std::cerr << "Open3D run failed (" << e.what() << "): " << out << '\n';
        }
    }
    std::printf("%-32s %9s %9s %9s %6s %8s %10s %11s %9s %9s\n", "run", "normals_s", "icp_s", "total_s", "iters", "fitness",
                "rmse_mm", "shift_mm", "src", "tgt");
    for (const auto& r : rows)
        std::printf("%-32s %9.2f %9.2f %9.2f %6d %8.4f %10.3f %11.3f %9zu %9zu\n", r.name.c_str(), r.normalsS, r.icpS,
                    r.normalsS + r.icpS, r.iters, r.fitness, r.rmse * 1000, r.shift * 1000, r.s, r.t);
    if (rows.size() == 3 && rows[0].icpS > 0)
        std::printf("time ratio Open3D / scantag (same input, normals + ICP): %.2f\n",
                    (rows[2].normalsS + rows[2].icpS) / (rows[0].normalsS + rows[0].icpS));
    return 0;
}
