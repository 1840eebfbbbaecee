#pragma once
// Automatic sphere-target candidates for the operator to confirm or dismiss; they never become picks
// by themselves. Method: the scan is voxel-downsampled and given k-NN normals; every point with its
// normal is a one-point hypothesis of a known-radius sphere centre (the point pushed one radius
// away from the scanner along its normal). Hypotheses are accumulated on a grid; each well-supported
// cell is checked by consensus (points on the sphere surface, almost none inside it, the cap seen
// from the scanner covered all round) and refined by the same robust fit as snapping.
// Reentrant; the scan is only read. Errors: InvalidArgument, Cancelled.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/params/ParameterSet.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Core>

#include <vector>

namespace scantag::registration {

struct ProposalOptions {
    double radiusM = 0.0725;
    double voxelM = 0.01;          // down-sampling before normals and voting
    int normalNeighbours = 12;
    double inlierBandM = 0.006;    // |distance - radius| within this: on the sphere
    int minSupport = 30;           // on-sphere points (after down-sampling) for a candidate
    double minCoverage = 0.75;     // fraction of 12 angular sectors of the visible cap holding points
    double maxInsideFraction = 0.05; // points inside the sphere, relative to the support
    double maxRmsM = 0.006;
    int maxCandidates = 50;
};

struct SphereProposal {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // scan-local frame
    double score = 0;        // 0..1: coverage * (1 - rms / maxRms), higher is better
    std::size_t support = 0; // on-sphere points (down-sampled)
    double coverage = 0;
    double rmsM = 0;
};

// Sorted by score, best first; candidates closer than one radius to a better one are dropped.
Result<std::vector<SphereProposal>> proposeSphereTargets(const Scan& scan, const ProposalOptions& options,
                                                         const TaskContext& ctx = {});

ParameterSet proposalParameters();
ProposalOptions proposalOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
