// bench_icp: our point-to-plane ICP against Open3D's registration_icp (python3-open3d, run as a
// child process on the same PLY files) and PCL's IterativeClosestPointWithNormals (point-to-plane
// LLS, in this process) on two simulated scans with a known true pose, side by side in one run: the
// same input, initial pose, maximum correspondence distance (5 cm), iteration limit and k = 12
// normals. Each tool's time is target normals + ICP (ours estimates its normals inside the ICP call).
// Open3D's relative-change tests are set to 0 so that it, too, runs the whole iteration limit (its
// defaults stop it early, which made earlier runs of this bench compare unequal work).
// Every final pose is then scored by one evaluator on the FULL clouds (fitness and inlier RMSE as
// Open3D defines them: nearest target point within 5 cm), with its error against the true pose.
// Not a unit test: figures only. --step-deg 0.1 gives two scans of about 5 M points each.
//   bench_icp [--step-deg 0.2] [--dir /tmp/bench_icp] [--python /usr/bin/python3] [--iterations 30]
//             [--sample-m 0.01] [--pcl 1] [--ours-all 1]
#include "core/io/ScanIO.h"
#include "core/registration/Icp.h"
#include "core/registration/detail/PointSearch.h" // to time the normals on their own
#include "core/sim/SceneGenerator.h"
#include "core/sim/ScanSimulator.h"

#include "PeerPclIcp.h"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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
    o3d.pipelines.registration.ICPConvergenceCriteria(relative_fitness=0.0, relative_rmse=0.0, max_iteration=iters))
t2 = time.perf_counter()
print(json.dumps({"normals_s": t1 - t0, "icp_s": t2 - t1, "fitness": r.fitness, "inlier_rmse": r.inlier_rmse,
                  "T": np.asarray(r.transformation).reshape(-1).tolist(), "src": len(src.points), "tgt": len(tgt.points)}))
)PY";


struct Score {
    double fitness = 0, rmseM = 0;
};

// Fitness and inlier RMSE of a pose on the full clouds, as Open3D's evaluate_registration defines
// them, so that every tool's final pose is scored the same way.
Score score(const Cloud& src, const Cloud& tgt, const registration::detail::KdIndex& index, const Eigen::Isometry3d& tgtFromSrc,
            double maxM) {
    const Eigen::Isometry3d local = Eigen::Translation3d(-tgt.origin) * tgtFromSrc * Eigen::Translation3d(src.origin);
    const Eigen::Matrix3f r = local.linear().cast<float>();
    const Eigen::Vector3f t = local.translation().cast<float>();
    std::size_t n = 0;
    double sum = 0;
    for (std::size_t i = 0; i < src.size(); ++i) {
        std::uint32_t j;
        float d2;
        if (index.nearestWithin(r * src.positions[i] + t, float(maxM * maxM), j, d2)) { ++n; sum += d2; }
    }
    return {double(n) / double(src.size()), n ? std::sqrt(sum / double(n)) : 0};
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

} // namespace

