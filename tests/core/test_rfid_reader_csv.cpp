// Reader-export CSVs and user-memory logs: header synonyms, separators, time formats, and
// malformed rows skipped with their line numbers, never half-parsed.
#include "core/rfid/ReaderCsv.h"
#include "core/rfid/TagPayload.h"
#include "core/rfid/HexBytes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace scantag::rfid;
namespace fs = std::filesystem;

namespace {

const fs::path kSamples = fs::path(SCANTAG_SOURCE_DIR) / "docs" / "formats" / "samples";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

ReadLog parseOk(const std::string& text, ReaderCsvMode mode = ReaderCsvMode::Reads) {
    auto r = parseReaderCsv(text, "t.csv", mode);
    EXPECT_TRUE(r.ok()) << r.error().describe();
    return r.ok() ? *r : ReadLog{};
}

constexpr std::int64_t kT0 = 1385585041558537; // 2013-11-27T20:44:01.558537Z

} // namespace

TEST(RfidReaderCsv, HeaderSynonymsAreMatchedWithoutCaseSpacesOrUnderscores) {
    const std::pair<const char*, const char*> headers[] = {
        {"EPC,RSSI,Antenna,Timestamp,count", ","},
        {"Tag ID;PeakRSSI;AntennaPort;FirstSeenTimestampUTC;TagSeenCount", ";"},
        {"epc_hex\trssi_dbm\tantenna_id\ttime\tread_count", "\t"},
        {"\"EPC\",\"Peak RSSI (dBm)\",\"Antenna Port\",\"First Seen Timestamp UTC\",\"Tag Seen Count\"", ","},
        {"  tag-epc , RSSI_dBm , ANTENNA , Date Time , Seen Count ", ","},
    };
    for (const auto& [header, sep] : headers) {
        SCOPED_TRACE(header);
        const std::string text = std::string(header) + "\n3005FB63AC1F3841EC880467" + sep + "-49.5" + sep + "2" + sep +
                                 "2013-11-27T20:44:01.558537Z" + sep + "3\n";
        EXPECT_GT(readerCsvConfidence("x.csv", text, ReaderCsvMode::Reads), 0.8);
        EXPECT_EQ(readerCsvConfidence("x.csv", text, ReaderCsvMode::UserMemory), 0.0);
        const ReadLog log = parseOk(text);
        ASSERT_EQ(log.reads.size(), 1u) << (log.skipped.empty() ? "" : log.skipped[0].describe());
        const TagRead& r = log.reads[0];
        EXPECT_EQ(r.epc, "3005fb63ac1f3841ec880467");
        EXPECT_EQ(r.rssiDbm, -49.5);
        EXPECT_EQ(r.antenna, 2);
        EXPECT_EQ(r.firstUs, kT0);
        EXPECT_EQ(r.count, 3);
        EXPECT_EQ(r.line, 2u);
    }
}

TEST(RfidReaderCsv, TimesInIsoAndEpochSecondsMillisecondsMicroseconds) {
    for (const char* t : {"2013-11-27T20:44:01.558537Z", "2013-11-27 20:44:01.558537", "2013-11-27T21:44:01.558537+01:00",
                          "2013-11-27T15:14:01.558537-0530", "1385585041.558537", "1385585041558.537",
                          "1385585041558537", "2013-11-27T20:44:01.558537912Z"}) {
        auto us = parseReadTimeUs(t);
        ASSERT_TRUE(us.ok()) << t << ": " << us.error().describe();
        EXPECT_EQ(*us, kT0) << t;
    }
    EXPECT_EQ(*parseReadTimeUs("1385585041"), 1385585041000000);
    EXPECT_EQ(*parseReadTimeUs("2013-11-27T20:44Z"), 1385585040000000);
    EXPECT_EQ(*parseReadTimeUs("1970-01-01T00:00:00Z"), 0);
    EXPECT_EQ(*parseReadTimeUs("2000-02-29T12:00:00Z"), 951825600000000);
    for (const char* bad : {"", "yesterday", "2013-13-01T00:00:00Z", "2013-02-29T00:00:00Z", "2013-11-27",
                            "2013-11-27T25:00:00Z", "2013-11-27T20:44:01.Z", "12e5", "-5", "1.2.3",
                            "100000000000000000", "2013-11-27T20:44:01Zjunk"})
        EXPECT_FALSE(parseReadTimeUs(bad).ok()) << bad;
}

