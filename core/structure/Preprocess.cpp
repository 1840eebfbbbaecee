// Voxel grid in one pass over the input: each thread transforms its contiguous share of the
// points once, folds runs of consecutive points in the same voxel (scan order is spatially
// coherent: at fine angular steps several returns in a row share a voxel) and adds each run to
// its own flat open-addressing table; the per-thread tables are then merged. Every input point is
// read once, in order; only the shorter run sequence touches the tables at random, one cache line
// per run.
#include "core/structure/Preprocess.h"

#include "core/geometry/PcaNormal.h"
#include "core/structure/Parallel.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

namespace scantag::structure {

namespace {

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

// ~0 for a point outside the keyable range (21 bits per axis) or not finite. The range is checked
// in float before the cast: a float beyond int64's range (a 1e30 m return) makes the cast undefined.
inline std::uint64_t voxelKey(const Eigen::Vector3f& p, float inv) {
    constexpr float half = float(kKeyBias);
    const Eigen::Vector3f c((p * inv).array().floor());
    if (!(c.array().abs() <= half).all()) return ~std::uint64_t(0); // NaN fails the test too
    const std::int64_t x = std::int64_t(c.x()) + kKeyBias;
    const std::int64_t y = std::int64_t(c.y()) + kKeyBias;
    const std::int64_t z = std::int64_t(c.z()) + kKeyBias;
    constexpr std::int64_t lim = std::int64_t(1) << 21;
    if (x < 0 || y < 0 || z < 0 || x >= lim || y >= lim || z >= lim) return ~std::uint64_t(0);
    return std::uint64_t(x) | (std::uint64_t(y) << 21) | (std::uint64_t(z) << 42);
}

// Sums are offsets from the voxel's corner in float: exact enough (a voxel holds at most a few
// thousand returns, each under one voxel from the corner) and a whole entry fits 32 bytes.
struct VoxelAcc { float x, y, z; std::uint32_t n, mask; };

// Open addressing on the voxel key (linear probing, load <= 1/2) with the accumulator in the
// slot, so adding a run touches one cache line.
struct VoxelTable {
    struct Entry { std::uint64_t key; VoxelAcc acc; };
    static_assert(sizeof(Entry) == 32);
    std::vector<Entry> slots; // key ~0 = empty
    std::size_t used = 0, mask = 0;

    void reserve(std::size_t n) {
        std::size_t cap = 1024;
        while (cap < 2 * n) cap <<= 1;
        rehash(cap);
    }
    void rehash(std::size_t cap) {
        std::vector<Entry> old(cap, Entry{~std::uint64_t(0), {}});
        old.swap(slots);
        mask = cap - 1;
        for (const Entry& e : old)
            if (e.key != ~std::uint64_t(0)) {
                std::size_t h = mix(e.key) & mask;
                while (slots[h].key != ~std::uint64_t(0)) h = (h + 1) & mask;
                slots[h] = e;
            }
    }
    void add(std::uint64_t key, const VoxelAcc& a) {
        std::size_t h = mix(key) & mask;
        while (slots[h].key != key && slots[h].key != ~std::uint64_t(0)) h = (h + 1) & mask;
        Entry& e = slots[h];
        if (e.key == key) {
            e.acc.x += a.x; e.acc.y += a.y; e.acc.z += a.z; e.acc.n += a.n; e.acc.mask |= a.mask;
            return;
        }
        e.key = key;
        e.acc = a;
        if (2 * ++used > slots.size()) rehash(2 * slots.size());
    }
};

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
    const float size = float(voxelSizeM);
    auto cornerOf = [size](std::uint64_t key) {
        constexpr std::uint64_t m21 = (std::uint64_t(1) << 21) - 1;
        return Eigen::Vector3f(float(std::int64_t(key & m21) - kKeyBias) * size, float(std::int64_t((key >> 21) & m21) - kKeyBias) * size,
                               float(std::int64_t(key >> 42) - kKeyBias) * size);
    };
    const std::size_t nt = std::size_t(std::max(1, threads));

