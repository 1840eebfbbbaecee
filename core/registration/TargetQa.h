#pragma once
// Leave-one-out QA of target observations. For observation (scan s, target t): scan s's pose relative
// to each other scan that sees t is re-solved robustly (3-subset consensus, see TargetQa.cpp) from
// their other common targets, and t's disagreement under that pose is taken; the LOO residual is the
// smallest over those scans. A wrong label cannot hide in its own solve, and because every reference
// is one scan's own observations (not a mean over scans) a wrong label elsewhere cannot contaminate
// the correct observations' values. Without such a scan, a robust solve against the other scans'
// observations placed by the current poses is used instead.
// Flagging is iterative: the worst observation above the threshold is flagged and left out of the
// following rounds, until none exceeds it (so a swapped pair is found one after the other). The
// poses the fallback places observations with were solved with the flagged observations in, so a
// swapped pair can have thrown a scan off by metres; when a Reposer is given, the poses are solved
// again without the flagged observations after each flag, and scans it cannot place stop serving as
// references (otherwise a correct observation of a target shared only with the thrown scan is
// flagged in its place).
// Once every flag is in, each flagged observation is tried again with only the other flags left
// out and cleared if it then passes (a bad pick can make a correct one of its scan worst first).
// Threshold: max(minFlagM, factor * median) or above maxFlagM regardless. Flags never exclude by
// themselves; the caller decides. Reentrant.
#include "core/params/ParameterSet.h"
#include "core/registration/Observation.h"

#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <vector>

namespace scantag::registration {

// Declared once, in TargetQa.cpp (parameter set "target_qa").
struct QaOptions {
    QaOptions();
    double factor;             // flag when the LOO residual exceeds factor x the median ...
    double minFlagM;           // ... and this floor (pure noise is never flagged)
    double maxFlagM;           // always flag above this
};

struct LooResult {
    std::optional<double> looM; // absent: too few other targets to re-solve the scan (< 3)
    bool flagged = false;
};

// One entry per observation, same order. Excluded observations get no LOO value and are never flagged.
// worldFromScan: the current poses (e.g. adjusted), used to place other scans' observations.
// Poses of every scan from the observations not marked excluded; nullopt for a scan it cannot place.
// An empty vector means the solve failed, and the previous poses are kept.
using Reposer = std::function<std::vector<std::optional<Eigen::Isometry3d>>(const std::vector<Observation>&)>;

std::vector<LooResult> leaveOneOut(const std::vector<Observation>& observations,
                                   const std::vector<Eigen::Isometry3d>& worldFromScan, const QaOptions& options,
                                   const Reposer& repose = {});

ParameterSet qaParameters();
QaOptions qaOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
