// Every parameter set as it was before the sets were declared once (issue 16), written out by a
// dump of the old code: the conversion must keep each parameter's name, label, type, unit,
// default, range and help, and every options struct's defaults. Changes made on purpose are listed
// with their reason; anything else that differs is a typo.
#include "core/io/RigLogIO.h"
#include "core/registration/Icp.h"
#include "core/registration/NetworkAdjustment.h"
#include "core/registration/SphereProposals.h"
#include "core/registration/TargetFit.h"
#include "core/registration/TargetQa.h"
#include "core/structure/StructureParams.h"

#include <gtest/gtest.h>

#include <set>

namespace scantag {
namespace {

struct Row {
    const char* name;
    const char* label;
    ParamType type;
    const char* unit;
    double def, min, max; // Bool: 1 or 0
    const char* help;
};
struct Set {
    const char* name;
    std::vector<Row> rows;
};

// clang-format off
const std::vector<Set> kBefore = {
    {"structure", {
        {"voxel_size_m", "Voxel size", ParamType::Double, "m", 0.02, 0.0050000000000000001, 0.20000000000000001, "Downsampling grid for the detection stages"},
        {"outlier_neighbours", "Outlier neighbours", ParamType::Int, "", 8, 0, 64, "k of the statistical outlier filter; 0 turns it off"},
        {"outlier_sigma", "Outlier sigma", ParamType::Double, "", 3, 0.5, 20, "Drop points whose mean k-NN distance exceeds mean + sigma * std"},
        {"outlier_relative", "Outlier neighbour ratio", ParamType::Double, "", 2, 0, 20, "Keep such a point when its mean k-NN distance is at most this times its neighbours' (a far or grazing surface is sparse all over); 0 drops them all, as PCL's filter"},
        {"plane_band_m", "Plane band", ParamType::Double, "m", 0.029999999999999999, 0.0050000000000000001, 0.20000000000000001, "Half-width of the band of points fitted to floor, ceiling and walls"},
        {"histogram_bin_m", "Height histogram bin", ParamType::Double, "m", 0.01, 0.002, 0.10000000000000001, ""},
        {"top_view_cell_m", "Top-view cell", ParamType::Double, "m", 0.02, 0.0050000000000000001, 0.20000000000000001, "Pixel size of the top-view image I"},
        {"wall_band_below_ceiling_m", "Wall band depth", ParamType::Double, "m", 0.17999999999999999, 0.059999999999999998, 2, "The top view uses points from this far below the ceiling up to 4 cm below it: above wardrobes, doors and windows"},
        {"min_wall_length_m", "Minimum wall length", ParamType::Double, "m", 0.40000000000000002, 0.10000000000000001, 5, ""},
        {"wall_assign_m", "Wall assignment distance", ParamType::Double, "m", 0.059999999999999998, 0.01, 0.29999999999999999, ""},
        {"wall_fit_m", "Wall fit band", ParamType::Double, "m", 0.014999999999999999, 0.0030000000000000001, 0.10000000000000001, "Half-width of the final least-squares refit"},
        {"label_cell_m", "Occupancy cell", ParamType::Double, "m", 0.02, 0.0050000000000000001, 0.20000000000000001, ""},
        {"label_on_plane_m", "On-plane tolerance", ParamType::Double, "m", 0.029999999999999999, 0.0050000000000000001, 0.20000000000000001, "A return this close to the wall plane occupies its cell"},
        {"min_opening_size_m", "Minimum opening size", ParamType::Double, "m", 0.29999999999999999, 0.050000000000000003, 3, ""},
        {"door_floor_gap_m", "Door floor gap", ParamType::Double, "m", 0.10000000000000001, 0, 0.5, "An opening starting this close to the floor is a door"},
        {"hole_max_depth_m", "Hole depth", ParamType::Double, "m", 4, 0.20000000000000001, 50, "A sill opening whose interior is three quarters seen closer than this is a hole (interior), otherwise a window"},
        {"detect_moldings", "Detect moldings", ParamType::Bool, "", 1, 0, 1, "Skirting boards, crown moldings and architraves around openings"},
        {"molding_min_depth_m", "Molding minimum depth", ParamType::Double, "m", 0.0060000000000000001, 0.002, 0.029999999999999999, "A molding stands at least this far proud of the wall; posters and paint stay below it"},
        {"molding_max_depth_m", "Molding maximum depth", ParamType::Double, "m", 0.025000000000000001, 0.01, 0.14999999999999999, "Deepest molding looked for; raise it for deep crowns (furniture close to a wall then comes into view)"},
        {"molding_max_profile_m", "Molding maximum profile", ParamType::Double, "m", 0.25, 0.050000000000000003, 0.59999999999999998, "Widest skirting, crown or architrave face looked for beside the floor, the ceiling and each opening"},
        {"column_min_size_m", "Column minimum size", ParamType::Double, "m", 0.10000000000000001, 0.02, 2, ""},
        {"column_max_size_m", "Column maximum size", ParamType::Double, "m", 1.2, 0.10000000000000001, 5, ""},
        {"tag_tolerance_m", "Tag tolerance", ParamType::Double, "m", 0.059999999999999998, 0.0050000000000000001, 0.5, "A tag matches when each dimension is this close"},
        {"threads", "Threads", ParamType::Int, "", 2, 1, 16, ""},
    }},
    {"target_fit", {
        {"target_radius_m", "Sphere radius", ParamType::Double, "m", 0.072499999999999995, 0.0050000000000000001, 1, "Known radius of the sphere targets"},
        {"neighbourhood_factor", "Neighbourhood", ParamType::Double, "x radius", 2, 1.1000000000000001, 5, "Points within this multiple of the radius around the click are fitted"},
        {"min_points", "Minimum points", ParamType::Int, "", 25, 5, 100000, "Fewer inliers: the fit is refused"},
        {"max_rms_m", "Maximum RMS", ParamType::Double, "m", 0.0060000000000000001, 0.0001, 0.10000000000000001, "Larger fit RMS: the fit is refused"},
        {"tukey_m", "Robust cut-off", ParamType::Double, "m", 0.01, 0.00050000000000000001, 0.20000000000000001, "Residuals beyond this get no weight"},
        {"disc_radius_m", "Disc radius", ParamType::Double, "m", 0.059999999999999998, 0.0050000000000000001, 1, "Radius of the bright disc of planar targets"},
        {"disc_neighbourhood_m", "Disc neighbourhood", ParamType::Double, "m", 0.14999999999999999, 0.01, 2, "Points within this distance of the click are fitted"},
        {"checker_neighbourhood_m", "Checkerboard neighbourhood", ParamType::Double, "m", 0.12, 0.01, 2, "Points within this distance of the click are fitted (2x2 checkerboard targets)"},
    }},
    {"icp", {
        {"voxel_m", "Voxel size", ParamType::Double, "m", 0.02, 0, 0.5, "Down-sampling of both clouds; 0 keeps all"},
        {"normal_neighbours", "Normal neighbours", ParamType::Int, "", 12, 3, 100, ""},
        {"max_correspondence_m", "Maximum pair distance", ParamType::Double, "m", 0.050000000000000003, 0.001, 5, "Farther pairs are outside the overlap"},
        {"tukey_m", "Robust cut-off", ParamType::Double, "m", 0.02, 0.00050000000000000001, 1, ""},
        {"max_iterations", "Maximum iterations", ParamType::Int, "", 30, 1, 1000, ""},
        {"warn_sigma_factor", "Warning factor", ParamType::Double, "x sigma", 3, 0.10000000000000001, 100, "Warn when ICP moves a pose more than this multiple of its target-solution sigma"},
    }},
    {"network_adjustment", {
        {"huber_m", "Huber scale", ParamType::Double, "m", 0.01, 0.0001, 1, "Observations farther than this from their target count linearly"},
        {"max_iterations", "Maximum iterations", ParamType::Int, "", 100, 1, 10000, ""},
        {"pick_sigma_m", "Pick sigma", ParamType::Double, "m", 0.002, 1.0000000000000001e-05, 0.10000000000000001, "A-priori sigma per axis, used when the network has no redundancy"},
    }},
    {"sphere_proposals", {
        {"target_radius_m", "Sphere radius", ParamType::Double, "m", 0.072499999999999995, 0.0050000000000000001, 1, ""},
        {"voxel_m", "Voxel size", ParamType::Double, "m", 0.01, 0.001, 0.10000000000000001, "Down-sampling before voting"},
        {"normal_neighbours", "Normal neighbours", ParamType::Int, "", 12, 5, 100, ""},
        {"inlier_band_m", "Inlier band", ParamType::Double, "m", 0.0060000000000000001, 0.00050000000000000001, 0.050000000000000003, ""},
        {"min_support", "Minimum support", ParamType::Int, "points", 30, 5, 100000, ""},
        {"min_coverage", "Minimum cap coverage", ParamType::Double, "", 0.75, 0, 1, ""},
        {"max_rms_m", "Maximum RMS", ParamType::Double, "m", 0.0060000000000000001, 0.0001, 0.10000000000000001, ""},
        {"max_candidates", "Maximum candidates", ParamType::Int, "", 50, 1, 10000, ""},
    }},
    {"target_qa", {
        {"loo_factor", "Outlier factor", ParamType::Double, "x median", 3, 1, 100, "Flag a leave-one-out residual above this multiple of the median"},
        {"loo_min_m", "Outlier floor", ParamType::Double, "m", 0.0050000000000000001, 0, 1, "Never flag below this"},
        {"loo_max_m", "Outlier ceiling", ParamType::Double, "m", 0.02, 0.0001, 10, "Always flag above this"},
    }},
    {"rig-rotating-platform", {
        {"pot_variance_rad2", "Potentiometer variance", ParamType::Double, "rad^2", 3.9999999999999998e-06, 0, 10, "Q of the platform-angle Kalman filter: error variance of the potentiometer angle"},
        {"imu_variance_rad2", "IMU variance", ParamType::Double, "rad^2", 9.9999999999999995e-07, 0, 10, "R of the platform-angle Kalman filter: error variance of the IMU angle"},
        {"process_variance_rad2", "Process variance", ParamType::Double, "rad^2", 0, 0, 10, "Added to Q for platform motion between rows; 0 is the seed's filter"},
        {"range_min_m", "Minimum range", ParamType::Double, "m", 0, 0, 10000, "Ranges at or below are no return"},
        {"range_max_m", "Maximum range", ParamType::Double, "m", 6, 0, 10000, "Ranges at or above are no return"},
        {"prefer_header_values", "Prefer the log header", ParamType::Bool, "", 1, 0, 1, "Use the variances and range interval stated in the log header when present"},
    }},
};
// clang-format on

ParameterSet current(const std::string& name) {
    for (auto s : {structure::structureParameters(), registration::targetFitParameters(), registration::icpParameters(),
                   registration::adjustParameters(), registration::proposalParameters(), registration::qaParameters(),
                   io::rotatingPlatformParameters()})
        if (s.name() == name) return s;
    return {};
}

double number(const ParamValue& v) {
    if (auto* b = std::get_if<bool>(&v)) return *b ? 1 : 0;
    if (auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
    return std::get<double>(v);
}

TEST(ParamsDeclared, EverySetKeepsItsParametersAsTheyWere) {
    // On purpose: the proposals take the fits' sphere radius (one value for both); the disc and
    // checkerboard fits got their own minimum (their struct default, 60, which the CLI lost), so
    // min_points says it is the sphere's.
    const std::set<std::string> removed = {"sphere_proposals.target_radius_m"};
    const std::set<std::string> added = {"target_fit.disc_min_points", "target_fit.checker_min_points"};
    const std::set<std::string> helpChanged = {"target_fit.min_points"};
    for (const Set& before : kBefore) {
        const ParameterSet now = current(before.name);
        ASSERT_EQ(now.name(), before.name);
        std::set<std::string> seen;
        for (const Row& r : before.rows) {
            const std::string id = std::string(before.name) + "." + r.name;
            const ParamSpec* s = now.find(r.name);
            if (removed.count(id)) {
                EXPECT_EQ(s, nullptr) << id;
                continue;
            }
            ASSERT_NE(s, nullptr) << id;
            seen.insert(r.name);
            EXPECT_EQ(s->label, r.label) << id;
            EXPECT_EQ(s->type, r.type) << id;
            EXPECT_EQ(s->unit, r.unit) << id;
            EXPECT_EQ(number(s->defaultValue), r.def) << id;
            EXPECT_EQ(s->min, r.min) << id;
            EXPECT_EQ(s->max, r.max) << id;
            if (!helpChanged.count(id)) EXPECT_EQ(s->help, r.help) << id;
        }
        for (const ParamSpec& s : now.specs())
            if (!seen.count(s.name)) EXPECT_TRUE(added.count(std::string(before.name) + "." + s.name)) << before.name << "." << s.name;
    }
    const ParameterSet fit = registration::targetFitParameters();
    EXPECT_EQ(fit.getInt("disc_min_points"), 60);
    EXPECT_EQ(fit.getInt("checker_min_points"), 60);
}

TEST(ParamsDeclared, EveryOptionsStructKeepsItsDefaults) {
    const structure::StructureParams st;
    const registration::SphereFitOptions sp;
    const registration::DiscFitOptions di;
    const registration::CheckerFitOptions ch;
    const registration::IcpOptions ic;
    const registration::AdjustOptions ad;
    const registration::ProposalOptions pr;
    const registration::QaOptions qa;
    const io::RotatingPlatformParams rp;
    EXPECT_EQ(st.voxelSizeM, 0.02);
    EXPECT_EQ(st.outlierNeighbours, 8);
    EXPECT_EQ(st.outlierSigma, 3);
    EXPECT_EQ(st.outlierRelative, 2);
    EXPECT_EQ(st.planeBandM, 0.029999999999999999);
    EXPECT_EQ(st.histogramBinM, 0.01);
    EXPECT_EQ(st.topViewCellM, 0.02);
    EXPECT_EQ(st.wallBandBelowCeilingM, 0.17999999999999999);
    EXPECT_EQ(st.minWallLengthM, 0.40000000000000002);
    EXPECT_EQ(st.wallAssignM, 0.059999999999999998);
    EXPECT_EQ(st.wallFitM, 0.014999999999999999);
    EXPECT_EQ(st.labelCellM, 0.02);
    EXPECT_EQ(st.labelOnPlaneM, 0.029999999999999999);
    EXPECT_EQ(st.minOpeningSizeM, 0.29999999999999999);
    EXPECT_EQ(st.doorFloorGapM, 0.10000000000000001);
    EXPECT_EQ(st.holeMaxDepthM, 4);
    EXPECT_EQ(st.detectMoldings, true);
    EXPECT_EQ(st.moldingMinDepthM, 0.0060000000000000001);
    EXPECT_EQ(st.moldingMaxDepthM, 0.025000000000000001);
    EXPECT_EQ(st.moldingMaxProfileM, 0.25);
    EXPECT_EQ(st.columnMinSizeM, 0.10000000000000001);
    EXPECT_EQ(st.columnMaxSizeM, 1.2);
    EXPECT_EQ(st.tagToleranceM, 0.059999999999999998);
    EXPECT_EQ(st.threads, 2);
    EXPECT_EQ(sp.radiusM, 0.072499999999999995);
    EXPECT_EQ(sp.neighbourhoodFactor, 2);
    EXPECT_EQ(sp.minPoints, 25);
    EXPECT_EQ(sp.maxRmsM, 0.0060000000000000001);
    EXPECT_EQ(sp.tukeyM, 0.01);
    EXPECT_EQ(sp.maxIterations, 30);
    EXPECT_EQ(di.discRadiusM, 0.059999999999999998);
    EXPECT_EQ(di.neighbourhoodM, 0.14999999999999999);
    EXPECT_EQ(di.minPoints, 60);
    EXPECT_EQ(di.maxPlaneRmsM, 0.0060000000000000001);
    EXPECT_EQ(di.radiusToleranceM, 0.014999999999999999);
    EXPECT_EQ(ch.neighbourhoodM, 0.12);
    EXPECT_EQ(ch.minPoints, 60);
    EXPECT_EQ(ch.maxPlaneRmsM, 0.0060000000000000001);
    EXPECT_EQ(ch.maxEdgeRmsM, 0.0060000000000000001);
    EXPECT_EQ(ch.minAgreement, 0.80000000000000004);
    EXPECT_EQ(ch.searchM, 0.050000000000000003);
    EXPECT_EQ(ic.voxelM, 0.02);
    EXPECT_EQ(ic.normalNeighbours, 12);
    EXPECT_EQ(ic.maxCorrespondenceM, 0.050000000000000003);
    EXPECT_EQ(ic.tukeyM, 0.02);
    EXPECT_EQ(ic.maxIterations, 30);
    EXPECT_EQ(ic.convergenceM, 1.0000000000000001e-05);
    EXPECT_EQ(ic.convergenceRad, 9.9999999999999995e-07);
    EXPECT_EQ(ic.sourceSampleM, 0);
    EXPECT_EQ(ad.huberM, 0.01);
    EXPECT_EQ(ad.maxIterations, 100);
    EXPECT_EQ(ad.pickSigmaM, 0.002);
    EXPECT_EQ(pr.radiusM, 0.072499999999999995);
    EXPECT_EQ(pr.voxelM, 0.01);
    EXPECT_EQ(pr.normalNeighbours, 12);
    EXPECT_EQ(pr.inlierBandM, 0.0060000000000000001);
    EXPECT_EQ(pr.minSupport, 30);
    EXPECT_EQ(pr.minCoverage, 0.75);
    EXPECT_EQ(pr.maxInsideFraction, 0.050000000000000003);
    EXPECT_EQ(pr.maxRmsM, 0.0060000000000000001);
    EXPECT_EQ(pr.maxCandidates, 50);
    EXPECT_EQ(qa.factor, 3);
    EXPECT_EQ(qa.minFlagM, 0.0050000000000000001);
    EXPECT_EQ(qa.maxFlagM, 0.02);
    EXPECT_EQ(rp.potVarianceRad2, 3.9999999999999998e-06);
    EXPECT_EQ(rp.imuVarianceRad2, 9.9999999999999995e-07);
    EXPECT_EQ(rp.processVarianceRad2, 0);
    EXPECT_EQ(rp.rangeMinM, 0);
    EXPECT_EQ(rp.rangeMaxM, 6);
    EXPECT_EQ(rp.preferHeaderValues, true);
    EXPECT_EQ(ic.warnSigmaFactor, 3); // was RegistrationOptions::icpWarnSigmaFactor
}

} // namespace
} // namespace scantag
