// Hashed voxel grid in three passes so both cores work and no global hash table is shared:
// (1) each point gets a bucket from the hash of its voxel key, counted per thread; (2) indices are
// scattered bucket by bucket; (3) buckets are reduced independently with a small open-addressing
// table each. Memory is 5 bytes per input point plus the output, instead of PCL's sort of
// (index, key) pairs.
#include "core/structure/Preprocess.h"

#include "core/structure/Parallel.h"

#include <nanoflann.hpp>

#include <atomic>
#include <cmath>
#include <string>

namespace scantag::structure {

namespace {

constexpr int kBucketBits = 10;
constexpr std::size_t kBuckets = std::size_t(1) << kBucketBits;
constexpr std::int64_t kKeyBias = std::int64_t(1) << 20; // 21 bits per axis

struct ScanXf {
    Eigen::Matrix3f r;
    Eigen::Vector3f t; // relative to the merged origin
    const Cloud* cloud;
    std::size_t first; // global index of its point 0
};

inline std::uint64_t mix(std::uint64_t k) {
    k ^= k >> 33; k *= 0xff51afd7ed558ccdULL; k ^= k >> 33; k *= 0xc4ceb9fe1a85ec53ULL; k ^= k >> 33;
    return k;
}

// ~0 for a point outside the keyable range (21 bits per axis) or not finite.
inline std::uint64_t voxelKey(const Eigen::Vector3f& p, float inv) {
    if (!p.allFinite()) return ~std::uint64_t(0);
    const std::int64_t x = std::int64_t(std::floor(p.x() * inv)) + kKeyBias;
    const std::int64_t y = std::int64_t(std::floor(p.y() * inv)) + kKeyBias;
    const std::int64_t z = std::int64_t(std::floor(p.z() * inv)) + kKeyBias;
    constexpr std::int64_t lim = std::int64_t(1) << 21;
    if (x < 0 || y < 0 || z < 0 || x >= lim || y >= lim || z >= lim) return ~std::uint64_t(0);
    return std::uint64_t(x) | (std::uint64_t(y) << 21) | (std::uint64_t(z) << 42);
}

struct CloudAdaptor {
    const std::vector<Eigen::Vector3f>& pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][int(d)]; }
    template <class BBox> bool kdtree_get_bbox(BBox&) const { return false; }
};

Error cancelled() { return makeError(ErrorCode::Cancelled, "structure: preprocessing cancelled"); }

} // namespace

