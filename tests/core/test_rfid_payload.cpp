// The user-memory payload: exact layout of a known record, round trip with the documented
// rounding over many random records, and every rejection reason.
#include "core/rfid/Crc16.h"
#include "core/rfid/HexBytes.h"
#include "core/rfid/TagPayload.h"

#include <gtest/gtest.h>

#include <random>

using namespace scantag::rfid;

namespace {

TagRecord wall() {
    TagRecord t;
    t.element = Element::Wall;
    t.lengthM = 4.2;
    t.heightM = 2.7;
    t.openings = 1;
    t.colour = Rgb{255, 255, 255};
    return t;
}

std::vector<std::uint8_t> encodeOrDie(const TagRecord& t) {
    auto r = encodeTagPayload(t);
    if (!r) throw std::runtime_error(r.error().describe());
    return *r;
}

void fixCrc(std::vector<std::uint8_t>& b) {
    const std::size_t n = (std::size_t(b[3]) << 8) | b[4];
    const auto crc = crc16Ccitt(std::span(b).first(n - 2));
    b[n - 2] = std::uint8_t(crc >> 8);
    b[n - 1] = std::uint8_t(crc);
}

std::string decodeError(const std::vector<std::uint8_t>& b) {
    auto r = decodeTagPayload(b);
    return r.ok() ? std::string() : r.error().message;
}

// A random record that validates, with values in the payload's ranges.
TagRecord randomRecord(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> len(0.0005, 4000.0), area(0.00005, 4000.0), vol(0.0000005, 4000.0),
        pos(-2000.0, 2000.0);
    TagRecord t;
    t.element = Element(1 + rng() % kElementCount);
    const ElementRule& rule = elementRule(t.element);
    if (!rule.kinds.empty() && (rule.kindRequired || rng() % 2)) t.kind = rule.kinds[rng() % rule.kinds.size()];
    for (int f = 0; f < kFieldCount; ++f) {
        if (!rule.required[std::size_t(f)] && !(rule.allowed[std::size_t(f)] && rng() % 2)) continue;
        const Field field = Field(f);
        if (field == Field::Openings) t.openings = int(rng() % 256);
        else if (field == Field::AreaM2) t.areaM2 = area(rng);
        else if (field == Field::VolumeM3) t.volumeM3 = vol(rng);
        else t.dimension(field) = len(rng);
    }
    if (rng() % 2) t.colour = Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
    if (rng() % 2) t.position = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
    if (rng() % 3) {
        static const std::string pieces[] = {"W", "1", "é", "✓", " ", ",", "\"", "漢"};
        const int n = int(rng() % 40);
        for (int i = 0; i < n && t.label.size() + 3 <= kMaxLabelBytes; ++i) t.label += pieces[rng() % 8];
    }
    return t;
}

TagRecord quantised(TagRecord t) {
    for (int f = 0; f < kFieldCount - 1; ++f)
        if (auto& v = t.dimension(Field(f))) v = quantiseDimension(Field(f), *v);
    if (t.position)
        for (int k = 0; k < 3; ++k) (*t.position)[k] = quantisePositionM((*t.position)[k]);
    return t;
}

} // namespace

TEST(RfidPayload, Crc16CheckValue) {
    const std::string s = "123456789";
    EXPECT_EQ(crc16Ccitt(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())), 0x29B1);
}

TEST(RfidPayload, KnownRecordHasTheDocumentedBytes) {
    // docs/formats/tag-payload.md, "Example".
    const auto b = encodeOrDie(wall());
    const std::string hex = toHexString(b);
    EXPECT_EQ(hex.substr(0, 18), "5354010017010003" "05"); // magic, v1, length 23, wall, no kind, mask 0x0305
    EXPECT_EQ(hex.substr(18, 16), "0000106800000a8c");      // 4200 mm, 2700 mm
    EXPECT_EQ(hex.substr(34, 12), "01ffffffd53f");           // 1 opening, white, CRC
    EXPECT_EQ(b.size(), 23u);
    auto back = decodeTagPayload(b);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(*back, wall());
}

TEST(RfidPayload, ReadMetadataAndEpcAreNotStored) {
    TagRecord t = wall();
    t.epc = "3034257bf400004000000001";
    t.rssiDbm = -50;
    t.antenna = 3;
    t.readCount = 9;
    auto back = decodeTagPayload(encodeOrDie(t));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, wall());
}

TEST(RfidPayload, PropertyRandomValidRecordsRoundTripToTheirRoundedValues) {
    std::mt19937_64 rng(2012);
    int withLabel = 0;
    for (int i = 0; i < 5000; ++i) {
        const TagRecord t = randomRecord(rng);
        auto enc = encodeTagPayload(t);
        ASSERT_TRUE(enc.ok()) << "record " << i << ": " << enc.error().describe();
        ASSERT_LE(enc->size(), kPayloadMaxBytes);
        auto dec = decodeTagPayload(*enc);
        ASSERT_TRUE(dec.ok()) << "record " << i << ": " << dec.error().describe();
        ASSERT_EQ(*dec, quantised(t)) << "record " << i;
        // Encoding the decoded record is a fixed point.
        auto again = encodeTagPayload(*dec);
        ASSERT_TRUE(again.ok());
        ASSERT_EQ(*again, *enc);
        withLabel += !t.label.empty();
    }
    EXPECT_GT(withLabel, 1000);
}

