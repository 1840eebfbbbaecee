#pragma once
// Point-to-plane ICP with a Tukey kernel, our own: nanoflann kd-tree on the target (built once),
// k-NN PCA normals (estimated lazily, only for target points that are ever matched, when the target
// comes without normals), correspondences and the 6x6 normal equations accumulated in parallel (TBB).
// Pairs farther apart than maxCorrespondenceM are outside the overlap and take no part. Each step is
// the small-angle (linearised) solution, applied as a left update in the world frame. With
// sourceSampleM > 0 the iterations pair one source point per voxel of that size (coarse to fine: the
// first iterations at twice the size); the reported fitness and inlier RMSE are then measured on
// every source point at the final pose, so they compare with a run that iterates on all points.
// Reentrant; inputs are only read. Errors: InvalidArgument (empty or too small inputs), Degenerate
// (fewer than 6 correspondences, or a singular system: e.g. a single plane), Cancelled.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/params/ParameterSet.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Geometry>

#include <vector>

namespace scantag::registration {

// The members filled by parameter set "icp" are declared once, in Icp.cpp (name, unit, range,
// default, help); the constructor gives those defaults.
struct IcpOptions {
    IcpOptions();
    double voxelM;                     // down-sampling of both clouds; 0 keeps every point
    int normalNeighbours;
    double maxCorrespondenceM;
    double tukeyM;                     // point-to-plane residuals beyond this get no weight
    int maxIterations;
    double convergenceM = 1e-5;        // stop when a step moves less than this ...
    double convergenceRad = 1e-6;      // ... and turns less than this
    double sourceSampleM = 0;          // icpPointToPlane: voxel of the source subsample that is paired; 0 pairs all
    // Not the ICP's own: registerScans warns when ICP moves a pose more than this multiple of its
    // target-solution sigma. Here because it is a parameter of the "icp" set.
    double warnSigmaFactor;
};

struct IcpResult {
    Eigen::Isometry3d worldFromSource = Eigen::Isometry3d::Identity();
    double fitness = 0;          // fraction of source points with a correspondence (the overlap)
    double inlierRmseM = 0;      // RMS point-to-point distance of those correspondences (as Open3D reports it)
    double planeRmseM = 0;       // RMS point-to-plane distance of the weighted inliers of the last iteration
    int iterations = 0;
    bool converged = false;
    double shiftM = 0;           // how far the source frame's origin moved from the initial pose
    double rotationRad = 0;      // angle of the rotation change
    std::size_t sourcePoints = 0, targetPoints = 0; // after down-sampling
    std::size_t pairedPoints = 0;                   // source points paired per iteration (sourceSampleM)
};

// Low level: source points in their own frame, target points in the world frame (with normals, or
// empty to estimate them). Both in double origin + float offsets as in Cloud.
struct IcpCloud {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3f> points;
    std::vector<Eigen::Vector3f> normals;    // target only; estimated when empty
    Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero(); // for normal orientation, in this cloud's frame
};
Result<IcpResult> icpPointToPlane(const IcpCloud& source, const Eigen::Isometry3d& initialWorldFromSource,
                                  const IcpCloud& target, const IcpOptions& options, const TaskContext& ctx = {});

// High level: `source` against the union of `references`, each placed by its pose (the scans'
// own worldFromScan is not used), all voxel-downsampled by options.voxelM.
struct IcpReference {
    const Scan* scan = nullptr;
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
};
Result<IcpResult> refineScan(const Scan& source, const Eigen::Isometry3d& initialWorldFromSource,
                             const std::vector<IcpReference>& references, const IcpOptions& options,
                             const TaskContext& ctx = {});

ParameterSet icpParameters();
IcpOptions icpOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
