// `scantag-cli tags encode|decode|epc`: output formats, the encode -> decode round trip, and the
// CLI contract (0 ok; 1 with one stderr line naming the problem; 2 usage; never a signal).
#include "RunProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