TEST(RfidReaderCsv, MalformedRowsAreSkippedWithTheirLineNumbers) {
    const std::string text =
        "# reader export\n"
        "EPC,RSSI,Antenna,Timestamp\n"
        "3005fb63ac1f3841ec880467,-50,1,1385585041558537\n"  // line 3: good
        "3005fb63ac1f3841ec88046,-50,1,1385585041558537\n"   // 4: odd digits
        "3005fb63ac1f3841ec880467,loud,1,1385585041558537\n" // 5: RSSI
        "3005fb63ac1f3841ec880467,-50,0,1385585041558537\n"  // 6: antenna 0
        "3005fb63ac1f3841ec880467,-50,1,soon\n"              // 7: time
        "3005fb63ac1f3841ec880467,-50,1\n"                   // 8: a cell short
        "\n"
        ",-50,1,1385585041558537\n"                          // 10: no EPC
        "\"3005fb63ac1f3841ec880467,-50,1,1\n"               // 11: quote
        "3005fb63ac1f3841ec880467,-500,1,1\n"                // 12: RSSI out of range
        "300833b2ddd906c000000000,-58,2,1385585041562354,\n"; // 13: good, trailing separator
    const ReadLog log = parseOk(text);
    ASSERT_EQ(log.reads.size(), 2u);
    EXPECT_EQ(log.reads[0].line, 3u);
    EXPECT_EQ(log.reads[1].line, 13u);
    EXPECT_EQ(log.reads[1].epc, "300833b2ddd906c000000000");
    std::vector<std::size_t> lines;
    for (const auto& p : log.skipped) lines.push_back(p.line);
    EXPECT_EQ(lines, (std::vector<std::size_t>{4, 5, 6, 7, 8, 10, 11, 12}));
    EXPECT_NE(log.skipped[0].describe().find("t.csv: line 4: "), std::string::npos) << log.skipped[0].describe();
    EXPECT_NE(log.skipped[1].problem.find("RSSI 'loud'"), std::string::npos);
    EXPECT_NE(log.skipped[2].problem.find("antenna 0"), std::string::npos);
    EXPECT_NE(log.skipped[4].problem.find("expected 4 cells, found 3"), std::string::npos);
    EXPECT_NE(log.skipped[5].problem.find("no EPC"), std::string::npos);
}

TEST(RfidReaderCsv, FilesWithoutAnEpcColumnAreNotReaderExports) {
    auto r = parseReaderCsv("x,y,z\n1,2,3\n", "points.csv", ReaderCsvMode::Reads);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("points.csv: line 1: no EPC column"), std::string::npos) << r.error().message;
    EXPECT_EQ(readerCsvConfidence("points.csv", "x,y,z\n1,2,3\n", ReaderCsvMode::Reads), 0.0);
    EXPECT_FALSE(parseReaderCsv("", "empty.csv", ReaderCsvMode::Reads).ok());
    EXPECT_EQ(readerCsvConfidence("a.bin", std::string("EPC\0\x01", 5), ReaderCsvMode::Reads), 0.0);
    auto noUser = parseReaderCsv("EPC,RSSI\n3005,-1\n", "reads.csv", ReaderCsvMode::UserMemory);
    ASSERT_FALSE(noUser.ok());
    EXPECT_NE(noUser.error().message.find("no user-memory column"), std::string::npos);
}

