// The plugin host: static built-ins load, shared plugins are checked on their metadata before they
// are instantiated, and everything reads (or writes) through the one registry of its kind.
#include "plugins/sdk/PluginHost.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

using namespace scantag;
namespace fs = std::filesystem;

namespace {
bool refusedFor(const plugins::PluginScan& scan, const std::string& file, const std::string& reason) {
    return std::any_of(scan.refused.begin(), scan.refused.end(), [&](const std::string& r) {
        return r.find(file) != std::string::npos && r.find(reason) != std::string::npos;
    });
}
} // namespace

TEST(PluginHost, StaticBuiltinsLoadWithTheirMetadata) {
    io::ImporterRegistry reg;
    auto scan = plugins::loadImporterPlugins(reg, {});
    EXPECT_TRUE(scan.refused.empty()) << scan.refused.front();
    ASSERT_NE(reg.find("ply"), nullptr);
    ASSERT_NE(reg.find("ptx"), nullptr);
    auto ply = std::find_if(scan.loaded.begin(), scan.loaded.end(), [](const auto& r) { return r.id == "ply"; });
    ASSERT_NE(ply, scan.loaded.end());
    EXPECT_EQ(ply->extensions, std::vector<std::string>{"ply"});
    EXPECT_EQ(ply->origin.rfind("static plugin", 0), 0u);
    auto r = reg.readFile(fs::path(SCANTAG_SHARED_DATA) / "ptx/pdal/1.2-with-color.ptx");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->format, "ptx");
}

TEST(PluginHost, SharedPluginsAreCheckedBeforeTheyAreInstantiated) {
    io::ImporterRegistry reg;
    auto scan = plugins::loadImporterPlugins(reg, {fs::path(SCANTAG_TEST_PLUGIN_DIR)});
    // The good one is in; its format reads through the registry like any other.
    ASSERT_NE(reg.find("toy"), nullptr);
    const fs::path file = fs::path(SCANTAG_TEST_TMP) / "three.toy";
    std::ofstream(file) << "TOY\n1 2 3\n4 5 6\n7 8 9";
    auto r = reg.readFile(file);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->scans.at(0).cloud.size(), 3u);
    // Bad metadata: refused with the reason (and never constructed: its constructor aborts).
    EXPECT_TRUE(refusedFor(scan, "toy_bad_metadata", "no \"extensions\"")) << ::testing::PrintToString(scan.refused);
    EXPECT_TRUE(refusedFor(scan, "toy_wrong_id", "differs from the metadata id")) << ::testing::PrintToString(scan.refused);
    EXPECT_EQ(reg.find("toy-other"), nullptr);
    EXPECT_TRUE(refusedFor(scan, "not_a_plugin", "no plugin metadata")) << ::testing::PrintToString(scan.refused);
}

TEST(PluginHost, DuplicateIdsAreRefused) {
    io::ImporterRegistry reg;
    auto first = plugins::loadImporterPlugins(reg, {});
    auto second = plugins::loadImporterPlugins(reg, {}); // the same static plugins again
    EXPECT_TRUE(second.loaded.empty());
    EXPECT_FALSE(second.refused.empty());
    EXPECT_NE(second.refused.front().find("second importer with id"), std::string::npos);
}

TEST(PluginHost, RigLogsAreChosenByTheirFirstLineNotTheirCsvExtension) {
    io::ImporterRegistry reg;
    (void)plugins::loadImporterPlugins(reg, {});
    const fs::path samples = fs::path(SCANTAG_SOURCE_DIR) / "docs/formats/samples";
    auto rot = reg.readFile(samples / "rig_rotating_sample.csv");
    ASSERT_TRUE(rot.ok()) << rot.error().describe();
    EXPECT_EQ(rot->format, "rig-rotating-platform");
    EXPECT_GT(rot->scans.at(0).cloud.size(), 0u);
    auto trolley = reg.readFile(samples / "rig_trolley_sample.csv");
    ASSERT_TRUE(trolley.ok()) << trolley.error().describe();
    EXPECT_EQ(trolley->format, "rig-trolley");
    // A plain CSV of something else is not claimed by the rig importers.
    const fs::path other = fs::path(SCANTAG_TEST_TMP) / "not_a_rig.csv";
    std::ofstream(other) << "a,b,c\n1,2,3\n";
    const io::Importer* chosen = nullptr;
    {
        std::string head = "a,b,c\n1,2,3\n";
        chosen = reg.choose(other, head);
    }
    EXPECT_TRUE(chosen == nullptr || chosen->info().id.rfind("rig-", 0) != 0);
}

