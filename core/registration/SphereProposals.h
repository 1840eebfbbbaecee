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

// Declared once, in SphereProposals.cpp (parameter set "sphere_proposals"), except the radius: it
// is the sphere fit's (target_fit.target_radius_m), since a proposal is confirmed by that fit.
struct ProposalOptions {
    ProposalOptions();
    double radiusM;
    double voxelM;                 // down-sampling before normals and voting
    int normalNeighbours;
    double inlierBandM;            // |distance - radius| within this: on the sphere
    int minSupport;                // on-sphere points (after down-sampling) for a candidate
    double minCoverage;            // fraction of 12 angular sectors of the visible cap holding points
    double maxInsideFraction = 0.05; // points inside the sphere, relative to the support
    double maxRmsM;
    int maxCandidates;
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
// `params` from proposalParameters(), `targetFit` from targetFitParameters() (the radius).
ProposalOptions proposalOptionsFrom(const ParameterSet& params, const ParameterSet& targetFit);

} // namespace scantag::registration
