// The pieces around opening: the sample-project lookup and the command line (model.json reading is
// tested in core).
#include "GuiTestFiles.h"

#include "app/gui/SampleProject.h"
#include "app/gui/StartupOptions.h"

#include <gtest/gtest.h>

using scantag::testing::scratchDir;
using scantag::testing::writeText;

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
