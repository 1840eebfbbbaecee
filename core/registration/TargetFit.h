#pragma once
// Target snapping: turns an operator's click (or a rough pick) into a fiducial centre by fitting the
// target locally in the scan's own frame.
//  - Spheres of known radius: a known-radius RANSAC seed on the points within
//    neighbourhoodFactor * radius of the click, refined by Gauss-Newton with Tukey weights.
//  - Planar disc targets (a bright disc on a dark plate): robust plane fit, Otsu split of the
//    intensities, circle fit to the bright/dark edge in the plane.
//  - Planar 2x2 checkerboard targets: robust plane fit, Otsu split, a coarse search of the crossing
//    (centre and angle) that best explains the bright/dark quadrants, then the two edge lines fitted
//    to the bright/dark boundary samples; the centre is their intersection (CheckerboardFit.cpp).
// A fit that is clearly wrong is refused with the reason (ErrorCode::Degenerate): too few points,
// RMS too high, the centre on the scanner's side of the surface, or a centre far from the click.
// All functions are reentrant; the cloud is only read. Units: metres.
#include "core/base/Result.h"
#include "core/geometry/Cloud.h"
#include "core/geometry/SphereTarget.h"
#include "core/params/ParameterSet.h"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace scantag::registration {

// The parameters of the three fits are declared once, in TargetFit.cpp (parameter set
// "target_fit": name, unit, range, default, help and the members each fills); the constructors
// give those defaults, so `SphereFitOptions o;` and a default set agree. Members without a
// parameter keep their initializer here.
struct SphereFitOptions {
    SphereFitOptions();
    double radiusM;                    // known target radius (kSphereTargetRadiusM)
    double neighbourhoodFactor;        // points within factor * radius of the click are used
    int minPoints;                     // fewer inliers: refused
    double maxRmsM;                    // larger inlier RMS: refused
    double tukeyM;                     // residual cut-off of the robust refinement
    int maxIterations = 30;
};

struct DiscFitOptions {
    DiscFitOptions();
    double discRadiusM;                // radius of the bright disc
    double neighbourhoodM;             // points within this distance of the click are used
    int minPoints;
    double maxPlaneRmsM;               // plane fit RMS above this: refused
    double radiusToleranceM = 0.015;   // fitted edge radius farther than this from discRadiusM: refused
};

struct CheckerFitOptions {
    CheckerFitOptions();
    double neighbourhoodM;             // points within this distance of the click are used
    int minPoints;
    double maxPlaneRmsM;               // plane fit RMS above this: refused
    double maxEdgeRmsM;                // edge-line RMS above this: refused
    double minAgreement = 0.8;         // fraction of plate points whose brightness fits the 2x2 pattern
    double searchM = 0.05;             // the crossing is searched this far from the click's projection
};

// Which fit snaps a pick.
enum class TargetKind { Sphere, Disc, Checkerboard };
// "sphere", "disc", "checkerboard"; nullopt for anything else.
std::optional<TargetKind> targetKindFromName(const std::string& name);

struct TargetFit {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // scan-local frame
    double rmsM = 0;                                  // sphere: radial residual RMS; disc: edge-circle RMS; checker: edge-line RMS
    std::size_t pointsUsed = 0;                       // inliers of the final fit
    double shiftM = 0;                                // distance from the click to the centre
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(); // plate targets only: plate normal towards the scanner
};

// scannerOrigin: the sensor position in the scan frame (the fit must face it). subject names the
// pick in messages, e.g. "target T3 in scan_01".
Result<TargetFit> fitSphereTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                  const SphereFitOptions& options, const std::string& subject);
// Needs intensity on the cloud (InvalidArgument otherwise).
Result<TargetFit> fitDiscTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                const DiscFitOptions& options, const std::string& subject);
// Needs intensity on the cloud (InvalidArgument otherwise). Refuses (Degenerate) too few points, a
// rough plate, no 2x2 pattern (agreement below minAgreement), edges that do not cross at about a
// right angle or do not run through the crossing on both sides, a high edge RMS.
Result<TargetFit> fitCheckerboardTarget(const Cloud& cloud, const Eigen::Vector3d& click, const Eigen::Vector3d& scannerOrigin,
                                        const CheckerFitOptions& options, const std::string& subject);

// Parameter set "target_fit" (names in snake_case with units) and its conversion. The sphere
// radius also places the proposals (proposalOptionsFrom), so one value serves both.
ParameterSet targetFitParameters();
SphereFitOptions sphereFitOptionsFrom(const ParameterSet& params);
DiscFitOptions discFitOptionsFrom(const ParameterSet& params);
CheckerFitOptions checkerFitOptionsFrom(const ParameterSet& params);

} // namespace scantag::registration
