#pragma once
// Registers scans from target picks: scan 0 is the universal coordinate system (UCS). Scans are
// added greedily: each round solves every unregistered scan that shares >= 3 targets with the
// targets already placed in the world, taking the one with the most shared targets first.
// This is the pairwise/sequential solution; the registration issue adds network adjustment, QA
// and ICP on top of it.
#include "core/registration/Picks.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace scantag::registration {

struct TargetReport {
    std::string id;
    int observations = 0;      // scans (among the registered) that saw it
    double residualM = 0;      // RMS distance of its world observations from their mean (0 if seen once)
};

struct PickRegistrationResult {
    std::vector<std::optional<Eigen::Isometry3d>> worldFromScan; // per input scan; nullopt = not registered
    std::vector<std::string> unregisteredReasons;                 // one line per unregistered scan
    std::vector<TargetReport> targets;                            // sorted by id
    double rmsM = 0;                                              // over all observations of multi-scan targets
};

// `scanNames` in input order; names in the picks that match no scan are ignored with a log line.
// Fails only if scan 0 has no picks at all.
Result<PickRegistrationResult> registerFromPicks(const std::vector<std::string>& scanNames,
                                                 const std::vector<Pick>& picks, const TaskContext& ctx = {});

} // namespace scantag::registration
