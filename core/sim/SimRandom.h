#pragma once
// Reproducible randomness for the simulator. Scene layout draws from std::mt19937_64 (whose output
// sequence the standard fixes) but maps it to numbers itself, because the standard distributions
// may differ between library versions. Per-ray noise comes from a counter-based hash of
// (seed, scan, row, col), so it does not depend on which thread traces which row.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace scantag::sim {

inline std::uint64_t mix64(std::uint64_t x) {
    // splitmix64 finaliser: a bijection with good avalanche.
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

inline std::uint64_t hashKey(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0, std::uint64_t d = 0) {
    return mix64(mix64(mix64(mix64(a) ^ b) ^ c) ^ d);
}

// Uniform in (0, 1], never 0 so log() is safe.
inline double unitFromBits(std::uint64_t bits) { return (double((bits >> 11) + 1)) * 0x1.0p-53; }

// A standard normal sample determined entirely by key (Box-Muller).
inline double gaussianFromKey(std::uint64_t key) {
    const double u1 = unitFromBits(mix64(key ^ 0x5851f42d4c957f2dULL));
    const double u2 = unitFromBits(mix64(key ^ 0x14057b7ef767814fULL));
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

class SceneRandom {
public:
    explicit SceneRandom(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * (double(engine_() >> 11) * 0x1.0p-53); }
    // Integer in [lo, hi], inclusive.
    int integer(int lo, int hi) { return lo + int(engine_() % std::uint64_t(hi - lo + 1)); }
    bool chance(double p) { return uniform(0, 1) < p; }

private:
    std::mt19937_64 engine_;
};

} // namespace scantag::sim
