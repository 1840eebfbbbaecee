#pragma once
// Private to core/registration: a nanoflann kd-tree over float points, voxel down-sampling and
// k-NN PCA normals shared by target snapping, sphere proposals and ICP. nanoflann stays out of
// every public header.
#include "core/tasks/TaskContext.h"

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace scantag::registration::detail {

struct PointsAdaptor {
    const std::vector<Eigen::Vector3f>* pts = nullptr;
    std::size_t kdtree_get_point_count() const { return pts->size(); }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][Eigen::Index(d)]; }
    template <class Box> bool kdtree_get_bbox(Box&) const { return false; }
};

// Holds a reference to `pts`: the vector must outlive the index and stay unchanged. Queries are
// const and thread-safe.
class KdIndex {
public:
    explicit KdIndex(const std::vector<Eigen::Vector3f>& pts)
        : adaptor_{&pts}, tree_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}

    // Indices (and squared distances) of points within radiusM of q, unsorted.
    void radius(const Eigen::Vector3f& q, float radiusM, std::vector<std::pair<std::uint32_t, float>>& out) const {
        out.clear();
        tree_.radiusSearch(q.data(), radiusM * radiusM, out, nanoflann::SearchParams(32, 0, false));
    }
    // Up to k nearest; returns how many were found.
    std::size_t knn(const Eigen::Vector3f& q, std::size_t k, std::uint32_t* idx, float* d2) const {
        return tree_.knnSearch(q.data(), k, idx, d2);
    }
    bool nearest(const Eigen::Vector3f& q, std::uint32_t& idx, float& d2) const { return knn(q, 1, &idx, &d2) == 1; }
    // The nearest point closer than sqrt(maxD2), if any. The bound prunes the descent, which is what
    // makes ICP's correspondence search cheap for points outside the overlap.
    bool nearestWithin(const Eigen::Vector3f& q, float maxD2, std::uint32_t& idx, float& d2) const {
        NearestWithin rs{maxD2};
        tree_.findNeighbors(rs, q.data(), nanoflann::SearchParams());
        if (!rs.found) return false;
        idx = rs.index;
        d2 = rs.best;
        return true;
    }
    std::size_t size() const { return adaptor_.pts->size(); }

private:
    struct NearestWithin {
        float best;
        std::uint32_t index = 0;
        bool found = false;
        std::size_t size() const { return found ? 1 : 0; }
        bool full() const { return true; } // the bound is live from the start
        bool addPoint(float dist, std::uint32_t i) {
            if (dist < best) { best = dist; index = i; found = true; }
            return true;
        }
        float worstDist() const { return best; }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>, PointsAdaptor, 3,
                                                     std::uint32_t>;
    PointsAdaptor adaptor_;
    Tree tree_;
};

// One point per occupied voxel (the centroid of its points), with the mean intensity when given.
// voxelM <= 0 copies the input. Deterministic order (sorted by voxel key).
struct Downsampled {
    std::vector<Eigen::Vector3f> points;
    std::vector<std::uint32_t> sourceOfPoint; // one original index per output point (the first in its voxel)
};
Downsampled voxelDownsample(const std::vector<Eigen::Vector3f>& pts, float voxelM);

// Unit normals from the k nearest neighbours' covariance (smallest eigenvector), oriented towards
// `viewpoint`. Points with fewer than 3 neighbours get a zero normal. Parallel over TBB; returns
// false when cancelled.
bool estimateNormals(const std::vector<Eigen::Vector3f>& pts, const KdIndex& index, int k, const Eigen::Vector3f& viewpoint,
                     std::vector<Eigen::Vector3f>& normals, const TaskContext& ctx);
// The same normal for one point i (k clamped to 3..128); zero with fewer than 3 neighbours.
Eigen::Vector3f pointNormal(const std::vector<Eigen::Vector3f>& pts, const KdIndex& index, int k, const Eigen::Vector3f& viewpoint,
                            std::size_t i);

// Tukey biweight for residual r with cut-off c (0 beyond), and Huber's weight with threshold k.
inline double tukeyWeight(double r, double c) {
    if (std::abs(r) >= c) return 0.0;
    const double u = r / c;
    return (1 - u * u) * (1 - u * u);
}
inline double huberWeight(double r, double k) { return std::abs(r) <= k ? 1.0 : k / std::abs(r); }

} // namespace scantag::registration::detail
