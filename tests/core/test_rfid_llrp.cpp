// LLRP captures: the real 45-report stream against its independent decoding, the other real
// messages recognised as non-reports, and hand-built messages for what the capture lacks (user
// memory through C1G2ReadOpSpecResult, vendor parameters, broken lengths and unknown TV types).
#include "core/rfid/LlrpReader.h"
#include "core/rfid/TagPayload.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace scantag::rfid;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(SCANTAG_SHARED_DATA) / "rfid" / "llrp-captures";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

// Big-endian builders for hand-made messages.
struct Bytes {
    std::string b;
    Bytes& u8(unsigned v) { b += char(v & 0xff); return *this; }
    Bytes& u16(unsigned v) { return u8(v >> 8).u8(v); }
    Bytes& u32(std::uint32_t v) { return u16(v >> 16).u16(v); }
    Bytes& u64(std::uint64_t v) { return u32(std::uint32_t(v >> 32)).u32(std::uint32_t(v)); }
    Bytes& raw(const std::string& s) { b += s; return *this; }
};

std::string tlv(unsigned type, const std::string& body) {
    return Bytes().u16(type).u16(unsigned(4 + body.size())).raw(body).b;
}

std::string message(unsigned type, const std::string& body, unsigned version = 1) {
    return Bytes().u16((version << 10) | type).u32(std::uint32_t(10 + body.size())).u32(7).raw(body).b;
}

std::string epc96Tv(const std::string& twelveBytes) { return Bytes().u8(0x80 | 13).raw(twelveBytes).b; }

const std::string kEpcA = std::string("\x30\x05\xfb\x63\xac\x1f\x38\x41\xec\x88\x04\x67", 12);

std::string basicReport(int rssi, std::uint64_t firstUs) {
    return tlv(240, epc96Tv(kEpcA) + Bytes().u8(0x81).u16(2).u8(0x86).u8(unsigned(rssi)).u8(0x82).u64(firstUs).u8(0x88).u16(3).b);
}

} // namespace

TEST(RfidLlrp, RealStreamAgreesRowByRowWithItsDecoding) {
    const std::string bytes = slurp(kDir / "ro_access_report_stream_45msgs.bin");
    ASSERT_FALSE(bytes.empty());
    EXPECT_GT(llrpConfidence("x.bin", bytes.substr(0, 4096)), 0.9);
    auto log = parseLlrpCapture(bytes, "ro_access_report_stream_45msgs.bin");
    ASSERT_TRUE(log.ok()) << log.error().describe();
    EXPECT_TRUE(log->skipped.empty()) << log->skipped.front().describe();
    ASSERT_EQ(log->notes.size(), 1u);
    EXPECT_EQ(log->notes[0], "RO_ACCESS_REPORT x45");

    std::ifstream csv(kDir / "ro_access_report_stream_45msgs.decoded.csv");
    std::string line;
    std::getline(csv, line);
    ASSERT_EQ(line, "msg_id,EPC96,EPC,EPC_bits,AntennaID,PeakRSSI_dBm,FirstSeenUTC_us,TagSeenCount,FirstSeenUTC_iso");
    std::size_t row = 0;
    int longEpcs = 0;
    while (std::getline(csv, line)) {
        if (line.empty()) continue;
        const auto c = split(line);
        ASSERT_EQ(c.size(), 9u) << line;
        ASSERT_LT(row, log->reads.size());
        const TagRead& r = log->reads[row];
        SCOPED_TRACE("row " + std::to_string(row + 1) + ": " + line);
        const std::string epc = c[1].empty() ? c[2] : c[1];
        EXPECT_EQ(r.epc, epc);
        if (!c[3].empty()) {
            EXPECT_EQ(std::to_string(r.epc.size() * 4), c[3]);
            ++longEpcs;
        }
        ASSERT_TRUE(r.antenna && r.rssiDbm && r.firstUs);
        EXPECT_EQ(std::to_string(*r.antenna), c[4]);
        EXPECT_EQ(*r.rssiDbm, std::stod(c[5]));
        EXPECT_EQ(std::to_string(*r.firstUs), c[6]);
        EXPECT_EQ(std::to_string(r.count), c[7]);
        EXPECT_GE(r.byte, 0);
        EXPECT_FALSE(r.payload);
        ++row;
    }
    EXPECT_EQ(row, 45u);
    EXPECT_EQ(log->reads.size(), 45u);
    EXPECT_EQ(longEpcs, 1); // the 144-bit EPC, carried in EPCData
}