TEST(RfidPayload, RoundingIsToWholeUnits) {
    TagRecord t = wall();
    t.lengthM = 4.2004;  // -> 4200 mm
    t.heightM = 2.7005;  // half away from zero -> 2701 mm
    auto back = decodeTagPayload(encodeOrDie(t));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back->lengthM, 4.2);
    EXPECT_EQ(*back->heightM, 2.701);
    TagRecord s;
    s.element = Element::Sofa;
    s.areaM2 = 1.23456;   // 12346 cm²
    s.volumeM3 = 0.7654321; // 765432 cm³
    auto sb = decodeTagPayload(encodeOrDie(s));
    ASSERT_TRUE(sb.ok());
    EXPECT_EQ(*sb->areaM2, 1.2346);
    EXPECT_EQ(*sb->volumeM3, 0.765432);
}

TEST(RfidPayload, EncoderRejectsValuesOutsideTheFields) {
    TagRecord t = wall();
    t.lengthM = 0.0004; // rounds to 0 mm
    auto r = encodeTagPayload(t);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("length_m"), std::string::npos) << r.error().message;
    t = wall();
    t.lengthM = 5e6; // 5e9 mm > 2^32-1
    EXPECT_FALSE(encodeTagPayload(t).ok());
    t = wall();
    t.openings = 256;
    EXPECT_FALSE(encodeTagPayload(t).ok());
    t = wall();
    t.position = Eigen::Vector3d(0, 3e6, 0);
    EXPECT_FALSE(encodeTagPayload(t).ok());
    t = wall();
    t.heightM.reset();
    r = encodeTagPayload(t);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("wall needs height_m"), std::string::npos);
    t = wall();
    t.label = std::string(kMaxLabelBytes + 1, 'x');
    EXPECT_FALSE(encodeTagPayload(t).ok());
    // An unknown element (a tag read without its user memory) has no payload code.
    TagRecord unknown;
    unknown.element = Element::Unknown;
    unknown.label = "item";
    r = encodeTagPayload(unknown);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("a payload needs a known element"), std::string::npos) << r.error().message;
}

TEST(RfidPayload, DecoderRejectsDamageWithAReason) {
    const auto good = encodeOrDie(wall());

    auto b = good;
    b.pop_back();
    EXPECT_NE(decodeError(b).find("truncated: declares 23 bytes, got 22"), std::string::npos) << decodeError(b);
    EXPECT_NE(decodeError(std::vector<std::uint8_t>(good.begin(), good.begin() + 5)).find("truncated"), std::string::npos);
    EXPECT_NE(decodeError(std::vector<std::uint8_t>(513, 0)).find("oversize: 513 bytes"), std::string::npos);

    b = good;
    b[0] = 'X';
    EXPECT_NE(decodeError(b).find("bad magic"), std::string::npos);
    b = good;
    b[2] = 2;
    EXPECT_NE(decodeError(b).find("unsupported version 2"), std::string::npos);
    b = good;
    b[10] ^= 0x01;
    EXPECT_NE(decodeError(b).find("CRC mismatch"), std::string::npos);

    // Every single-bit flip is caught (CRC-16 detects all 1-bit errors).
    for (std::size_t i = 0; i < good.size() * 8; ++i) {
        b = good;
        b[i / 8] ^= std::uint8_t(1u << (i % 8));
        EXPECT_FALSE(decodeTagPayload(b).ok()) << "bit " << i;
    }

    // Zero padding after the payload is fine; anything else is not.
    b = good;
    b.resize(64, 0);
    EXPECT_TRUE(decodeTagPayload(b).ok());
    b[40] = 1;
    EXPECT_NE(decodeError(b).find("not zero padding"), std::string::npos);

    // Well-formed CRC over bad content: each reason named.
    b = good;
    b[5] = 11;
    fixCrc(b);
    EXPECT_NE(decodeError(b).find("unknown element code 11"), std::string::npos);
    b = good;
    b[6] = 10;
    fixCrc(b);
    EXPECT_NE(decodeError(b).find("unknown kind code 10"), std::string::npos);
    b = good;
    b[6] = std::uint8_t(Kind::Door);
    fixCrc(b);
    EXPECT_NE(decodeError(b).find("kind"), std::string::npos);
    b = good;
    b[7] |= 0x10;
    fixCrc(b);
    EXPECT_NE(decodeError(b).find("unknown field bits"), std::string::npos);
    b = good;
    b[8] = 0x01 | 0x04 | 0x08; // claims depth_m too: the fields no longer line up
    fixCrc(b);
    EXPECT_FALSE(decodeTagPayload(b).ok());
    b = good;
    b[8] = 0x01; // drops height: the bytes left over are reported
    b[7] = 0x03;
    fixCrc(b);
    EXPECT_FALSE(decodeTagPayload(b).ok());
    b = good;
    b[9] = b[10] = b[11] = b[12] = 0; // length 0 mm
    fixCrc(b);
    EXPECT_NE(decodeError(b).find("length_m: 0 mm"), std::string::npos) << decodeError(b);
    b = good;
    b[3] = 0;
    b[4] = 5;
    EXPECT_NE(decodeError(b).find("declared length 5"), std::string::npos);
}

TEST(RfidPayload, HexParsing) {
    auto b = parseHexBytes("0x53:54 01-ff", "payload");
    ASSERT_TRUE(b.ok()) << b.error().describe();
    EXPECT_EQ(*b, (std::vector<std::uint8_t>{0x53, 0x54, 0x01, 0xff}));
    EXPECT_FALSE(parseHexBytes("535", "payload").ok());
    EXPECT_FALSE(parseHexBytes("", "payload").ok());
    auto bad = parseHexBytes("53zz", "payload");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "payload: character 3 ('z') is not a hex digit");
}
