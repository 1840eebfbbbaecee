#include "core/sim/RayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Entry distance of the ray into the box, or +inf when it misses within [0, tMax].
inline double boxEntry(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& inv, double tMax) {
    double t0 = 0, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        double lo = (b.min()[a] - o[a]) * inv[a];
        double hi = (b.max()[a] - o[a]) * inv[a];
        if (std::isnan(lo) || std::isnan(hi)) continue; // ray parallel to and on the slab boundary
        if (lo > hi) std::swap(lo, hi);
        t0 = std::max(t0, lo);
        t1 = std::min(t1, hi);
        if (t0 > t1) return kInf;
    }
    return t0;
}

} // namespace

RayCaster::RayCaster(const std::vector<Primitive>& primitives) : prims_(primitives) {
    boxes_.resize(prims_.size());
    for (std::size_t i = 0; i < prims_.size(); ++i) {
        if (prims_[i].material.transparent) continue;
        if (prims_[i].kind == PrimitiveKind::Ground) {
            unbounded_.push_back(int(i));
            continue;
        }
        // A little padding keeps flat primitives (quads, polygons) from having zero-thickness boxes.
        boxes_[i] = prims_[i].bounds();
        boxes_[i].min().array() -= 1e-6;
        boxes_[i].max().array() += 1e-6;
        order_.push_back(int(i));
    }
    if (!order_.empty()) {
        nodes_.reserve(2 * order_.size());
        build(0, int(order_.size()));
    }
}

int RayCaster::build(int first, int count) {
    const int index = int(nodes_.size());
    nodes_.push_back({});
    Eigen::AlignedBox3d box, centres;
    for (int i = first; i < first + count; ++i) {
        box.extend(boxes_[order_[i]]);
        centres.extend(boxes_[order_[i]].center());
    }
    nodes_[index].box = box;
    if (count <= 3) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    int axis = 0;
    centres.sizes().maxCoeff(&axis);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count, [&](int a, int b) {
        const double ca = boxes_[a].center()[axis], cb = boxes_[b].center()[axis];
        return ca < cb || (ca == cb && a < b); // total order: the tree must not depend on the library's tie handling
    });
    const int left = build(first, mid - first);
    const int right = build(mid, first + count - mid);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

template <typename Visit>
void RayCaster::traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& invDir, double& tMax,
                         Visit&& visit) const {
    if (nodes_.empty()) return;
    int stack[64];
    int top = 0;
    if (boxEntry(nodes_[0].box, origin, invDir, tMax) == kInf) return;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (n.left < 0) {
            for (int i = n.first; i < n.first + n.count; ++i)
                if (boxEntry(boxes_[order_[i]], origin, invDir, tMax) != kInf && !visit(order_[i])) return;
            continue;
        }
        const double tl = boxEntry(nodes_[n.left].box, origin, invDir, tMax);
        const double tr = boxEntry(nodes_[n.right].box, origin, invDir, tMax);
        // Push the farther child first so the nearer one is explored first and shrinks tMax.
        if (tl <= tr) {
            if (tr != kInf) stack[top++] = n.right;
            if (tl != kInf) stack[top++] = n.left;
        } else {
            if (tl != kInf) stack[top++] = n.left;
            if (tr != kInf) stack[top++] = n.right;
        }
    }
}

std::optional<CastHit> RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double maxRangeM) const {
    const Eigen::Vector3d inv = dir.cwiseInverse();
    double best = maxRangeM;
    std::optional<CastHit> result;
    auto test = [&](int i) {
        if (auto h = prims_[i].intersect(origin, dir, 0.0, best)) {
            best = h->t;
            result = CastHit{h->t, i, h->normal, h->mainFace};
        }
        return true;
    };
    for (int i : unbounded_) test(i);
    traverse(origin, inv, best, test);
    return result;
}

bool RayCaster::segmentClear(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             const std::string& ignoreElement) const {
    const Eigen::Vector3d delta = to - from;
    const double length = delta.norm();
    if (length == 0) return true;
    const Eigen::Vector3d dir = delta / length;
    const Eigen::Vector3d inv = dir.cwiseInverse();
    bool clear = true;
    double limit = length;
    auto test = [&](int i) {
        if (prims_[i].element == ignoreElement) return true;
        if (prims_[i].intersect(from, dir, 0.0, length)) {
            clear = false;
            return false;
        }
        return true;
    };
    for (int i : unbounded_)
        if (!test(i)) return false;
    traverse(from, inv, limit, test);
    return clear;
}

} // namespace scantag::sim