int main(int argc, char** argv) {
    double stepDeg = 0.2, sampleM = 0.01;
    int iterations = 30;
    bool withPcl = true, oursAll = true;
    fs::path dir = "/tmp/bench_icp";
    std::string python = "/usr/bin/python3";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--step-deg") stepDeg = std::atof(argv[i + 1]);
        else if (a == "--dir") dir = argv[i + 1];
        else if (a == "--python") python = argv[i + 1];
        else if (a == "--iterations") iterations = std::atoi(argv[i + 1]);
        else if (a == "--sample-m") sampleM = std::atof(argv[i + 1]);
        else if (a == "--pcl") withPcl = std::atoi(argv[i + 1]) != 0;
        else if (a == "--ours-all") oursAll = std::atoi(argv[i + 1]) != 0;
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
    const double maxM = 0.05;

    const fs::path srcPly = dir / "source.ply", tgtPly = dir / "target.ply";
    if (auto st = io::writePly(srcPly, src); !st) { std::cerr << st.error().describe() << '\n'; return 1; }
    if (auto st = io::writePly(tgtPly, tgt); !st) { std::cerr << st.error().describe() << '\n'; return 1; }
    std::cout << "source " << src.cloud.size() << " points, target " << tgt.cloud.size() << " points, step " << stepDeg
              << " deg, start " << meanShift(src.cloud, init, truth) * 1000 << " mm mean shift from the truth, "
              << iterations << " iterations, max correspondence " << maxM << " m, k = 12 normals\n" << std::flush;

    struct Row { std::string name; double normalsS, icpS; double ownFitness, ownRmse; Eigen::Isometry3d pose; int iters; };
    std::vector<Row> rows;
    auto runOurs = [&](const std::string& name, double sample) -> bool {
        registration::IcpOptions o;
        o.voxelM = 0;
        o.maxIterations = iterations;
        o.maxCorrespondenceM = maxM;
        o.normalNeighbours = 12;
        o.convergenceM = 0; // the same iteration count as the peers' unless it converges by its own test
        o.convergenceRad = 0;
        o.sourceSampleM = sample;
        registration::IcpCloud a, b;
        a.origin = src.cloud.origin;
        a.points = src.cloud.positions;
        b.origin = tgt.cloud.origin;
        b.points = tgt.cloud.positions;
        b.viewpoint = tgt.scannerOrigin;
        // No normals given: the call builds its kd-tree and estimates the normals it needs, so its
        // time is normals + ICP like the peers' sum.
        const auto t0 = std::chrono::steady_clock::now();
        auto r = registration::icpPointToPlane(a, init, b, o);
        const auto t1 = std::chrono::steady_clock::now();
        if (!r) { std::cerr << name << " failed: " << r.error().message << '\n'; return false; }
        rows.push_back({name + " (" + std::to_string(r->pairedPoints) + " paired)", 0, seconds(t0, t1), r->fitness, r->inlierRmseM,
                        r->worldFromSource, r->iterations});
        std::cout << rows.back().name << ": " << rows.back().icpS << " s\n" << std::flush;
        return true;
    };
    if (!runOurs("scantag sampled " + std::to_string(int(sampleM * 1000)) + " mm", sampleM)) return 1;
    if (oursAll && !runOurs("scantag all points", 0)) return 1;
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
                                js.str() + "' 12 " + std::to_string(maxM) + " " + std::to_string(iterations);
        const auto t0 = std::chrono::steady_clock::now();
        const std::string out = runCapture(cmd);
        const auto t1 = std::chrono::steady_clock::now();
        try {
            auto j = nlohmann::json::parse(out);
            std::array<double, 16> t{};
            for (std::size_t k = 0; k < 16; ++k) t[k] = j["T"][k].get<double>();
            auto pose = fromRowMajor(t, "open3d");
            if (!pose) throw std::runtime_error(pose.error().message);
            rows.push_back({"Open3D 0.16 registration_icp", j["normals_s"], j["icp_s"], j["fitness"], j["inlier_rmse"], *pose, iterations});
            std::cout << "(Open3D process incl. PLY reads: " << seconds(t0, t1) << " s)\n" << std::flush;
        } catch (const std::exception& e) {
            std::cerr << "Open3D run failed (" << e.what() << "): " << out << '\n';
        }
    }
    if (withPcl) {
        const auto r = bench::pclPointToPlaneIcp(src.cloud, tgt.cloud, tgt.scannerOrigin, init, maxM, iterations, 12, 2);
        rows.push_back({"PCL 1.13 ICPWithNormals (LLS)", r.normalsS, r.icpS, -1, std::sqrt(r.fitnessScore), r.targetFromSource, iterations});
        std::cout << "PCL: " << r.normalsS + r.icpS << " s, converged " << r.converged << '\n' << std::flush;
    }

    const registration::detail::KdIndex index(tgt.cloud.positions);
    std::printf("\n%-36s %9s %9s %9s %6s %8s %9s | %8s %9s %8s %9s %9s\n", "run", "normals_s", "icp_s", "total_s", "iters",
                "fitness", "rmse_mm", "fit_full", "rmse_full", "dt_mm", "dR_mdeg", "shift_mm");
    for (const auto& r : rows) {
        const Score sc = score(src.cloud, tgt.cloud, index, r.pose, maxM);
        const double dt = (r.pose.translation() - truth.translation()).norm() * 1000;
        const double dr = Eigen::AngleAxisd(r.pose.linear() * truth.linear().transpose()).angle() * 180 / std::numbers::pi * 1000;
        std::printf("%-36s %9.2f %9.2f %9.2f %6d %8.4f %9.3f | %8.4f %9.3f %8.3f %9.3f %9.3f\n", r.name.c_str(), r.normalsS, r.icpS,
                    r.normalsS + r.icpS, r.iters, r.ownFitness, r.ownRmse * 1000, sc.fitness, sc.rmseM * 1000, dt, dr,
                    meanShift(src.cloud, r.pose, truth) * 1000);
    }
    std::printf("(fitness/rmse_mm: each tool's own report; PCL's is sqrt(getFitnessScore), its fitness n/a. fit_full/rmse_full:\n"
                " one evaluator on the full clouds. dt/dR: pose error vs truth; shift: mean point shift from the true pose)\n");
    const double ours = rows[0].normalsS + rows[0].icpS;
    for (std::size_t k = 1; k < rows.size(); ++k)
        std::printf("time ratio %s / %s: %.2f\n", rows[k].name.c_str(), rows[0].name.c_str(), (rows[k].normalsS + rows[k].icpS) / ours);
    return 0;
}
