// Our EPC decoder against an independent implementation: the npm package node-epc 0.1.1, run by
// tests/core/oracles/node_epc_oracle.js. Skipped (failed under CI=true) unless node and the package
// are present: set SCANTAG_NODE_EPC_DIR to a folder holding node_modules/node-epc (e.g. after
// `npm install --prefix /tmp/epc-oracle node-epc@0.1.1`), or install it into
// <build>/oracles/node-epc the same way.
#include "../app/RunProcess.h"
#include "core/rfid/EpcDecoder.h"
#include "tests/support/OracleRequired.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>

using namespace scantag::rfid;
namespace fs = std::filesystem;

namespace {

std::string findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream ss(path ? path : "");
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        const fs::path p = fs::path(dir) / name;
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return p.string();
    }
    return {};
}

std::string oracleModules() {
    std::vector<fs::path> candidates;
    if (const char* env = std::getenv("SCANTAG_NODE_EPC_DIR")) candidates.emplace_back(env);
    candidates.emplace_back(SCANTAG_RFID_ORACLE_DIR);
    for (const auto& c : candidates) {
        std::error_code ec;
        if (fs::exists(c / "node_modules" / "node-epc" / "index.js", ec)) return (c / "node_modules").string();
    }
    return {};
}

std::string toHex96(unsigned __int128 v) {
    std::string hex(24, '0');
    for (int i = 0; i < 24; ++i) hex[std::size_t(23 - i)] = "0123456789ABCDEF"[int((v >> (4 * i)) & 15)];
    return hex;
}

// Random EPCs that the TDS accepts, for each of our five schemes and all partitions.
std::vector<std::string> randomValidEpcs(int count) {
    constexpr int companyBits[7] = {40, 37, 34, 30, 27, 24, 20};
    constexpr int companyDigits[7] = {12, 11, 10, 9, 8, 7, 6};
    struct S { std::uint8_t header; int refBits[7]; int refDigits[7]; int tailBits; bool tailIsSerial; };
    const S schemes[5] = {
        {0x30, {4, 7, 10, 14, 17, 20, 24}, {1, 2, 3, 4, 5, 6, 7}, 38, true},
        {0x31, {18, 21, 24, 28, 31, 34, 38}, {5, 6, 7, 8, 9, 10, 11}, 24, false},
        {0x32, {1, 4, 7, 11, 14, 17, 21}, {0, 1, 2, 3, 4, 5, 6}, 41, true},
        {0x33, {4, 7, 10, 14, 17, 20, 24}, {0, 1, 2, 3, 4, 5, 6}, 38, true},
        {0x34, {42, 45, 48, 52, 55, 58, 62}, {13, 14, 15, 16, 17, 18, 19}, 0, true},
    };
    auto pow10 = [](int d) { std::uint64_t p = 1; while (d-- > 0) p *= 10; return p; };
    std::mt19937_64 rng(96);
    std::vector<std::string> out;
    for (int i = 0; i < count; ++i) {
        const S& s = schemes[i % 5];
        const int p = int(rng() % 7);
        const std::uint64_t company = rng() % pow10(companyDigits[p]);
        const int rb = s.refBits[p];
        std::uint64_t ref = s.header == 0x34 ? (rng() >> (64 - rb)) : rng() % pow10(s.refDigits[p]);
        unsigned __int128 v = s.header;
        v = (v << 3) | (rng() % 8);
        v = (v << 3) | unsigned(p);
        v = (v << companyBits[p]) | company;
        v = (v << rb) | ref;
        if (s.tailBits > 0) v = (v << s.tailBits) | (s.tailIsSerial ? (rng() >> (64 - s.tailBits)) : 0);
        out.push_back(toHex96(v));
    }
    return out;
}

std::string asInteger(const nlohmann::json& j) {
    std::string s = j.is_string() ? j.get<std::string>() : std::to_string(j.get<std::uint64_t>());
    s.erase(0, std::min(s.find_first_not_of('0'), s.size()));
    return s.empty() ? "0" : s;
}