TEST(RfidLlrp, OtherRealMessagesAreRecognisedAsNonReports) {
    const std::pair<const char*, const char*> files[] = {
        {"get_reader_config_response_impinj.bin", "GET_READER_CONFIG_RESPONSE x1"},
        {"reader_event_notification_captured.bin", "READER_EVENT_NOTIFICATION x1"},
        {"reader_event_notification_expected_encoding.bin", "READER_EVENT_NOTIFICATION x1"},
    };
    for (const auto& [name, note] : files) {
        SCOPED_TRACE(name);
        const std::string bytes = slurp(kDir / name);
        ASSERT_FALSE(bytes.empty());
        EXPECT_GT(llrpConfidence(name, bytes), 0.9);
        auto log = parseLlrpCapture(bytes, name);
        ASSERT_TRUE(log.ok()) << log.error().describe();
        EXPECT_TRUE(log->reads.empty());
        EXPECT_TRUE(log->skipped.empty());
        ASSERT_EQ(log->notes.size(), 1u);
        EXPECT_EQ(log->notes[0], note);
    }
}

TEST(RfidLlrp, EveryTruncationOfTheRealStreamIsReportedNotCrashed) {
    const std::string bytes = slurp(kDir / "ro_access_report_stream_45msgs.bin");
    std::vector<std::size_t> ends; // where each message ends, from the headers
    for (std::size_t p = 0; p + 10 <= bytes.size();) {
        const std::size_t len = (std::size_t(std::uint8_t(bytes[p + 4])) << 8) | std::uint8_t(bytes[p + 5]);
        ends.push_back(p + len);
        p += len;
    }
    ASSERT_EQ(ends.size(), 45u);
    ASSERT_EQ(ends.back(), bytes.size());
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
        auto log = parseLlrpCapture(std::string_view(bytes).substr(0, n), "cut.bin");
        if (n < ends[0]) { // not even one message: not a capture
            EXPECT_FALSE(log.ok()) << n;
            continue;
        }
        ASSERT_TRUE(log.ok()) << n << ": " << log.error().describe();
        const auto whole = std::size_t(std::upper_bound(ends.begin(), ends.end(), n) - ends.begin());
        EXPECT_EQ(log->reads.size(), whole) << n;
        const bool atBoundary = ends[whole - 1] == n;
        ASSERT_EQ(log->skipped.size(), atBoundary ? 0u : 1u) << n;
        if (!atBoundary) {
            EXPECT_EQ(log->skipped[0].byte, std::int64_t(ends[whole - 1])) << n;
        }
    }
}

TEST(RfidLlrp, UserMemoryInAReadOpSpecResultIsDecoded) {
    TagRecord wall;
    wall.element = Element::Wall;
    wall.lengthM = 4.2;
    wall.heightM = 2.7;
    wall.label = "W1";
    auto payload = encodeTagPayload(wall);
    ASSERT_TRUE(payload.ok());
    std::string data(payload->begin(), payload->end());
    if (data.size() % 2) data += '\0';
    const std::string read = tlv(349, Bytes().u8(0).u16(1).u16(unsigned(data.size() / 2)).raw(data).b);
    const std::string custom = tlv(1023, Bytes().u32(25882).u32(56).u16(0xbeef).b); // an Impinj extension
    const std::string body = tlv(240, epc96Tv(kEpcA) + custom + read + Bytes().u8(0x81).u16(4).b);
    auto log = parseLlrpCapture(message(61, body, 2), "mem.bin");
    ASSERT_TRUE(log.ok()) << log.error().describe();
    ASSERT_EQ(log->reads.size(), 1u) << (log->skipped.empty() ? "" : log->skipped[0].describe());
    const TagRead& r = log->reads[0];
    EXPECT_EQ(r.epc, "3005fb63ac1f3841ec880467");
    EXPECT_EQ(r.antenna, 4);
    ASSERT_TRUE(r.payload);
    EXPECT_EQ(r.payload->element, Element::Wall);
    EXPECT_EQ(r.payload->label, "W1");
    EXPECT_EQ(r.payload->lengthM, 4.2);

    // A read of another bank (no "ST" magic) is not a payload and not an error.
    const std::string tid = tlv(349, Bytes().u8(0).u16(1).u16(2).u32(0xe2801160).b);
    auto other = parseLlrpCapture(message(61, tlv(240, epc96Tv(kEpcA) + tid)), "tid.bin");
    ASSERT_TRUE(other.ok());
    ASSERT_EQ(other->reads.size(), 1u);
    EXPECT_FALSE(other->reads[0].payload);

    // Our magic with a broken CRC: the whole report is skipped, never half-kept.
    std::string bad = data;
    bad[bad.size() - 3] ^= 0x55;
    const std::string badRead = tlv(349, Bytes().u8(0).u16(1).u16(unsigned(bad.size() / 2)).raw(bad).b);
    auto broken = parseLlrpCapture(message(61, tlv(240, epc96Tv(kEpcA) + badRead)), "bad.bin");
    ASSERT_TRUE(broken.ok());
    EXPECT_TRUE(broken->reads.empty());
    ASSERT_EQ(broken->skipped.size(), 1u);
    EXPECT_NE(broken->skipped[0].problem.find("user memory"), std::string::npos) << broken->skipped[0].problem;
}

