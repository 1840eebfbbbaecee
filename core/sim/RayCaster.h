#pragma once
// Nearest-hit ray casting over a scene's primitives, accelerated by a small bounding-volume
// hierarchy. Transparent primitives (glass) are ignored: the laser passes through them.
// The caster keeps a reference to the primitive list, which must outlive it and stay unchanged.
// Queries are const and thread-safe.
#include "core/sim/Primitive.h"

#include <optional>
#include <string>
#include <vector>

namespace scantag::sim {

struct CastHit {
    double t = 0;                 // metres along the unit direction
    int primitive = -1;           // index into the primitive list
    Eigen::Vector3d normal;       // facing the ray
    bool mainFace = false;        // see RayHit::mainFace
};

class RayCaster {
public:
    explicit RayCaster(const std::vector<Primitive>& primitives);

    // Nearest opaque hit with 0 < t < maxRangeM; dir must be unit length.
    std::optional<CastHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double maxRangeM) const;

    // True when nothing opaque lies strictly between from and to, ignoring the primitives whose
    // element id equals ignoreElement (e.g. the target sphere and its mount when sighting a target).
    bool segmentClear(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const std::string& ignoreElement) const;

private:
    struct Node {
        Eigen::AlignedBox3d box;
        int left = -1, right = -1;    // children; -1 for a leaf
        int first = 0, count = 0;     // leaf range in order_
    };
    int build(int first, int count);
    template <typename Visit>
    void traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& invDir, double& tMax, Visit&& visit) const;

    const std::vector<Primitive>& prims_;
    std::vector<int> order_;          // bounded primitives, permuted by the build
    std::vector<int> unbounded_;      // ground planes, tested for every ray
    std::vector<Eigen::AlignedBox3d> boxes_;
    std::vector<Node> nodes_;
};

} // namespace scantag::sim