std::string stripZeros(std::string s) {
    s.erase(0, std::min(s.find_first_not_of('0'), s.size()));
    return s.empty() ? "0" : s;
}

} // namespace

TEST(RfidEpcOracle, NodeEpcAgreesOnTdsVectorsAndAThousandRandomValidEpcs) {
    const std::string node = findOnPath("node");
    const std::string modules = oracleModules();
    if (node.empty() || modules.empty()) SCANTAG_ORACLE_MISSING("node or node-epc not found (set SCANTAG_NODE_EPC_DIR)");
    setenv("NODE_PATH", modules.c_str(), 1);

    std::vector<std::string> epcs = {"3074257BF7194E4000001A85", "3066C4409047E140075BCD15", "311BA1B300CE0A6A83000000",
                                     "3276451FD46072000000162E", "3376451FD40C0E400000162E", "3476451FD40000000000162E",
                                     "30204ED9496334000000006E", "3005FB63AC1F3841EC880467", "300833B2DDD906C000000000",
                                     "303435FC8803D056D15B963F", "3034257BF400004000000001"};
    const std::size_t vectors = epcs.size();
    for (auto& e : randomValidEpcs(1000)) epcs.push_back(e); // the issue asks for >= 1,000 random EPCs

    auto run = scantag::testing::runProcess(node, [&] {
        std::vector<std::string> args{SCANTAG_RFID_ORACLE_SCRIPT};
        args.insert(args.end(), epcs.begin(), epcs.end());
        return args;
    }());
    ASSERT_FALSE(run.signalled);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    std::istringstream lines(run.out);
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
        ASSERT_LT(n, epcs.size());
        const auto j = nlohmann::json::parse(line);
        const std::string hex = j.at("hex");
        ASSERT_EQ(hex, epcs[n]);
        SCOPED_TRACE(hex);
        ASSERT_FALSE(j.contains("error")) << j.dump();
        auto d = decodeEpc(hex);
        ASSERT_TRUE(d.ok()) << d.error().describe();
        const auto& parts = j.at("parts");
        const std::string name = j.at("name");
        std::string ours(toString(d->scheme));
        ours = ours.substr(0, ours.find('-'));
        for (char& c : ours) c = char(std::toupper(static_cast<unsigned char>(c)));
        EXPECT_EQ(name, ours);
        EXPECT_EQ(parts.at("Filter").get<int>(), d->filter);
        EXPECT_EQ(parts.at("Partition").get<int>(), d->partition);
        EXPECT_EQ(parts.at("CompanyPrefix").get<std::string>(), d->companyPrefix);
        // node-epc pads references like the TDS except where the TDS gives zero digits, and
        // leaves SSCC serial references unpadded, so references compare as integers; our padding
        // is pinned by the TDS vectors in test_rfid_epc.cpp.
        switch (d->scheme) {
        case EpcScheme::Sgtin96:
            EXPECT_EQ(parts.at("ItemReference").get<std::string>(), d->reference);
            EXPECT_EQ(asInteger(parts.at("SerialNumber")), d->serial);
            break;
        case EpcScheme::Sscc96: EXPECT_EQ(asInteger(parts.at("SerialReference")), stripZeros(d->reference)); break;
        case EpcScheme::Sgln96:
            EXPECT_EQ(asInteger(parts.at("LocationReference")), stripZeros(d->reference));
            EXPECT_EQ(asInteger(parts.at("Extension")), d->serial);
            break;
        case EpcScheme::Grai96:
            EXPECT_EQ(asInteger(parts.at("AssetType")), stripZeros(d->reference));
            EXPECT_EQ(asInteger(parts.at("SerialNumber")), d->serial);
            break;
        case EpcScheme::Giai96: EXPECT_EQ(parts.at("IndividualAssetReference").get<std::string>(), d->reference); break;
        case EpcScheme::Raw: ADD_FAILURE() << "decoded as raw"; break;
        }
        ++n;
    }
    EXPECT_EQ(n, epcs.size());
    EXPECT_GE(n - vectors, 1000u);
}