    std::vector<VoxelTable> tables(nt);
    std::vector<std::size_t> invalid(nt, 0);
    std::atomic<bool> stop{false};
    detail::parallelChunks(total, int(nt), [&](std::size_t b, std::size_t e, std::size_t k) {
        VoxelTable& table = tables[k];
        table.reserve(std::clamp<std::size_t>((e - b) / 16, 1024, std::size_t(1) << 19));
        std::size_t s = 0;
        while (s + 1 < xf.size() && xf[s + 1].first <= b) ++s;
        std::uint64_t runKey = ~std::uint64_t(0);
        VoxelAcc run{};
        Eigen::Vector3f corner = Eigen::Vector3f::Zero();
        std::size_t bad = 0;
        for (std::size_t g = b; g < e;) {
            while (g >= xf[s].first + xf[s].cloud->size()) ++s;
            const ScanXf& x = xf[s];
            const std::size_t stopAt = std::min(e, x.first + x.cloud->size());
            const std::uint32_t bit = std::uint32_t(1) << s;
            const Eigen::Vector3f* pos = x.cloud->positions.data() - x.first;
            // Blocks of 64 Ki points between cancel checks and progress reports.
            for (std::size_t blockEnd = std::min(stopAt, g + 65536); g < stopAt; blockEnd = std::min(stopAt, g + 65536)) {
                if (ctx.cancelled()) { stop = true; return; }
                for (; g < blockEnd; ++g) {
                    const Eigen::Vector3f p = x.r * pos[g] + x.t;
                    const std::uint64_t key = voxelKey(p, inv);
                    if (key == ~std::uint64_t(0)) { ++bad; continue; }
                    if (key != runKey) {
                        if (run.n) table.add(runKey, run);
                        runKey = key;
                        run = {0, 0, 0, 0, 0};
                        corner = cornerOf(key);
                    }
                    run.x += p.x() - corner.x(); run.y += p.y() - corner.y(); run.z += p.z() - corner.z();
                    ++run.n;
                    run.mask |= bit;
                }
                if (k + 1 == nt) ctx.report(0.9 * double(g - b) / double(std::max<std::size_t>(1, e - b)));
            }
        }
        if (run.n) table.add(runKey, run);
        invalid[k] = bad;
    });
    if (stop) return cancelled();
    for (std::size_t k = 0; k < nt; ++k) out.droppedNonFinite += invalid[k];
    // Merge into the first table (a voxel straddling a chunk border appears in two).
    VoxelTable& all = tables[0];
    for (std::size_t k = 1; k < nt; ++k) {
        for (const auto& e : tables[k].slots)
            if (e.key != ~std::uint64_t(0)) all.add(e.key, e.acc);
        std::vector<VoxelTable::Entry>().swap(tables[k].slots);
    }
    const std::size_t voxels = all.used;
    if (voxels == 0) return makeError(ErrorCode::Degenerate, "structure: the scans hold no finite point in range");
    out.cloud.positions.resize(voxels);
    out.scanMask.resize(voxels);
    // Key order (z, then y, then x): the same cloud for any thread count, and neighbours close in
    // memory for the k-NN queries that follow.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
    order.reserve(voxels);
    for (std::size_t i = 0; i < all.slots.size(); ++i)
        if (all.slots[i].key != ~std::uint64_t(0)) order.emplace_back(all.slots[i].key, std::uint32_t(i));
    std::sort(order.begin(), order.end());
    for (std::size_t w = 0; w < voxels; ++w) {
        const VoxelAcc& a = all.slots[order[w].second].acc;
        const float n = float(a.n);
        out.cloud.positions[w] = cornerOf(order[w].first) + Eigen::Vector3f(a.x / n, a.y / n, a.z / n);
        out.scanMask[w] = a.mask;
    }
    ctx.report(1.0);
    return out;
}

Result<std::vector<std::uint8_t>> statisticalInliers(const Cloud& cloud, int k, double sigma, int threads,
                                                     const TaskContext& ctx, std::vector<Eigen::Vector3f>* normals, double relative) {
    const std::size_t n = cloud.size();
    std::vector<std::uint8_t> keep(n, 1);
    if (normals) normals->clear();
    if (k <= 0 || n <= std::size_t(k) + 1) return keep;
    if (normals) normals->assign(n, Eigen::Vector3f::UnitZ());
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3, std::uint32_t>;
    CloudAdaptor adaptor{cloud.positions};
    Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    ctx.report(0.2);
    std::vector<float> meanDist(n);
    const std::size_t kk = std::size_t(k);
    std::vector<std::uint32_t> neighbours(relative > 0 ? n * kk : 0); // k per point; the point itself pads a short list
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
            if (!neighbours.empty())
                for (std::size_t j = 0; j < kk; ++j) neighbours[i * kk + j] = j + 1 < got ? idx[j + 1] : std::uint32_t(i);
            if (normals && got >= 3) {
                const Eigen::Vector3f nrm = pcaNormal(cloud.positions, idx.data(), got);
                (*normals)[i] = nrm.z() < 0 ? Eigen::Vector3f(-nrm) : nrm;
            }
        }
    });
    if (stop) return cancelled();
    double mean = 0, sq = 0;
    for (float d : meanDist) { mean += d; sq += double(d) * d; }
    mean /= double(n);
    const double sd = std::sqrt(std::max(0.0, sq / double(n) - mean * mean));
    const double limit = mean + sigma * sd;
    std::vector<float> theirs(kk);
    for (std::size_t i = 0; i < n; ++i) {
        if (meanDist[i] <= limit) continue;
        keep[i] = 0;
        if (neighbours.empty()) continue;
        for (std::size_t j = 0; j < kk; ++j) theirs[j] = meanDist[neighbours[i * kk + j]];
        std::nth_element(theirs.begin(), theirs.begin() + std::ptrdiff_t(kk / 2), theirs.end());
        if (meanDist[i] <= relative * theirs[kk / 2]) keep[i] = 2;
    }
    ctx.report(1.0);
    return keep;
}

void compact(MergedCloud& m, const std::vector<std::uint8_t>& keep) {
    std::size_t w = 0;
    const bool normals = m.cloud.normals.size() == m.cloud.positions.size();
    m.sparse.clear();
    if (std::find(keep.begin(), keep.end(), std::uint8_t(2)) != keep.end()) m.sparse.assign(m.cloud.positions.size(), 0);
    for (std::size_t i = 0; i < m.cloud.positions.size(); ++i) {
        if (!keep[i]) continue;
        if (!m.sparse.empty()) m.sparse[w] = keep[i] == 2;
        m.cloud.positions[w] = m.cloud.positions[i];
        if (normals) m.cloud.normals[w] = m.cloud.normals[i];
        m.scanMask[w] = m.scanMask[i];
        ++w;
    }
    m.cloud.positions.resize(w);
    if (normals) m.cloud.normals.resize(w);
    m.scanMask.resize(w);
    if (!m.sparse.empty()) m.sparse.resize(w);
}

} // namespace scantag::structure
