// The drifts issue 16 found between a parameter's copies, each checked where it showed: a struct
// default against what its parameter set gives, and the sphere radius written in many places.
#include "core/io/RigLogIO.h"
#include "core/registration/Icp.h"
#include "core/registration/NetworkAdjustment.h"
#include "core/registration/SphereProposals.h"
#include "core/registration/TargetFit.h"
#include "core/registration/TargetQa.h"
#include "core/sim/SceneSpec.h"
#include "core/structure/StructureParams.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace scantag {
namespace {

namespace fs = std::filesystem;
using namespace registration;

// The GUI builds options structs as they are (`DiscFitOptions o;`), the CLI from the default
// parameter set: both must judge the same target the same way.
TEST(ParamsDrift, TheFitsFromTheDefaultSetEqualTheirStructDefaults) {
    const ParameterSet set = targetFitParameters();
    const SphereFitOptions sphere = sphereFitOptionsFrom(set), sphereStruct;
    EXPECT_EQ(sphere.radiusM, sphereStruct.radiusM);
    EXPECT_EQ(sphere.neighbourhoodFactor, sphereStruct.neighbourhoodFactor);
    EXPECT_EQ(sphere.minPoints, sphereStruct.minPoints);
    EXPECT_EQ(sphere.maxRmsM, sphereStruct.maxRmsM);
    EXPECT_EQ(sphere.tukeyM, sphereStruct.tukeyM);
    EXPECT_EQ(sphere.maxIterations, sphereStruct.maxIterations);
    const DiscFitOptions disc = discFitOptionsFrom(set), discStruct;
    EXPECT_EQ(disc.discRadiusM, discStruct.discRadiusM);
    EXPECT_EQ(disc.neighbourhoodM, discStruct.neighbourhoodM);
    EXPECT_EQ(disc.minPoints, discStruct.minPoints) << "the CLI and the GUI judge the same disc differently";
    EXPECT_EQ(disc.maxPlaneRmsM, discStruct.maxPlaneRmsM);
    EXPECT_EQ(disc.radiusToleranceM, discStruct.radiusToleranceM);
    const CheckerFitOptions checker = checkerFitOptionsFrom(set), checkerStruct;
    EXPECT_EQ(checker.neighbourhoodM, checkerStruct.neighbourhoodM);
    EXPECT_EQ(checker.minPoints, checkerStruct.minPoints);
    EXPECT_EQ(checker.maxPlaneRmsM, checkerStruct.maxPlaneRmsM);
    EXPECT_EQ(checker.maxEdgeRmsM, checkerStruct.maxEdgeRmsM);
    EXPECT_EQ(checker.minAgreement, checkerStruct.minAgreement);
    EXPECT_EQ(checker.searchM, checkerStruct.searchM);
}

TEST(ParamsDrift, TheOtherSetsFromTheirDefaultsEqualTheirStructDefaults) {
    const IcpOptions icp = icpOptionsFrom(icpParameters()), icpStruct;
    EXPECT_EQ(icp.voxelM, icpStruct.voxelM);
    EXPECT_EQ(icp.normalNeighbours, icpStruct.normalNeighbours);
    EXPECT_EQ(icp.maxCorrespondenceM, icpStruct.maxCorrespondenceM);
    EXPECT_EQ(icp.tukeyM, icpStruct.tukeyM);
    EXPECT_EQ(icp.maxIterations, icpStruct.maxIterations);
    const AdjustOptions adjust = adjustOptionsFrom(adjustParameters()), adjustStruct;
    EXPECT_EQ(adjust.huberM, adjustStruct.huberM);
    EXPECT_EQ(adjust.maxIterations, adjustStruct.maxIterations);
    EXPECT_EQ(adjust.pickSigmaM, adjustStruct.pickSigmaM);
    const QaOptions qa = qaOptionsFrom(qaParameters()), qaStruct;
    EXPECT_EQ(qa.factor, qaStruct.factor);
    EXPECT_EQ(qa.minFlagM, qaStruct.minFlagM);
    EXPECT_EQ(qa.maxFlagM, qaStruct.maxFlagM);
    const auto rig = io::rotatingPlatformParamsFrom(io::rotatingPlatformParameters());
    ASSERT_TRUE(rig.ok());
    const io::RotatingPlatformParams rigStruct;
    EXPECT_EQ(rig->potVarianceRad2, rigStruct.potVarianceRad2);
    EXPECT_EQ(rig->imuVarianceRad2, rigStruct.imuVarianceRad2);
    EXPECT_EQ(rig->processVarianceRad2, rigStruct.processVarianceRad2);
    EXPECT_EQ(rig->rangeMinM, rigStruct.rangeMinM);
    EXPECT_EQ(rig->rangeMaxM, rigStruct.rangeMaxM);
    EXPECT_EQ(rig->preferHeaderValues, rigStruct.preferHeaderValues);
    const structure::StructureParams st = structure::StructureParams::from(structure::structureParameters()), stStruct;
    EXPECT_EQ(st.voxelSizeM, stStruct.voxelSizeM);
    EXPECT_EQ(st.outlierNeighbours, stStruct.outlierNeighbours);
    EXPECT_EQ(st.holeMaxDepthM, stStruct.holeMaxDepthM);
    EXPECT_EQ(st.detectMoldings, stStruct.detectMoldings);
    EXPECT_EQ(st.threads, stStruct.threads);
}

// The sphere target radius (72.5 mm, the 145 mm spheres) is one declaration in the code the
// product is built from: the fit, the proposals, the simulator, the CLI's help and the GUI all take
// it from there. The tests are left out: they state the truth of their own scenes.
TEST(ParamsDrift, TheSphereTargetRadiusIsWrittenOnce) {
    const fs::path root = SCANTAG_SOURCE_DIR;
    std::vector<std::string> places;
    for (const char* dir : {"core", "app", "widgets", "plugins"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
            const auto ext = e.path().extension();
            if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
            std::ifstream in(e.path());
            std::string line;
            for (int n = 1; std::getline(in, line); ++n)
                if (line.find("0.0725") != std::string::npos || line.find("72.5") != std::string::npos)
                    places.push_back(fs::relative(e.path(), root).string() + ":" + std::to_string(n));
        }
    std::ostringstream all;
    for (const auto& p : places) all << p << '\n';
    EXPECT_EQ(places.size(), 1u) << all.str();
    // And the places that take it agree.
    EXPECT_EQ(SphereFitOptions{}.radiusM, sim::TargetSpec{}.radiusM);
    EXPECT_EQ(ProposalOptions{}.radiusM, sim::TargetSpec{}.radiusM);
    EXPECT_EQ(targetFitParameters().getDouble("target_radius_m"), sim::TargetSpec{}.radiusM);
}

} // namespace
} // namespace scantag