TEST(PluginHost, TagReadImportersAreStaticPluginsOfTheirOwnKind) {
    rfid::TagReadImporterRegistry reg;
    // The shared folder holds scan-importer test plugins: the tag-read loader must leave them alone.
    auto scan = plugins::loadTagReadImporterPlugins(reg, {fs::path(SCANTAG_TEST_PLUGIN_DIR)});
    for (const auto& r : scan.refused) EXPECT_EQ(r.find("libtoy_good"), std::string::npos) << r;
    std::vector<std::string> ids;
    for (const auto& rec : scan.loaded) ids.push_back(rec.id);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::string>{"rfid-llrp", "rfid-reader-csv", "rfid-user-memory-log"}));
    EXPECT_EQ(reg.importers().size(), 3u);
    // None of them leaks into the scan registry, and none of the scan importers into this one.
    io::ImporterRegistry scans;
    (void)plugins::loadImporterPlugins(scans, {});
    EXPECT_EQ(scans.find("rfid-llrp"), nullptr);
    EXPECT_EQ(reg.find("ply"), nullptr);

    const rfid::TagReadImporter* used = nullptr;
    auto log = plugins::applicationTagReadImporters().readFile(
        fs::path(SCANTAG_SHARED_DATA) / "rfid/llrp-captures/ro_access_report_stream_45msgs.bin", {}, &used);
    ASSERT_TRUE(log.ok()) << log.error().describe();
    ASSERT_NE(used, nullptr);
    EXPECT_EQ(used->info().id, "rfid-llrp");
    EXPECT_EQ(log->reads.size(), 45u);
}

TEST(PluginHost, ExportersAreStaticPluginsOfTheirOwnKind) {
    exports::ExporterRegistry reg;
    // The shared folder holds scan-importer test plugins: the exporter loader must leave them alone.
    auto scan = plugins::loadExporterPlugins(reg, {fs::path(SCANTAG_TEST_PLUGIN_DIR)});
    for (const auto& r : scan.refused) EXPECT_EQ(r.find("libtoy_good"), std::string::npos) << r;
    std::vector<std::string> ids;
    for (const auto& rec : scan.loaded) ids.push_back(rec.id);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::string>{"model-json", "ply", "points-xyz", "registration-poses",
                                             "registration-report", "tag-csv"}));
    // The report writes a folder: an exporter's metadata may list no extensions.
    ASSERT_NE(reg.find("registration-report"), nullptr);
    EXPECT_TRUE(reg.find("registration-report")->info().extensions.empty());
    EXPECT_EQ(reg.forFile("cloud.xyz"), reg.find("points-xyz"));
    // An importer and an exporter share the id "ply" without meeting: separate kinds, separate registries.
    EXPECT_NE(plugins::applicationImporters().find("ply"), nullptr);
    EXPECT_EQ(plugins::applicationImporters().find("points-xyz"), nullptr);
}

TEST(PluginHost, XyzExporterRoundTripsThroughTheAsciiImporter) {
    std::vector<Scan> scans(1);
    scans[0].name = "room";
    for (int i = 0; i < 1000; ++i) {
        scans[0].cloud.positions.emplace_back(0.001f * float(i), -2.5f + 0.01f * float(i % 17), 1.25f);
        scans[0].cloud.intensity.push_back(float(i % 100) / 100.0f);
    }
    const fs::path file = fs::path(SCANTAG_TEST_TMP) / "exported_room.xyz";
    auto st = plugins::applicationExporters().write("points-xyz", {.scans = &scans}, file);
    ASSERT_TRUE(st.ok()) << st.error().describe();
    EXPECT_FALSE(fs::exists(file.string() + ".partial"));

    auto back = plugins::applicationImporters().readFile(file);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(back->format, "xyz");
    ASSERT_EQ(back->scans.size(), 1u);
    const Cloud& c = back->scans[0].cloud;
    ASSERT_EQ(c.size(), scans[0].cloud.size());
    ASSERT_TRUE(c.hasIntensity());
    for (std::size_t i = 0; i < c.size(); ++i) {
        ASSERT_LT((c.pointD(i) - scans[0].cloud.pointD(i)).norm(), 1e-6) << "point " << i;
        ASSERT_NEAR(c.intensity[i], scans[0].cloud.intensity[i], 1e-6) << "point " << i;
    }

    // Two scans are not one XYZ file: refused, naming the exporter and the file, nothing written.
    scans.push_back(scans[0]);
    const fs::path two = fs::path(SCANTAG_TEST_TMP) / "two_scans.xyz";
    auto refused = plugins::applicationExporters().write("points-xyz", {.scans = &scans}, two);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().message, "XYZ points exporter: two_scans.xyz: nothing to export: needs exactly one scan");
    EXPECT_FALSE(fs::exists(two));
}
