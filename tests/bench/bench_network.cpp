// bench_network: the target solve and the network adjustment of 10 scans (Google Benchmark). The
// network is simulated at the target level: 10 scanner set-ups along a 30 m hall, 16 targets, each
// scan observing the targets within 14 m (at least 4) with 2 mm Gaussian noise per axis, as snapped
// centres are. Peer for the pairwise solve: Eigen::umeyama (no degeneracy checks) on the same pairs.
// After the runs it prints the adjustment's pose errors against the truth, so a fast wrong answer
// cannot pass unnoticed.
#include "core/registration/NetworkAdjustment.h"
#include "core/registration/PickRegistration.h"
#include "core/registration/RigidSolve.h"
#include "core/registration/TargetQa.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace scantag;
using namespace scantag::registration;

namespace {

struct Network {
    std::vector<Eigen::Isometry3d> truth;
    std::vector<Eigen::Vector3d> targets;
    std::vector<Observation> observations;
    std::vector<Pick> picks;
    std::vector<std::string> names;
};

Network makeNetwork(std::size_t scans, std::size_t targetCount, double noiseM, std::uint64_t seed) {
    Network n;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> noise(0, noiseM);
    for (std::size_t t = 0; t < targetCount; ++t)
        n.targets.emplace_back(30.0 * (double(t) + u(rng)) / double(targetCount), 8 * u(rng), 0.3 + 2.2 * u(rng));
    for (std::size_t s = 0; s < scans; ++s) {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        if (s > 0) {
            p.linear() = Eigen::AngleAxisd(2 * std::numbers::pi * u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                         Eigen::AngleAxisd(0.01 * (u(rng) - 0.5), Eigen::Vector3d::UnitX()).toRotationMatrix();
            p.translation() = Eigen::Vector3d(30.0 * double(s) / double(scans) + u(rng), 2 + 4 * u(rng), 1.2 + 0.3 * u(rng));
        }
        n.truth.push_back(p);
        n.names.push_back("scan_" + std::to_string(s));
        // The nearest 4 are always seen, so every scan is connected.
        std::vector<std::pair<double, std::size_t>> byDistance;
        for (std::size_t t = 0; t < targetCount; ++t) byDistance.emplace_back((n.targets[t] - p.translation()).norm(), t);
        std::sort(byDistance.begin(), byDistance.end());
        for (std::size_t k = 0; k < byDistance.size(); ++k) {
            if (k >= 4 && byDistance[k].first > 14) break;
            const std::size_t t = byDistance[k].second;
            const Eigen::Vector3d local = p.inverse() * n.targets[t] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
            n.observations.push_back({s, "T" + std::to_string(t + 1), local, false});
            n.picks.push_back({"T" + std::to_string(t + 1), n.names[s], local});
        }
    }
    return n;
}

const Network& network() {
    static const Network n = makeNetwork(10, 16, 0.002, 7);
    return n;
}

std::vector<Eigen::Isometry3d> chained(const Network& n) {
    auto r = registerFromPicks(n.names, n.picks);
    std::vector<Eigen::Isometry3d> out;
    for (const auto& p : r->worldFromScan) out.push_back(p.value_or(Eigen::Isometry3d::Identity()));
    return out;
}

// The pairs of scan 0 and scan 1 (their common targets).
std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> pairOf01(const Network& n) {
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& a : n.observations)
        for (const auto& b : n.observations)
            if (a.scan == 1 && b.scan == 0 && a.target == b.target) { from.push_back(a.local); to.push_back(b.local); }
    return {from, to};
}

void BM_SolveRigid(benchmark::State& state) {
    const auto [from, to] = pairOf01(network());
    for (auto _ : state) benchmark::DoNotOptimize(solveRigid(from, to, "bench"));
    state.counters["pairs"] = double(from.size());
}
BENCHMARK(BM_SolveRigid)->Unit(benchmark::kMicrosecond);

void BM_EigenUmeyama(benchmark::State& state) {
    const auto [from, to] = pairOf01(network());
    Eigen::Matrix3Xd a(3, Eigen::Index(from.size())), b(3, Eigen::Index(to.size()));
    for (std::size_t i = 0; i < from.size(); ++i) { a.col(Eigen::Index(i)) = from[i]; b.col(Eigen::Index(i)) = to[i]; }
    for (auto _ : state) benchmark::DoNotOptimize(Eigen::umeyama(a, b, false));
}
BENCHMARK(BM_EigenUmeyama)->Unit(benchmark::kMicrosecond);

void BM_ChainFromPicks10Scans(benchmark::State& state) {
    const Network& n = network();
    for (auto _ : state) benchmark::DoNotOptimize(registerFromPicks(n.names, n.picks));
    state.counters["observations"] = double(n.observations.size());
}
BENCHMARK(BM_ChainFromPicks10Scans)->Unit(benchmark::kMillisecond);

void BM_AdjustNetwork10Scans(benchmark::State& state) {
    const Network& n = network();
    const auto start = chained(n);
    for (auto _ : state) benchmark::DoNotOptimize(adjustNetwork(n.observations, start, {}));
    state.counters["observations"] = double(n.observations.size());
}
BENCHMARK(BM_AdjustNetwork10Scans)->Unit(benchmark::kMillisecond);

void BM_LeaveOneOut10Scans(benchmark::State& state) {
    const Network& n = network();
    const auto poses = adjustNetwork(n.observations, chained(n), {})->worldFromScan;
    for (auto _ : state) benchmark::DoNotOptimize(leaveOneOut(n.observations, poses, {}));
}
BENCHMARK(BM_LeaveOneOut10Scans)->Unit(benchmark::kMillisecond);

void printAccuracy() {
    const Network& n = network();
    auto r = adjustNetwork(n.observations, chained(n), {});
    if (!r) { std::printf("adjustment failed: %s\n", r.error().message.c_str()); return; }
    double worstT = 0, worstR = 0, worstSigma = 0;
    for (std::size_t s = 1; s < n.truth.size(); ++s) {
        worstT = std::max(worstT, (r->worldFromScan[s].translation() - n.truth[s].translation()).norm());
        worstR = std::max(worstR, Eigen::AngleAxisd(r->worldFromScan[s].linear() * n.truth[s].linear().transpose()).angle());
        worstSigma = std::max(worstSigma, r->sigma[s].translationNormM());
    }
    std::printf("network: %zu scans, %zu targets, %zu observations, 2 mm noise: RMS %.2f mm, worst pose error %.2f mm / %.4f deg,"
                " worst 1-sigma %.2f mm, %d iterations\n",
                n.truth.size(), n.targets.size(), n.observations.size(), r->rmsM * 1000, worstT * 1000, worstR * 180 / std::numbers::pi,
                worstSigma * 1000, r->iterations);
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    printAccuracy();
    return 0;
}
