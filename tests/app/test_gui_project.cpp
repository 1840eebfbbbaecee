// The pieces around opening: model.json reading, the sample-project lookup and the command line.
#include "GuiTestFiles.h"

#include "app/gui/SampleProject.h"
#include "app/gui/StartupOptions.h"
#include "widgets/shell/ProjectManifest.h"

#include <gtest/gtest.h>

using scantag::ErrorCode;
using scantag::testing::scratchDir;
using scantag::testing::writeText;
using scantag::widgets::readProjectManifest;

TEST(GuiProjectManifest, ResolvesRelativeFilesAndReadsPoses) {
    const QString dir = scratchDir("manifest");
    writeText(dir + "/model.json", R"({"schema":"scantag.model/1","walls":[],"scans":[
        {"name":"s0","file":"scan_00.ply","points":10,"world_from_scan":[0,-1,0,1, 1,0,0,2, 0,0,1,3, 0,0,0,1]},
        {"file":"/abs/elsewhere/scan_01.ply"}]})");
    auto m = readProjectManifest(dir.toStdString()); // the folder, not the file
    ASSERT_TRUE(m.ok()) << m.error().describe();
    ASSERT_EQ(m->scans.size(), 2u);
    EXPECT_TRUE(m->problems.empty());
    EXPECT_EQ(m->scans[0].file, std::filesystem::path(dir.toStdString()) / "scan_00.ply");
    EXPECT_EQ(m->scans[0].points, 10u);
    ASSERT_TRUE(m->scans[0].worldFromScan);
    EXPECT_TRUE(m->scans[0].worldFromScan->translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_TRUE((*m->scans[0].worldFromScan * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, 3, 3)));
    EXPECT_EQ(m->scans[1].name, "scan_01"); // defaults to the stem
    EXPECT_EQ(m->scans[1].file, std::filesystem::path("/abs/elsewhere/scan_01.ply"));
    EXPECT_FALSE(m->scans[1].worldFromScan);
}

TEST(GuiProjectManifest, BadEntriesAreReportedAndSkipped) {
    const QString dir = scratchDir("manifest-bad");
    writeText(dir + "/model.json", R"({"schema":"scantag.model/1","scans":[
        {"name":"no file"},
        {"file":"a.ply","world_from_scan":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
        {"file":"b.ply","world_from_scan":[1,2,3]},
        {"file":"ok.ply"}]})");
    auto m = readProjectManifest((dir + "/model.json").toStdString());
    ASSERT_TRUE(m.ok()) << m.error().describe();
    ASSERT_EQ(m->scans.size(), 1u);
    EXPECT_EQ(m->scans[0].name, "ok");
    ASSERT_EQ(m->problems.size(), 3u);
    EXPECT_NE(m->problems[0].message.find("scans[0]"), std::string::npos);
    EXPECT_NE(m->problems[1].message.find("not orthonormal"), std::string::npos) << m->problems[1].message;
    EXPECT_NE(m->problems[2].message.find("16 numbers"), std::string::npos);
}

TEST(GuiProjectManifest, UnusableFilesFailWithTheFileNamed) {
    const QString dir = scratchDir("manifest-fail");
    auto missing = readProjectManifest((dir + "/nope.json").toStdString());
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_NE(missing.error().message.find("nope.json"), std::string::npos);

    writeText(dir + "/broken.json", "{\"schema\": \"scantag.model/1\", \"scans\": [");
    auto broken = readProjectManifest((dir + "/broken.json").toStdString());
    ASSERT_FALSE(broken.ok());
    EXPECT_EQ(broken.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(broken.error().message.find("broken.json"), std::string::npos);

    writeText(dir + "/future.json", R"({"schema":"scantag.model/9","scans":[]})");
    auto future = readProjectManifest((dir + "/future.json").toStdString());
    ASSERT_FALSE(future.ok());
    EXPECT_EQ(future.error().code, ErrorCode::UnsupportedFormat);
}

TEST(GuiSampleProject, FirstCandidateWithAModelJsonWins) {
    const QString root = scratchDir("sample-lookup");
    QDir().mkpath(root + "/empty");
    QDir().mkpath(root + "/real");
    writeText(root + "/real/model.json", "{}");
    EXPECT_EQ(scantag::app::findSampleProject({root + "/absent", root + "/empty", root + "/real"}), root + "/real");
    EXPECT_TRUE(scantag::app::findSampleProject({root + "/empty"}).isEmpty());
    // The build tree's sample folder and the installed share folder are both on the list.
    const QStringList candidates = scantag::app::sampleProjectCandidates();
    EXPECT_TRUE(candidates.filter("/sample").size() >= 2) << candidates.join(", ").toStdString();
    EXPECT_FALSE(candidates.filter("share/scantag/sample").isEmpty());
}

TEST(GuiStartupOptions, ParsesInputsScreenshotAndSettle) {
    auto o = scantag::app::parseStartupOptions({"scantag", "a.ply", "--screenshot", "/tmp/x.png", "--settle-ms", "900", "proj"});
    EXPECT_TRUE(o.error.isEmpty()) << o.error.toStdString();
    EXPECT_EQ(o.inputs, (QStringList{"a.ply", "proj"}));
    EXPECT_EQ(o.screenshotPath, "/tmp/x.png");
    EXPECT_EQ(o.settleMs, 900);
    auto bad = scantag::app::parseStartupOptions({"scantag", "--settle-ms", "soon"});
    EXPECT_NE(bad.error.indexOf("settle-ms"), -1);
    auto unknown = scantag::app::parseStartupOptions({"scantag", "--frobnicate"});
    EXPECT_NE(unknown.error.indexOf("frobnicate"), -1);
}
