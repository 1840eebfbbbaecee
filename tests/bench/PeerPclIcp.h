#pragma once
// PCL's point-to-plane ICP as a peer of bench_icp: pcl::IterativeClosestPointWithNormals (whose
// default estimator is TransformationEstimationPointToPlaneLLS) with target normals from
// pcl::NormalEstimationOMP (k nearest neighbours, oriented to the target's scanner). PCL headers
// stay in PeerPclIcp.cpp: one unit including pcl/registration costs tens of seconds to compile.
#include "core/geometry/Cloud.h"

#include <Eigen/Geometry>

namespace scantag::bench {

struct PclIcpRun {
    double normalsS = 0, icpS = 0;
    Eigen::Isometry3d targetFromSource = Eigen::Isometry3d::Identity();
    double fitnessScore = 0; // PCL's getFitnessScore(maxCorrespondenceM): mean squared distance, m^2
    bool converged = false;
};

// Both clouds as PCL floats in their local frames (origin added); `viewpoint` is the target's
// scanner in the target's frame. Threads: PCL's OMP normals use `threads`; its ICP is serial.
PclIcpRun pclPointToPlaneIcp(const Cloud& source, const Cloud& target, const Eigen::Vector3d& viewpoint,
                             const Eigen::Isometry3d& initTargetFromSource, double maxCorrespondenceM, int iterations,
                             int normalNeighbours, int threads);

} // namespace scantag::bench