Result<MergedCloud> voxelMerge(std::span<const Scan> scans, double voxelSizeM, int threads, const TaskContext& ctx) {
    if (!(voxelSizeM > 0)) return makeError(ErrorCode::InvalidArgument, "structure: voxel size must be > 0");
    if (scans.size() > kMaxScans)
        return makeError(ErrorCode::InvalidArgument,
                         "structure: " + std::to_string(scans.size()) + " scans given; at most 32 are supported");
    MergedCloud out;
    if (scans.empty()) return makeError(ErrorCode::Degenerate, "structure: no scans given");
    const Eigen::Vector3d o0 = scans[0].scannerInWorld();
    const Eigen::Vector3d origin(std::round(o0.x()), std::round(o0.y()), std::round(o0.z()));
    out.cloud.origin = origin;
    std::vector<ScanXf> xf;
    std::size_t total = 0;
    for (const Scan& s : scans) {
        ScanXf x;
        x.r = s.worldFromScan.linear().cast<float>();
        x.t = (s.worldFromScan.linear() * s.cloud.origin + s.worldFromScan.translation() - origin).cast<float>();
        x.cloud = &s.cloud;
        x.first = total;
        total += s.cloud.size();
        xf.push_back(x);
        out.scanners.push_back(s.scannerInWorld());
    }
    out.inputPoints = total;
    if (total > std::size_t(0xffffffffu))
        return makeError(ErrorCode::InvalidArgument, "structure: more than 4e9 points");
    if (total == 0) return makeError(ErrorCode::Degenerate, "structure: the scans hold no points");
    const float inv = float(1.0 / voxelSizeM);
    const int nt = std::max(1, threads);

    // Pass 1: bucket of each point (kBuckets = invalid marker needs 1 more value: use uint16).
    std::vector<std::uint16_t> bucket(total);
    std::vector<std::vector<std::uint32_t>> counts(std::size_t(nt), std::vector<std::uint32_t>(kBuckets + 1, 0));
    std::atomic<bool> stop{false};
    auto worldOf = [&](std::size_t s, std::size_t i) { return Eigen::Vector3f(xf[s].r * xf[s].cloud->positions[i] + xf[s].t); };
    detail::parallelChunks(total, nt, [&](std::size_t b, std::size_t e, std::size_t k) {
        std::size_t s = 0;
        while (s + 1 < xf.size() && xf[s + 1].first <= b) ++s;
        for (std::size_t g = b; g < e; ++g) {
            while (g >= xf[s].first + xf[s].cloud->size()) ++s;
            if (((g - b) & 0xfffff) == 0 && ctx.cancelled()) { stop = true; return; }
            const std::uint64_t key = voxelKey(worldOf(s, g - xf[s].first), inv);
            const std::uint16_t bk = key == ~std::uint64_t(0) ? std::uint16_t(kBuckets) : std::uint16_t(mix(key) >> (64 - kBucketBits));
            bucket[g] = bk;
            ++counts[k][bk];
        }
    });
    if (stop) return cancelled();
    ctx.report(0.3);

    // Pass 2: scatter indices by bucket; thread k's share of bucket b follows thread k-1's.
    std::vector<std::vector<std::uint32_t>> offsets(std::size_t(nt), std::vector<std::uint32_t>(kBuckets + 1, 0));
    std::vector<std::uint32_t> bucketStart(kBuckets + 2, 0);
    {
        std::uint32_t run = 0;
        for (std::size_t b = 0; b <= kBuckets; ++b) {
            bucketStart[b] = run;
            for (int k = 0; k < nt; ++k) { offsets[std::size_t(k)][b] = run; run += counts[std::size_t(k)][b]; }
        }
        bucketStart[kBuckets + 1] = run;
    }
    out.droppedNonFinite = bucketStart[kBuckets + 1] - bucketStart[kBuckets];
    std::vector<std::uint32_t> order(total);
    detail::parallelChunks(total, nt, [&](std::size_t b, std::size_t e, std::size_t k) {
        auto& off = offsets[k];
        for (std::size_t g = b; g < e; ++g) order[off[bucket[g]]++] = std::uint32_t(g);
    });
    std::vector<std::uint16_t>().swap(bucket);
    ctx.report(0.5);

    // Pass 3: reduce each bucket.
    struct Acc { double x, y, z; std::uint32_t n, mask; };
    std::vector<std::vector<Acc>> perBucket(kBuckets);
    auto scanOf = [&](std::size_t g) {
        std::size_t lo = 0, hi = xf.size();
        while (hi - lo > 1) { const std::size_t mid = (lo + hi) / 2; if (xf[mid].first <= g) lo = mid; else hi = mid; }
        return lo;
    };
    detail::parallelChunks(kBuckets, nt, [&](std::size_t b0, std::size_t b1, std::size_t) {
        std::vector<std::uint64_t> keys;
        std::vector<std::uint32_t> slot;
        for (std::size_t b = b0; b < b1; ++b) {
            if (ctx.cancelled()) { stop = true; return; }
            const std::size_t n = bucketStart[b + 1] - bucketStart[b];
            if (n == 0) continue;
            std::size_t cap = 16;
            while (cap < 2 * n) cap <<= 1;
            keys.assign(cap, ~std::uint64_t(0));
            slot.assign(cap, 0);
            auto& acc = perBucket[b];
            for (std::size_t j = bucketStart[b]; j < bucketStart[b + 1]; ++j) {
                const std::size_t g = order[j];
                const std::size_t s = scanOf(g);
                const Eigen::Vector3f p = worldOf(s, g - xf[s].first);
                const std::uint64_t key = voxelKey(p, inv);
                std::size_t h = mix(key * 0x9e3779b97f4a7c15ULL) & (cap - 1);
                while (keys[h] != key && keys[h] != ~std::uint64_t(0)) h = (h + 1) & (cap - 1);
                if (keys[h] == ~std::uint64_t(0)) {
                    keys[h] = key;
                    slot[h] = std::uint32_t(acc.size());
                    acc.push_back({0, 0, 0, 0, 0});
                }
                Acc& a = acc[slot[h]];
                a.x += p.x(); a.y += p.y(); a.z += p.z();
                ++a.n;
                a.mask |= std::uint32_t(1) << s;
            }
        }
    });
    if (stop) return cancelled();
    std::vector<std::size_t> first(kBuckets + 1, 0);
    for (std::size_t b = 0; b < kBuckets; ++b) first[b + 1] = first[b] + perBucket[b].size();
    const std::size_t voxels = first[kBuckets];
    if (voxels == 0) return makeError(ErrorCode::Degenerate, "structure: the scans hold no finite point in range");
    out.cloud.positions.resize(voxels);
    out.scanMask.resize(voxels);
    detail::parallelChunks(kBuckets, nt, [&](std::size_t b0, std::size_t b1, std::size_t) {
        for (std::size_t b = b0; b < b1; ++b)
            for (std::size_t j = 0; j < perBucket[b].size(); ++j) {
                const Acc& a = perBucket[b][j];
                out.cloud.positions[first[b] + j] = Eigen::Vector3f(float(a.x / a.n), float(a.y / a.n), float(a.z / a.n));
                out.scanMask[first[b] + j] = a.mask;
            }
    });
    ctx.report(1.0);
    return out;
}

