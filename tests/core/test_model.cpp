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
    ASSERT_TRUE(back->scans[1].worldFromScan.has_value());
    EXPECT_TRUE(back->scans[1].worldFromScan->isApprox(p, 1e-12));
    EXPECT_TRUE(back->problems.empty());
    ASSERT_TRUE(back->registration.has_value());
    EXPECT_TRUE(back->registration->targets[1].rejected);
}

TEST(ModelJson, WithoutRegistrationHasNoRegistrationKey) {
    model::Model m;
    m.scans.push_back({"a", "a.ply", 1, Eigen::Isometry3d::Identity()});
    EXPECT_EQ(model::toJson(m).find("registration"), std::string::npos);
}

TEST(ModelJson, UnusableDocumentsFailWithTheFileName) {
    for (const char* text : {"", "[]", "{\"schema\":\"scantag.model/1\"}", "{\"schema\": \"scantag.model/1\", \"scans\": ["}) {
        auto r = model::fromJson(text, "bad.json");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
        EXPECT_NE(r.error().message.find("bad.json"), std::string::npos) << r.error().message;
    }
    auto future = model::fromJson(R"({"schema":"scantag.model/9","scans":[]})", "future.json");
    ASSERT_FALSE(future.ok());
    EXPECT_EQ(future.error().code, ErrorCode::UnsupportedFormat);
    auto missing = model::readModelFile(std::filesystem::path(SCANTAG_TEST_TMP) / "does-not-exist.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_NE(missing.error().message.find("does-not-exist.json"), std::string::npos);
}

// Found by fuzz_model_json: a number beyond double's range made the JSON parser throw
// out_of_range, which nothing caught, so opening such a model.json ended the program.
TEST(ModelJson, ANumberBeyondDoublesRangeIsAnErrorNotACrash) {
    auto r = model::fromJson(R"({"schema":"scantag.model/1","scans":[],"registration":{"rms_m":1e400}})", "huge.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find("huge.json"), std::string::npos) << r.error().message;
}

TEST(ModelJson, BadScanEntriesAreReportedAndSkipped) {
    auto m = model::fromJson(R"({"schema":"scantag.model/1","scans":[
        {"name":"no file"},
        {"file":"a.ply","world_from_scan":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
        {"file":"b.ply","world_from_scan":[1,2,3]},
        {"file":"c.ply","points":-4},
        {"file":"ok.ply"}]})", "m.json");
    ASSERT_TRUE(m.ok()) << m.error().describe();
    ASSERT_EQ(m->scans.size(), 1u);
    EXPECT_EQ(m->scans[0].name, "ok"); // defaults to the stem
    EXPECT_FALSE(m->scans[0].worldFromScan.has_value());
    EXPECT_FALSE(m->scans[0].points.has_value());
    ASSERT_EQ(m->problems.size(), 4u);
    EXPECT_NE(m->problems[0].message.find("m.json: scans[0]"), std::string::npos);
    EXPECT_NE(m->problems[1].message.find("not orthonormal"), std::string::npos) << m->problems[1].message;
    EXPECT_NE(m->problems[2].message.find("16 numbers"), std::string::npos);
    EXPECT_NE(m->problems[3].message.find("not a count"), std::string::npos);
}

TEST(ModelJson, ReadsFromAFolderAndResolvesRelativeScanFiles) {
    const auto dir = std::filesystem::path(SCANTAG_TEST_TMP) / "model_folder";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "model.json") << R"({"schema":"scantag.model/1","walls":[],"scans":[
        {"name":"s0","file":"scan_00.ply","points":10,"world_from_scan":[0,-1,0,1, 1,0,0,2, 0,0,1,3, 0,0,0,1]},
        {"file":"/abs/elsewhere/scan_01.ply"}]})";
    auto m = model::readModelFile(dir);
    ASSERT_TRUE(m.ok()) << m.error().describe();
    ASSERT_EQ(m->scans.size(), 2u);
    const auto modelFile = model::modelFileFor(dir);
    EXPECT_EQ(modelFile, dir / "model.json");
    EXPECT_EQ(model::resolveScanFile(modelFile, m->scans[0]), dir / "scan_00.ply");
    EXPECT_EQ(model::resolveScanFile(modelFile, m->scans[1]), std::filesystem::path("/abs/elsewhere/scan_01.ply"));
    ASSERT_TRUE(m->scans[0].worldFromScan.has_value());
    EXPECT_TRUE((*m->scans[0].worldFromScan * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, 3, 3)));
}

TEST(ModelJson, WriteIsAtomicAndReadable) {
    const auto file = std::filesystem::path(SCANTAG_TEST_TMP) / "model_roundtrip.json";
    model::Model m;
    m.scans.push_back({"a", "a.ply", 5, Eigen::Isometry3d::Identity()});
    ASSERT_TRUE(model::writeModelFile(file, m).ok());
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
    auto back = model::readModelFile(file);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->scans[0].points, 5u);
}

TEST(ModelJson, TagsEntryRoundTripsAndResolvesNextToModelJson) {
    model::Model m;
    m.scans.push_back({"scan_00", "scan_00.ply", 10, Eigen::Isometry3d::Identity()});
    m.tags = model::TagTableRef{"tags.csv", 37};
    const std::string text = model::toJson(m);
    EXPECT_NE(text.find("\"tags\""), std::string::npos);
    auto back = model::fromJson(text, "m.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_TRUE(back->tags.has_value());
    EXPECT_EQ(back->tags->file, "tags.csv");
    EXPECT_EQ(back->tags->count, 37u);
    EXPECT_TRUE(back->problems.empty());
    EXPECT_EQ(model::resolveModelPath("/p/run/model.json", back->tags->file), std::filesystem::path("/p/run/tags.csv"));
    EXPECT_EQ(model::resolveModelPath("/p/run/model.json", "/abs/t.csv"), std::filesystem::path("/abs/t.csv"));
    // Without a tag table there is no key at all.
    m.tags.reset();
    EXPECT_EQ(model::toJson(m).find("\"tags\""), std::string::npos);
    // count is optional.
    auto noCount = model::fromJson(R"({"schema":"scantag.model/1","scans":[],"tags":{"file":"t.csv"}})", "n.json");
    ASSERT_TRUE(noCount.ok());
    ASSERT_TRUE(noCount->tags.has_value());
    EXPECT_FALSE(noCount->tags->count.has_value());
}

TEST(ModelJson, UnusableTagsEntryIsAProblemNotAFailure) {
    const char* bad[] = {
        R"("tags":[{"epc":"3034"}])",          // the array form an older draft of the format planned
        R"("tags":{"count":3})",               // no file
        R"("tags":{"file":""})",               // empty file
        R"("tags":{"file":"t.csv","count":-2})", // not a count
        R"("tags":"tags.csv")",
    };
    for (const char* entry : bad) {
        const std::string text =
            std::string(R"({"schema":"scantag.model/1","scans":[{"file":"a.ply"}],)") + entry + "}";
        auto m = model::fromJson(text, "run/model.json");
        ASSERT_TRUE(m.ok()) << entry << ": " << m.error().message;
        EXPECT_EQ(m->scans.size(), 1u) << entry;
        EXPECT_FALSE(m->tags.has_value()) << entry;
        ASSERT_EQ(m->problems.size(), 1u) << entry;
        EXPECT_NE(m->problems[0].message.find("run/model.json"), std::string::npos) << m->problems[0].message;
        EXPECT_NE(m->problems[0].message.find("\"tags\""), std::string::npos) << m->problems[0].message;
    }
}
