// `scantag-cli tags encode|decode|epc`: output formats, the encode -> decode round trip, and the
// CLI contract (0 ok; 1 with one stderr line naming the problem; 2 usage; never a signal).
#include "RunProcess.h"
#include "../core/RfidRobotSim.h"
#include "core/rfid/TagTableCsv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using scantag::testing::ProcessResult;
using scantag::testing::runProcess;

namespace {

const std::string kCli = std::string(SCANTAG_BIN_DIR) + "/scantag-cli";

ProcessResult tags(std::vector<std::string> args) {
    args.insert(args.begin(), "tags");
    auto r = runProcess(kCli, args);
    EXPECT_FALSE(r.signalled) << "signal " << r.signal;
    return r;
}

// One line on stderr, containing `what`.
void expectFailure(const ProcessResult& r, const std::string& what) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

} // namespace

TEST(CliTags, EncodePrintsTheDocumentedPayload) {
    auto r = tags({"encode", "--element", "wall", "--length-m", "4.2", "--height-m", "2.7", "--openings", "1",
                   "--colour", "#ffffff"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string hex = trimmed(r.out);
    EXPECT_EQ(hex.size(), 46u) << hex;
    EXPECT_EQ(hex, "53540100170100030500001068" "00000a8c" "01ffffff" "d53f");
}

TEST(CliTags, EncodeThenDecodeRoundTrips) {
    auto enc = tags({"encode", "--element", "opening", "--kind", "door", "--width-m", "0.9004", "--height-m", "2.05",
                     "--colour", "#966946", "--position", "1.5", "-0.25", "1.025", "--label", "O1, \"main\" door"});
    ASSERT_EQ(enc.exitCode, 0) << enc.err;
    auto dec = tags({"decode", trimmed(enc.out)});
    ASSERT_EQ(dec.exitCode, 0) << dec.err;
    const auto j = nlohmann::json::parse(dec.out);
    EXPECT_EQ(j.at("element"), "opening");
    EXPECT_EQ(j.at("kind"), "door");
    EXPECT_EQ(j.at("width_m").get<double>(), 0.9); // rounded to mm, as documented
    EXPECT_EQ(j.at("height_m").get<double>(), 2.05);
    EXPECT_EQ(j.at("colour"), "#966946");
    EXPECT_EQ(j.at("x").get<double>(), 1.5);
    EXPECT_EQ(j.at("y").get<double>(), -0.25);
    EXPECT_EQ(j.at("z").get<double>(), 1.025);
    EXPECT_EQ(j.at("label"), "O1, \"main\" door");
    EXPECT_FALSE(j.contains("length_m"));
}

TEST(CliTags, EncodeRejectsInvalidTagsWithOneLine) {
    expectFailure(tags({"encode", "--element", "wall", "--length-m", "4.2"}), "wall needs height_m");
    expectFailure(tags({"encode", "--element", "wall", "--length-m", "4", "--height-m", "2", "--area-m2", "8"}),
                  "area_m2 does not apply to wall");
    expectFailure(tags({"encode", "--element", "opening", "--width-m", "1", "--height-m", "2"}), "opening needs a kind");
    expectFailure(tags({"encode", "--element", "stool"}), "'stool' is not an element");
    expectFailure(tags({"encode", "--element", "wall", "--length-m", "4", "--height-m", "2", "--colour", "white"}),
                  "--colour");
    expectFailure(tags({"encode", "--element", "wall", "--length-m", "0.0001", "--height-m", "2"}), "length_m");
}

TEST(CliTags, DecodeFailuresExitOne) {
    const std::string good = "5354010017010003050000106800000a8c01ffffff";
    auto enc = tags({"encode", "--element", "wall", "--length-m", "4.2", "--height-m", "2.7", "--openings", "1",
                     "--colour", "#ffffff"});
    ASSERT_EQ(enc.exitCode, 0);
    std::string payload = trimmed(enc.out);
    ASSERT_EQ(payload.substr(0, good.size()), good);
    std::string badCrc = payload;
    badCrc.back() = badCrc.back() == '0' ? '1' : '0';
    expectFailure(tags({"decode", badCrc}), "CRC mismatch");
    expectFailure(tags({"decode", "53zz"}), "not a hex digit");
    expectFailure(tags({"decode", "535"}), "odd number of hex digits");
    expectFailure(tags({"decode", payload.substr(0, 20)}), "truncated");
    expectFailure(tags({"decode", "4142" + payload.substr(4)}), "bad magic");
    expectFailure(tags({"decode", std::string(1100, '0')}), "oversize");
}

TEST(CliTags, EpcPrintsTheTdsDecode) {
    auto r = tags({"epc", "3074257BF7194E4000001A85"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("scheme"), "sgtin-96");
    EXPECT_EQ(j.at("pure_uri"), "urn:epc:id:sgtin:0614141.812345.6789");
    EXPECT_EQ(j.at("tag_uri"), "urn:epc:tag:sgtin-96:3.0614141.812345.6789");
    EXPECT_EQ(j.at("filter"), 3);
    EXPECT_EQ(j.at("partition"), 5);
    EXPECT_EQ(j.at("company_prefix"), "0614141");
    EXPECT_EQ(j.at("serial"), "6789");
    EXPECT_EQ(j.at("gs1"), "gtin=80614141123458;serial=6789");

    auto raw = tags({"epc", "3500E86F8000A9E000000586"});
    ASSERT_EQ(raw.exitCode, 0) << raw.err;
    EXPECT_EQ(nlohmann::json::parse(raw.out).at("pure_uri"), "urn:epc:raw:96.x3500E86F8000A9E000000586");

    expectFailure(tags({"epc", "303C257BF400004000000001"}), "partition 7");
    expectFailure(tags({"epc", "not-hex"}), "not a hex digit");
    expectFailure(tags({"epc", "3034257bf40000400000"}), "needs 96 bits, got 80");
}

TEST(CliTags, UsageErrorsExitTwo) {
    EXPECT_EQ(tags({}).exitCode, 2);
    EXPECT_EQ(tags({"decode"}).exitCode, 2);
    EXPECT_EQ(tags({"epc"}).exitCode, 2);
    EXPECT_EQ(tags({"encode"}).exitCode, 2); // --element is required
    EXPECT_EQ(tags({"encode", "--element", "wall", "--length-m", "four"}).exitCode, 2);
    EXPECT_EQ(tags({"encode", "--element", "wall", "--position", "1", "2"}).exitCode, 2);
    EXPECT_EQ(tags({"frobnicate"}).exitCode, 2);
}

// --- tags import ---

namespace {

namespace fs = std::filesystem;
const fs::path kLlrpDir = fs::path(SCANTAG_SHARED_DATA) / "rfid" / "llrp-captures";
const fs::path kSampleDir = fs::path(SCANTAG_SOURCE_DIR) / "docs" / "formats" / "samples";

fs::path tempFile(const std::string& name, const std::string& text) {
    const fs::path p = fs::path(SCANTAG_TEST_TMP) / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

} // namespace

TEST(CliTagsImport, MergesReaderExportsIntoTheCanonicalTable) {
    const fs::path out = fs::path(SCANTAG_TEST_TMP) / "cli_import_tags.csv";
    fs::remove(out);
    auto r = tags({"import", (kLlrpDir / "ro_access_report_stream_45msgs.bin").string(),
                   (kSampleDir / "user_memory_log_sample.csv").string(), (kSampleDir / "reader_export_sample.csv").string(),
                   (kLlrpDir / "get_reader_config_response_impinj.bin").string(), "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("ro_access_report_stream_45msgs.bin: rfid-llrp: 45 reads, 0 skipped; RO_ACCESS_REPORT x45"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("user_memory_log_sample.csv: rfid-user-memory-log: 2 reads, 0 skipped"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("reader_export_sample.csv: rfid-reader-csv: 3 reads, 0 skipped"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("get_reader_config_response_impinj.bin: rfid-llrp: 0 reads, 0 skipped; GET_READER_CONFIG_RESPONSE x1"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cli_import_tags.csv: 4 tags (0 with a position)"), std::string::npos) << r.err;
    auto table = scantag::rfid::readTagTable(out);
    ASSERT_TRUE(table.ok()) << table.error().describe();
    ASSERT_EQ(table->size(), 4u);
    const auto& first = (*table)[0];
    EXPECT_EQ(first.epc, "3005fb63ac1f3841ec880467");
    EXPECT_EQ(first.element, scantag::rfid::Element::Unknown);
    EXPECT_EQ(first.rssiDbm, -47.0);  // the sample export's read beats the capture's -49
    EXPECT_EQ(first.antenna, 2);
    EXPECT_EQ(first.readCount, 22 + 3 + 2); // 22 reads in the capture, 3 + 2 in the export
    const auto& wall = (*table)[3];
    EXPECT_EQ(wall.element, scantag::rfid::Element::Wall);
    EXPECT_EQ(wall.readCount, 2);
    EXPECT_EQ(wall.rssiDbm, -49.5);
}

TEST(CliTagsImport, SkippedRowsAreWarningsWithLineNumbers) {
    const fs::path in = tempFile("cli_import_bad.csv", "EPC,RSSI,Antenna\n3005fb63ac1f3841ec880467,-50,1\n"
                                                       "3005fb63ac1f3841ec8804,-50,1\nxyz,-50,1\n"
                                                       "300833b2ddd906c000000000,-58,0\n");
    const fs::path out = fs::path(SCANTAG_TEST_TMP) / "cli_import_bad_out.csv";
    auto r = tags({"import", in.string(), "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("cli_import_bad.csv: rfid-reader-csv: 1 reads, 3 skipped"), std::string::npos) << r.err;
    for (const char* line : {"line 3: ", "line 4: ", "line 5: antenna 0"})
        EXPECT_NE(r.err.find("warning: " + in.string() + ": " + line), std::string::npos) << line << "\n" << r.err;
    auto table = scantag::rfid::readTagTable(out);
    ASSERT_TRUE(table.ok());
    EXPECT_EQ(table->size(), 1u);
}

TEST(CliTagsImport, RobotPosesGiveInventoryPositions) {
    const auto run = scantag::testing::simulateRobotRun(3);
    const fs::path reads = tempFile("cli_robot_reads.csv", scantag::testing::readsCsv(run));
    const fs::path poses = tempFile("cli_robot_poses.csv", scantag::testing::posesCsv(run));
    const fs::path antennas = tempFile("cli_robot_antennas.csv", scantag::testing::antennasCsv(run));
    const fs::path out = fs::path(SCANTAG_TEST_TMP) / "cli_robot_tags.csv";
    auto r = tags({"import", reads.string(), "--out", out.string(), "--poses", poses.string(), "--antennas",
                   antennas.string(), "--time-offset", "2.5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find(std::to_string(run.tags.size()) + " tags (" + std::to_string(run.tags.size()) + " with a position)"),
              std::string::npos) << r.err;
    auto table = scantag::rfid::readTagTable(out);
    ASSERT_TRUE(table.ok()) << table.error().describe();
    ASSERT_EQ(table->size(), run.tags.size());
    for (const auto& t : *table) {
        ASSERT_TRUE(t.position) << t.epc;
        const auto truth = std::find_if(run.tags.begin(), run.tags.end(), [&](const auto& s) { return s.epc == t.epc; });
        ASSERT_NE(truth, run.tags.end());
        EXPECT_LT((*t.position - truth->position).head<2>().norm(), 0.25) << t.epc;
        EXPECT_LT(std::abs(t.position->z() - truth->position.z()), 0.30) << t.epc;
    }
}

TEST(CliTagsImport, FailuresAndUsageErrors) {
    const fs::path out = fs::path(SCANTAG_TEST_TMP) / "cli_import_fail.csv";
    expectFailure(tags({"import", (fs::path(SCANTAG_TEST_TMP) / "missing_reads.csv").string(), "--out", out.string()}),
                  "missing_reads.csv");
    const fs::path points = tempFile("cli_import_points.csv", "x,y,z\n1,2,3\n");
    expectFailure(tags({"import", points.string(), "--out", out.string()}), "cli_import_points.csv");
    const fs::path badPoses = tempFile("cli_bad_poses.csv", "time_s,x_m,y_m,heading_deg\n1,0,0,0\n0.5,0,0,0\n");
    expectFailure(tags({"import", (kSampleDir / "reader_export_sample.csv").string(), "--out", out.string(), "--poses",
                        badPoses.string(), "--antennas", (kSampleDir / "robot_antennas_sample.csv").string()}),
                  "cli_bad_poses.csv: line 3, column 1 (time_s)");
    EXPECT_FALSE(fs::exists(out));
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"import", "a.csv"}, {"import", "--out", out.string()},
          {"import", "a.csv", "--out", out.string(), "--time-offset", "1"},
          {"import", "a.csv", "--out", out.string(), "--poses", "p.csv"}}) {
        auto r = tags(args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
    }
}
