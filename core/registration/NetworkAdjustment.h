#pragma once
// Network adjustment of all scan poses from all target observations (Ceres, Huber loss): unknowns
// are every scan's pose except scan 0 (fixed, the UCS) and every target's world position. Poses are
// parameterised as a small world-frame rotation vector on top of the initial rotation plus the
// scanner position, so the reported covariance is directly the world-frame uncertainty.
// Covariance (ceres::Covariance) is scaled by the a-posteriori variance factor when the network has
// redundancy, by pickSigmaM^2 otherwise. Reentrant. Errors: InvalidArgument (no observations, an
// observation naming an unknown scan), Degenerate (an initial pose missing, the solver failing),
// Cancelled.
#include "core/base/Result.h"
#include "core/params/ParameterSet.h"
#include "core/registration/Observation.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace scantag::registration {

// Declared once, in NetworkAdjustment.cpp (parameter set "network_adjustment").
struct AdjustOptions {
    AdjustOptions();
    double huberM;               // Huber loss scale on each observation's 3-D residual
    int maxIterations;
    double pickSigmaM;           // a-priori sigma per axis, used when there is no redundancy
};

struct PoseSigma {
    bool known = false;            // false: the covariance could not be computed
    Eigen::Vector3d translationM = Eigen::Vector3d::Zero(); // 1-sigma per world axis
    Eigen::Vector3d rotationRad = Eigen::Vector3d::Zero();  // 1-sigma per world axis (small angles)
    double translationNormM() const { return translationM.norm(); }
    double rotationNormRad() const { return rotationRad.norm(); }
};

struct ObservationResidual {
    std::size_t scan = 0;
    std::string target;
    Eigen::Vector3d dM = Eigen::Vector3d::Zero(); // world: worldFromScan * local - target position
    bool excluded = false;                        // not used in the solve; dM still reported
};

struct NetworkResult {
    std::vector<Eigen::Isometry3d> worldFromScan; // per scan
    std::vector<PoseSigma> sigma;                 // per scan; scan 0 is exact (known, zero)
    std::vector<std::pair<std::string, Eigen::Vector3d>> targets; // world positions, sorted by id
    std::vector<ObservationResidual> residuals;   // one per input observation, same order
    double rmsM = 0;                              // RMS of |d| over the used observations
    double varianceFactor = 0;                    // a-posteriori sigma0^2 per axis (m^2), 0 without redundancy
    int degreesOfFreedom = 0;
    int iterations = 0;
};

// `initial` holds a pose for every scan (e.g. from registerFromPicks); scans without any used
// observation keep their initial pose and report sigma.known = false.
Result<NetworkResult> adjustNetwork(const std::vector<Observation>& observations,
                                    const std::vector<Eigen::Isometry3d>& initial, const AdjustOptions& options,
                                    const TaskContext& ctx = {});

ParameterSet adjustParameters();
AdjustOptions adjustOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
