#pragma once
// The whole target-based registration, as the CLI (`register`, `run --picks`) and later the GUI run
// it: resolve picks (names or indices; grid cells), snap each to the fitted target centre (sphere,
// disc or checkerboard, options.targetKind), chain
// the scans greedily from scan 0 (PickRegistration) for a start, adjust the network (Ceres), flag
// outliers by leave-one-out, optionally exclude them and solve again, optionally refine with ICP.
// Scan 0 is the UCS. Reentrant; scans are only read. Errors: InvalidArgument (no scans, a pick naming
// an unknown scan or a cell outside the grid), Degenerate (scan 0 unusable), Cancelled.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/registration/Icp.h"
#include "core/registration/NetworkAdjustment.h"
#include "core/registration/Picks.h"
#include "core/registration/TargetFit.h"
#include "core/registration/TargetQa.h"
#include "core/tasks/TaskContext.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace scantag::registration {

struct RegistrationOptions {
    bool snap = true;                  // false: use the picked points as centres
    SphereFitOptions sphere;
    TargetKind targetKind = TargetKind::Sphere; // which fit snaps the picks
    DiscFitOptions disc;
    CheckerFitOptions checker;
    bool adjust = true;                // false: greedy chaining only
    AdjustOptions adjustment;
    QaOptions qa;
    bool excludeFlagged = false;       // leave flagged observations out and solve again
    std::set<std::string> exclude;     // "T3" (every scan) or "T3@scan_01" (one observation)
    bool icp = false;
    IcpOptions icpOptions;            // with the warning factor for ICP moves
};

struct PickOutcome {
    std::string target;
    std::size_t scan = 0;
    Eigen::Vector3d raw = Eigen::Vector3d::Zero();    // the clicked point (cell picks: the cell's point)
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // what the solve used (snapped, or raw when snapping is off)
    std::optional<TargetFit> fit;
    std::string refusal;                              // non-empty: snapping refused, pick not used
};

struct ResidualRow {
    std::size_t scan = 0;
    std::string target;
    Eigen::Vector3d dM = Eigen::Vector3d::Zero(); // world offset from the target's adjusted position
    std::optional<double> looM;
    bool flagged = false;
    bool excluded = false;
};

struct TargetRow {
    std::string id;
    int observations = 0;  // used in the solve
    double rmsM = 0;       // RMS |d| over those (0 when seen once)
    bool rejected = false; // some observation of it was excluded
};

struct ScanOutcome {
    std::string name;
    bool registered = false;
    std::string reason;                                    // why not, when not registered
    Eigen::Isometry3d targetPose = Eigen::Isometry3d::Identity(); // from the targets
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity(); // final (after ICP when run)
    PoseSigma sigma;
    std::optional<IcpResult> icp;
    std::string icpNote;                                   // ICP failure or its warning
};

struct RegistrationResult {
    std::vector<PickOutcome> picks;
    std::vector<ScanOutcome> scans;
    std::vector<ResidualRow> residuals;
    std::vector<TargetRow> targets;
    double rmsM = 0;
    bool adjusted = false;
    int degreesOfFreedom = 0;
    std::vector<std::string> warnings;
};

Result<RegistrationResult> registerScans(const std::vector<Scan>& scans, const std::vector<Pick>& picks,
                                         const RegistrationOptions& options, const TaskContext& ctx = {});

} // namespace scantag::registration