Result<std::vector<std::uint8_t>> statisticalInliers(const Cloud& cloud, int k, double sigma, int threads,
                                                     const TaskContext& ctx) {
    const std::size_t n = cloud.size();
    std::vector<std::uint8_t> keep(n, 1);
    if (k <= 0 || n <= std::size_t(k) + 1) return keep;
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3, std::uint32_t>;
    CloudAdaptor adaptor{cloud.positions};
    Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    ctx.report(0.2);
    std::vector<float> meanDist(n);
    std::atomic<bool> stop{false};
    detail::parallelChunks(n, threads, [&](std::size_t b, std::size_t e, std::size_t) {
        std::vector<std::uint32_t> idx(std::size_t(k) + 1);
        std::vector<float> d2(std::size_t(k) + 1);
        for (std::size_t i = b; i < e; ++i) {
            if (((i - b) & 0xffff) == 0 && ctx.cancelled()) { stop = true; return; }
            const std::size_t got = tree.knnSearch(cloud.positions[i].data(), std::size_t(k) + 1, idx.data(), d2.data());
            double sum = 0;
            for (std::size_t j = 1; j < got; ++j) sum += std::sqrt(double(d2[j])); // j = 0 is the point itself
            meanDist[i] = got > 1 ? float(sum / double(got - 1)) : 0.f;
        }
    });
    if (stop) return cancelled();
    double mean = 0, sq = 0;
    for (float d : meanDist) { mean += d; sq += double(d) * d; }
    mean /= double(n);
    const double sd = std::sqrt(std::max(0.0, sq / double(n) - mean * mean));
    const double limit = mean + sigma * sd;
    for (std::size_t i = 0; i < n; ++i) keep[i] = meanDist[i] <= limit ? 1 : 0;
    ctx.report(1.0);
    return keep;
}

void compact(MergedCloud& m, const std::vector<std::uint8_t>& keep) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < m.cloud.positions.size(); ++i) {
        if (!keep[i]) continue;
        m.cloud.positions[w] = m.cloud.positions[i];
        m.scanMask[w] = m.scanMask[i];
        ++w;
    }
    m.cloud.positions.resize(w);
    m.scanMask.resize(w);
}

} // namespace scantag::structure
