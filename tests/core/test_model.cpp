#include "core/model/Model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace scantag;

TEST(ModelJson, RoundTripKeepsScansAndRegistration) {
    model::Model m;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    p.translation() = Eigen::Vector3d(1, 2, 3);
    m.scans.push_back({"scan_00", "scan_00.ply", 1234, Eigen::Isometry3d::Identity()});
    m.scans.push_back({"scan_01", "scan_01.ply", 99, p});
    m.registration = model::RegistrationSummary{0.0021, {{"T1", 0.001, false}, {"T2", 0.05, true}}};
    const std::string text = model::toJson(m);
    EXPECT_NE(text.find("\"schema\": \"scantag.model/1\""), std::string::npos);
    EXPECT_EQ(text.find("\"walls\""), std::string::npos); // stages that did not run are absent
    auto back = model::fromJson(text, "m.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->scans.size(), 2u);
    EXPECT_EQ(back->scans[1].points, 99u);
    EXPECT_TRUE(back->scans[1].worldFromScan.isApprox(p, 1e-12));
    ASSERT_TRUE(back->registration.has_value());
    EXPECT_TRUE(back->registration->targets[1].rejected);
}

TEST(ModelJson, WithoutRegistrationHasNoRegistrationKey) {
    model::Model m;
    m.scans.push_back({"a", "a.ply", 1, Eigen::Isometry3d::Identity()});
    EXPECT_EQ(model::toJson(m).find("registration"), std::string::npos);
}

TEST(ModelJson, RejectsBadInputWithTheFileName) {
    for (const char* text : {"", "[]", "{\"schema\":\"scantag.model/1\"}", "{\"schema\":\"other/9\",\"scans\":[]}",
                             R"({"schema":"scantag.model/1","scans":[{"file":"a","world_from_scan":[1,2]}]})",
                             R"({"schema":"scantag.model/1","scans":[{"file":"a","world_from_scan":[2,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]})"}) {
        auto r = model::fromJson(text, "bad.json");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_NE(r.error().message.find("bad.json"), std::string::npos) << r.error().message;
    }
    auto missing = model::readModelFile(std::filesystem::path(SCANTAG_TEST_TMP) / "does-not-exist.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
}

TEST(ModelJson, WriteIsAtomicAndReadable) {
    const auto file = std::filesystem::path(SCANTAG_TEST_TMP) / "model_roundtrip.json";
    model::Model m;
    m.scans.push_back({"a", "a.ply", 5, Eigen::Isometry3d::Identity()});
    ASSERT_TRUE(model::writeModelFile(file, m).ok());
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
    auto back = model::readModelFile(file);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->scans[0].points, 5u);
}
