#pragma once
// Leave-one-out QA of target observations. For observation (scan s, target t): the targets' world
// positions are re-estimated from the other scans only, scan s's pose is re-solved (rigid, SVD) from
// its other targets against them, and the residual of t under that pose is its leave-one-out
// residual. A wrong correspondence cannot hide in its own solve, so it stands out.
// Flagging is iterative: the worst observation above the threshold is flagged and left out of the
// following rounds, until none exceeds it (so a swapped pair is found one after the other).
// Threshold: max(minFlagM, factor * median) or above maxFlagM regardless. Flags never exclude by
// themselves; the caller decides. Reentrant.
#include "core/params/ParameterSet.h"
#include "core/registration/Observation.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace scantag::registration {

struct QaOptions {
    double factor = 3.0;       // flag when the LOO residual exceeds factor x the median ...
    double minFlagM = 0.005;   // ... and this floor (pure noise is never flagged)
    double maxFlagM = 0.020;   // always flag above this
};

struct LooResult {
    std::optional<double> looM; // absent: too few other targets to re-solve the scan (< 3)
    bool flagged = false;
};

// One entry per observation, same order. Excluded observations get no LOO value and are never flagged.
// worldFromScan: the current poses (e.g. adjusted), used to place other scans' observations.
std::vector<LooResult> leaveOneOut(const std::vector<Observation>& observations,
                                   const std::vector<Eigen::Isometry3d>& worldFromScan, const QaOptions& options);

ParameterSet qaParameters();
QaOptions qaOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
