// EPC decoding against the GS1 TDS worked examples and real observed EPCs (shared data), plus
// the error cases the decoder must refuse rather than guess.
#include "core/rfid/CsvCells.h"
#include "core/rfid/EpcDecoder.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

using namespace scantag::rfid;

namespace {

const std::string kVectorDir = std::string(SCANTAG_SHARED_DATA) + "/rfid/epc-tds-vectors/";

// Rows of a small CSV as header-name -> cell maps.
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::map<std::string, std::string>> rows;
    std::string line;
    std::vector<std::string> header, cells;
    int bad = 0;
    if (!std::getline(in, line)) return rows;
    if (detail::splitCsvRow(line, header, bad)) return rows;
    while (std::getline(in, line)) {
        if (line.empty() || detail::splitCsvRow(line, cells, bad)) continue;
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
        rows.push_back(row);
    }
    return rows;
}

std::string param(const std::string& params, const std::string& key) {
    std::istringstream ss(params);
    std::string kv;
    while (std::getline(ss, kv, ';'))
        if (kv.rfind(key + "=", 0) == 0) return kv.substr(key.size() + 1);
    return {};
}

bool isOurScheme(const std::string& s) {
    return s == "SGTIN-96" || s == "SSCC-96" || s == "SGLN-96" || s == "GRAI-96" || s == "GIAI-96";
}

} // namespace

TEST(RfidEpc, EveryTdsAnnexEVectorOfTheFiveSchemesDecodesExactly) {
    const auto rows = readCsv(kVectorDir + "gs1_tds_annexE_vectors.csv");
    ASSERT_GE(rows.size(), 20u) << "vector table missing or unreadable";
    int checked = 0;
    for (const auto& row : rows) {
        const std::string scheme = row.at("scheme");
        if (!isOurScheme(scheme)) continue;
        SCOPED_TRACE(scheme + " " + row.at("hex"));
        auto d = decodeEpc(row.at("hex"));
        ASSERT_TRUE(d.ok()) << d.error().describe();
        std::string lower = scheme;
        for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
        EXPECT_EQ(toString(d->scheme), lower);
        EXPECT_EQ(d->pureUri, row.at("pure_identity_uri"));
        if (!row.at("tag_uri").empty()) EXPECT_EQ(d->tagUri, row.at("tag_uri"));
        if (!row.at("element_string").empty()) EXPECT_EQ(d->gs1Keys, row.at("element_string"));
        const std::string params = row.at("params");
        if (!param(params, "filter").empty()) EXPECT_EQ(d->filter, std::stoi(param(params, "filter")));
        if (!param(params, "gcp_len").empty())
            EXPECT_EQ(int(d->companyPrefix.size()), std::stoi(param(params, "gcp_len")));
        if (!param(params, "partition").empty()) EXPECT_EQ(d->partition, std::stoi(param(params, "partition")));
        ++checked;
    }
    EXPECT_EQ(checked, 7); // 2 SGTIN-96 + SSCC, SGLN, GRAI, GIAI + sllurp's partition-0 SGTIN
}

TEST(RfidEpc, OtherTdsSchemesDecodeToTheRawUri) {
    const auto rows = readCsv(kVectorDir + "gs1_tds_annexE_vectors.csv");
    int checked = 0;
    for (const auto& row : rows) {
        const std::string& hex = row.at("hex");
        if (isOurScheme(row.at("scheme")) || hex.size() % 4 != 0) continue;
        SCOPED_TRACE(row.at("scheme") + " " + hex);
        auto d = decodeEpc(hex);
        ASSERT_TRUE(d.ok()) << d.error().describe();
        EXPECT_EQ(d->scheme, EpcScheme::Raw);
        EXPECT_EQ(d->pureUri, "urn:epc:raw:" + std::to_string(hex.size() * 4) + ".x" + hex);
        EXPECT_EQ(d->filter, -1);
        ++checked;
    }
    EXPECT_GE(checked, 10);
}

TEST(RfidEpc, RealObservedEpcsMatchTheirCrossCheckTable) {
    const auto rows = readCsv(kVectorDir + "real_observed_epcs_decoded.csv");
    ASSERT_EQ(rows.size(), 4u);
    for (const auto& row : rows) {
        SCOPED_TRACE(row.at("hex"));
        auto d = decodeEpc(row.at("hex"));
        ASSERT_TRUE(d.ok()) << d.error().describe();
        EXPECT_EQ(d->tagUri, row.at("tag_uri"));
        EXPECT_EQ(d->pureUri, row.at("pure_identity_uri"));
        EXPECT_EQ(d->filter, std::stoi(row.at("filter")));
        EXPECT_EQ(d->partition, std::stoi(row.at("partition")));
        EXPECT_EQ(d->gs1Keys.substr(0, 5 + 14), "gtin=" + row.at("gtin14"));
    }
}