TEST(RfidReaderCsv, TheDerivedDecodingOfTheLlrpCaptureReadsAsAReaderExport) {
    // Two EPC columns (EPC96 for 96-bit tags, EPC for the rest) and two time columns: the first
    // non-empty EPC and the first time column are used.
    const std::string text =
        slurp(fs::path(SCANTAG_SHARED_DATA) / "rfid" / "llrp-captures" / "ro_access_report_stream_45msgs.decoded.csv");
    const ReadLog log = parseOk(text);
    EXPECT_TRUE(log.skipped.empty());
    ASSERT_EQ(log.reads.size(), 45u);
    EXPECT_EQ(log.reads[0].epc, "3005fb63ac1f3841ec880467");
    EXPECT_EQ(log.reads[0].firstUs, kT0);
    EXPECT_EQ(log.reads[18].epc, "1fb41f712ac9c37ab79d618173188324001a");
    EXPECT_EQ(log.reads[18].rssiDbm, -17.0);
}

TEST(RfidReaderCsv, SampleExportWithSemicolonsAndDecimalCommas) {
    const ReadLog log = parseOk(slurp(kSamples / "reader_export_sample.csv"));
    EXPECT_TRUE(log.skipped.empty());
    ASSERT_EQ(log.reads.size(), 3u);
    EXPECT_EQ(log.reads[0].rssiDbm, -49.5);
    EXPECT_EQ(log.reads[0].firstUs, 1385585041558000);
    EXPECT_EQ(log.reads[0].count, 3);
    EXPECT_EQ(log.reads[2].antenna, 2);
}

TEST(RfidReaderCsv, UserMemoryIsDecodedIntoThePayload) {
    const std::string sample = slurp(kSamples / "user_memory_log_sample.csv");
    EXPECT_GT(readerCsvConfidence("u.csv", sample, ReaderCsvMode::UserMemory),
              readerCsvConfidence("u.csv", sample, ReaderCsvMode::Reads));
    const ReadLog log = parseOk(sample, ReaderCsvMode::UserMemory);
    ASSERT_EQ(log.reads.size(), 2u);
    for (const TagRead& r : log.reads) {
        ASSERT_TRUE(r.payload);
        EXPECT_EQ(r.payload->element, Element::Wall);
        EXPECT_EQ(r.payload->lengthM, 4.2);
        EXPECT_EQ(r.payload->heightM, 2.7);
        EXPECT_EQ(r.payload->openings, 1);
        EXPECT_EQ(r.payload->colour, (Rgb{255, 255, 255}));
    }

    // A bad CRC, a truncated payload and non-hex text: each row skipped with its line and reason;
    // an empty user-memory cell is a read without a payload.
    std::string good = "5354010017010003050000106800000a8c01ffffffd53f";
    std::string badCrc = good;
    badCrc.back() = '0';
    const std::string text = "EPC,UserMemory\n"
                             "3005fb63ac1f3841ec880467," + badCrc + "\n" +
                             "3005fb63ac1f3841ec880467," + good.substr(0, 20) + "\n" +
                             "3005fb63ac1f3841ec880467,zz" + good + "\n" +
                             "3005fb63ac1f3841ec880467,\n" +
                             "3005fb63ac1f3841ec880467," + good + "\n";
    const ReadLog mixed = parseOk(text, ReaderCsvMode::UserMemory);
    ASSERT_EQ(mixed.reads.size(), 2u);
    EXPECT_FALSE(mixed.reads[0].payload);
    EXPECT_EQ(mixed.reads[0].line, 5u);
    EXPECT_TRUE(mixed.reads[1].payload);
    ASSERT_EQ(mixed.skipped.size(), 3u);
    EXPECT_EQ(mixed.skipped[0].line, 2u);
    EXPECT_NE(mixed.skipped[0].problem.find("CRC"), std::string::npos) << mixed.skipped[0].problem;
    EXPECT_EQ(mixed.skipped[1].line, 3u);
    EXPECT_NE(mixed.skipped[1].problem.find("truncated"), std::string::npos) << mixed.skipped[1].problem;
    EXPECT_EQ(mixed.skipped[2].line, 4u);
}