TEST(RfidLlrp, BrokenReportsAreSkippedAtTheirByteOffsets) {
    const std::string good = message(61, basicReport(-50, 1385585041558537ull));
    // An unknown TV type (0x80|99) cannot be skipped: its report goes, the next message stays.
    const std::string unknownTv = message(61, tlv(240, epc96Tv(kEpcA) + Bytes().u8(0x80 | 99).u16(0).b));
    // A report with no EPC, and one whose inner length runs past the report.
    const std::string noEpc = message(61, tlv(240, Bytes().u8(0x81).u16(1).b));
    const std::string overrun = message(61, Bytes().u16(240).u16(60).raw(epc96Tv(kEpcA)).b);
    const std::string keepalive = message(62, "");
    const std::string all = good + unknownTv + noEpc + overrun + keepalive + good;
    auto log = parseLlrpCapture(all, "mixed.bin");
    ASSERT_TRUE(log.ok()) << log.error().describe();
    ASSERT_EQ(log->reads.size(), 2u);
    EXPECT_EQ(log->reads[0].rssiDbm, -50.0);
    EXPECT_EQ(log->reads[0].count, 3);
    EXPECT_EQ(log->reads[0].antenna, 2);
    EXPECT_EQ(log->reads[0].byte, 10);
    EXPECT_EQ(log->reads[1].byte, std::int64_t(all.size() - good.size() + 10));
    ASSERT_EQ(log->skipped.size(), 3u);
    const std::size_t at1 = good.size() + 10;
    EXPECT_EQ(log->skipped[0].byte, std::int64_t(at1 + 4 + 13)); // the unknown TV, after the EPC
    EXPECT_NE(log->skipped[0].problem.find("unknown TV parameter type 99"), std::string::npos);
    EXPECT_NE(log->skipped[0].describe().find("mixed.bin: byte " + std::to_string(at1 + 17)), std::string::npos);
    EXPECT_NE(log->skipped[1].problem.find("no EPC"), std::string::npos);
    EXPECT_NE(log->skipped[2].problem.find("length 60"), std::string::npos);
    EXPECT_EQ(log->notes, (std::vector<std::string>{"RO_ACCESS_REPORT x5", "KEEPALIVE x1"}));
}

TEST(RfidLlrp, BrokenFramingEndsTheStreamWithAReport) {
    const std::string good = message(61, basicReport(-40, 1));
    std::string lying = message(61, basicReport(-41, 2));
    lying[5] = char(0x7f); // the length now runs past the end
    auto log = parseLlrpCapture(good + lying, "lying.bin");
    ASSERT_TRUE(log.ok());
    EXPECT_EQ(log->reads.size(), 1u);
    ASSERT_EQ(log->skipped.size(), 1u);
    EXPECT_EQ(log->skipped[0].byte, std::int64_t(good.size()));
    EXPECT_NE(log->skipped[0].problem.find("runs past the end"), std::string::npos);

    auto version = parseLlrpCapture(good + message(61, basicReport(-41, 2), 5), "v5.bin");
    ASSERT_TRUE(version.ok());
    ASSERT_EQ(version->skipped.size(), 1u);
    EXPECT_NE(version->skipped[0].problem.find("LLRP version 5"), std::string::npos);

    EXPECT_FALSE(parseLlrpCapture("EPC,RSSI\n3005,-50\n", "text.csv").ok());
    EXPECT_EQ(llrpConfidence("text.csv", "EPC,RSSI\n3005,-50\n"), 0.0);
    EXPECT_FALSE(parseLlrpCapture(std::string(5, '\x04'), "short.bin").ok());
}