TEST(RfidEpc, LlrpCaptureEpcsAllDecode) {
    std::ifstream in(std::string(SCANTAG_SHARED_DATA) + "/rfid/llrp-captures/ro_access_report_stream_45msgs.decoded.csv");
    ASSERT_TRUE(in);
    std::string line;
    std::getline(in, line);
    int n = 0;
    while (std::getline(in, line)) {
        const std::string epc = line.substr(line.find(',') + 1, 24);
        if (epc.size() != 24 || epc.find(',') != std::string::npos) continue;
        auto d = decodeEpc(epc);
        ASSERT_TRUE(d.ok()) << epc << ": " << d.error().describe();
        EXPECT_EQ(d->scheme, EpcScheme::Sgtin96) << epc;
        ++n;
    }
    EXPECT_GE(n, 40);
}

TEST(RfidEpc, SimulatorEpcDecodesToItsDocumentedFields) {
    // docs/formats/simulator.md: 3034257bf400004000000001 is wall serial 1 of prefix 0614141.
    auto d = decodeEpc("3034257bf400004000000001");
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->pureUri, "urn:epc:id:sgtin:0614141.000001.1");
    EXPECT_EQ(d->tagUri, "urn:epc:tag:sgtin-96:1.0614141.000001.1");
    EXPECT_EQ(d->hex, "3034257BF400004000000001");
}

TEST(RfidEpc, RefusesPartitionSevenAndOversizedFields) {
    // 0x30, filter 1, partition 7: 0011 0000 | 001 111 00 ...
    auto p7 = decodeEpc("303C257BF400004000000001");
    ASSERT_FALSE(p7.ok());
    EXPECT_NE(p7.error().message.find("partition 7"), std::string::npos) << p7.error().message;
    // Partition 0 gives a 40-bit company prefix field; all ones (1099511627775) exceeds 12 digits.
    auto big = decodeEpc("3023FFFFFFFFFC0000000001");
    ASSERT_FALSE(big.ok());
    EXPECT_NE(big.error().message.find("company prefix"), std::string::npos) << big.error().message;
    // SGTIN partition 6 item reference: 24 bits, 7 digits; 0xFFFFFF = 16777215 has 8.
    auto ref = decodeEpc("30380000FFFFFF0000000001");
    ASSERT_FALSE(ref.ok());
    EXPECT_NE(ref.error().message.find("reference"), std::string::npos) << ref.error().message;
}

TEST(RfidEpc, RefusesMalformedInput) {
    EXPECT_FALSE(decodeEpc("").ok());
    EXPECT_FALSE(decodeEpc("3034257bf40000400000000g").ok());
    auto short80 = decodeEpc("3034257bf40000400000");
    ASSERT_FALSE(short80.ok());
    EXPECT_NE(short80.error().message.find("needs 96 bits, got 80"), std::string::npos) << short80.error().message;
    EXPECT_FALSE(decodeEpc("3034257").ok()) << "not whole 16-bit words";
    auto raw = decodeEpc("e2801160");
    ASSERT_TRUE(raw.ok());
    EXPECT_EQ(raw->pureUri, "urn:epc:raw:32.xE2801160");
}

TEST(RfidEpc, SglnAndGraiWithPartitionZeroHaveEmptyReference) {
    // SGLN-96, filter 0, partition 0: 12-digit prefix 123456789012, 1-bit location ref 0, ext 5.
    // Bits: 00110010 000 000 [40 bits prefix] 0 [41 bits ext]
    const std::uint64_t prefix = 123456789012ull;
    unsigned __int128 v = 0x32;
    v = (v << 3) | 0;
    v = (v << 3) | 0;
    v = (v << 40) | prefix;
    v = (v << 1) | 0;
    v = (v << 41) | 5;
    std::string hex(24, '0');
    for (int i = 0; i < 24; ++i) hex[std::size_t(23 - i)] = "0123456789abcdef"[int((v >> (4 * i)) & 15)];
    auto d = decodeEpc(hex);
    ASSERT_TRUE(d.ok()) << d.error().describe();
    EXPECT_EQ(d->pureUri, "urn:epc:id:sgln:123456789012..5");
    EXPECT_EQ(d->gs1Keys, "gln=1234567890128;ext=5");
}

TEST(RfidEpc, Gs1CheckDigit) {
    EXPECT_EQ(gs1CheckDigit("8061414112345"), '8'); // GTIN 80614141123458
    EXPECT_EQ(gs1CheckDigit("952114112345"), '4');  // GLN 9521141123454
    EXPECT_EQ(gs1CheckDigit("0000000000000"), '0');
}
