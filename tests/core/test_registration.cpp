#include "core/registration/PickRegistration.h"
#include "core/registration/RigidSolve.h"

#include <gtest/gtest.h>

#include <random>

using namespace scantag;
using namespace scantag::registration;

namespace {
Eigen::Isometry3d pose(double yawRad, double tiltRad, Eigen::Vector3d t) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.rotate(Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tiltRad, Eigen::Vector3d::UnitX()));
    p.translation() = t;
    return p;
}
const std::vector<Eigen::Vector3d> kTargets = {{1, 0, 0.2}, {0, 3, 1.5}, {-2, 1, 0.8}, {2.5, 2.5, 2.1}, {-1, -2, 0.1}};
} // namespace

TEST(RigidSolve, RecoversKnownPoseExactly) {
    const auto truth = pose(2.1, 0.05, {3, -1, 0.4});
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& t : kTargets) { from.push_back(truth.inverse() * t); to.push_back(t); }
    auto fit = solveRigid(from, to, "t");
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_TRUE(fit->toFromFrom.isApprox(truth, 1e-9));
    EXPECT_LT(fit->rmsM, 1e-9);
    EXPECT_NEAR(fit->toFromFrom.linear().determinant(), 1.0, 1e-12);
}

TEST(RigidSolve, RefusesDegenerateInput) {
    std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
    auto r = solveRigid(two, two, "scan B");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Degenerate);
    EXPECT_NE(r.error().message.find("scan B"), std::string::npos);

    std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0.001}, {2, 0.001, 0}, {3, 0, 0}};
    r = solveRigid(line, line, "t");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("collinear"), std::string::npos);

    std::vector<Eigen::Vector3d> dup = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    r = solveRigid(dup, dup, "t");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("same place"), std::string::npos);
}

TEST(RigidSolve, MirroredPointsNeverGiveAReflection) {
    std::vector<Eigen::Vector3d> from = kTargets, to;
    for (auto p : kTargets) to.push_back({-p.x(), p.y(), p.z()});
    auto fit = solveRigid(from, to, "t");
    ASSERT_TRUE(fit.ok());
    EXPECT_NEAR(fit->toFromFrom.linear().determinant(), 1.0, 1e-9);
    EXPECT_GT(fit->rmsM, 0.1); // a mirror cannot be fitted by a rotation
}

TEST(PickRegistration, ChainsScansAndReportsNoisyResiduals) {
    // scan 2 shares only 3 targets with scan 1 and 2 with scan 0: it must register through scan 1's targets.
    const std::vector<Eigen::Isometry3d> truth = {Eigen::Isometry3d::Identity(), pose(1.0, 0, {4, 1, 0}),
                                                  pose(-2.0, 0, {-3, 2, 0.1})};
    const std::vector<std::vector<int>> seen = {{0, 1, 2, 3}, {0, 1, 2, 3, 4}, {2, 3, 4}};
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.002);
    std::vector<Pick> picks;
    for (std::size_t s = 0; s < 3; ++s)
        for (int t : seen[s]) {
            Eigen::Vector3d p = truth[s].inverse() * kTargets[std::size_t(t)];
            p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
            picks.push_back({"T" + std::to_string(t + 1), "s" + std::to_string(s), p});
        }
    auto res = registerFromPicks({"s0", "s1", "s2"}, picks);
    ASSERT_TRUE(res.ok()) << res.error().message;
    for (std::size_t s = 0; s < 3; ++s) {
        ASSERT_TRUE(res->worldFromScan[s].has_value()) << s;
        EXPECT_LT((res->worldFromScan[s]->translation() - truth[s].translation()).norm(), 0.02) << s;
    }
    EXPECT_GT(res->rmsM, 0.0005);
    EXPECT_LT(res->rmsM, 0.01);
    ASSERT_EQ(res->targets.size(), 5u);
    EXPECT_EQ(res->targets[0].id, "T1");
    EXPECT_EQ(res->targets[0].observations, 2);
}

TEST(PickRegistration, ScanWithTooFewTargetsStaysUnregisteredWithReason) {
    std::vector<Pick> picks;
    for (int t = 0; t < 4; ++t) picks.push_back({"T" + std::to_string(t), "a", kTargets[std::size_t(t)]});
    picks.push_back({"T0", "b", kTargets[0]});
    picks.push_back({"T1", "b", kTargets[1]});
    auto res = registerFromPicks({"a", "b"}, picks);
    ASSERT_TRUE(res.ok());
    EXPECT_FALSE(res->worldFromScan[1].has_value());
    ASSERT_EQ(res->unregisteredReasons.size(), 1u);
    EXPECT_NE(res->unregisteredReasons[0].find("'b'"), std::string::npos);
}

TEST(Picks, CsvParsingReportsLineNumbers) {
    auto ok = parsePicksCsv("target,scan,x_m,y_m,z_m\r\nT1,scan_00,1.5,-2,0.25\n", "p.csv");
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    ASSERT_EQ(ok->size(), 1u);
    EXPECT_DOUBLE_EQ((*ok)[0].local.y(), -2.0);
    auto bad = parsePicksCsv("target,scan,x_m,y_m,z_m\nT1,scan_00,1.5,abc,0\n", "p.csv");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("p.csv: line 2"), std::string::npos);
    EXPECT_FALSE(parsePicksCsv("a,b\n", "p.csv").ok());
    EXPECT_FALSE(parsePicksCsv("", "p.csv").ok());
    EXPECT_FALSE(parsePicksCsv("target,scan,x_m,y_m,z_m\nT1,s,1,2,3\nT1,s,1,2,3\n", "p.csv").ok());
}

TEST(Picks, AcceptsTheOperatorAndGridCellForms) {
    auto p = parsePicksCsv("scan,target,x,y,z\n0,T1,1.5,-2,0.25\nscan_01,T2,1,2,3\n", "ops.csv");
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->size(), 2u);
    EXPECT_EQ((*p)[0].scan, "0");
    EXPECT_EQ((*p)[0].target, "T1");
    EXPECT_EQ((*p)[0].local, Eigen::Vector3d(1.5, -2, 0.25));
    EXPECT_FALSE((*p)[0].isCell());
    auto c = parsePicksCsv("scan,target,row,col\n1,T3,412,1033\n", "cells.csv");
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_TRUE((*c)[0].isCell());
    EXPECT_EQ((*c)[0].row, 412);
    EXPECT_EQ((*c)[0].col, 1033);
    auto bad = parsePicksCsv("scan,target,row,col\n1,T3,-4,10\n", "cells.csv");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("cells.csv: line 2"), std::string::npos) << bad.error().message;
    bad = parsePicksCsv("scan,target,row,col\n1,T3,4.5,10\n", "cells.csv");
    EXPECT_FALSE(bad.ok());
    bad = parsePicksCsv("scan,target,row\n", "x.csv");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("scan,target,row,col"), std::string::npos);
}
