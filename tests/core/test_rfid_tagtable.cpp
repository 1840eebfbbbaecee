// The canonical tag table: lossless round trip, the simulator's output, and the errors a
// surveyor's hand-made table can contain, each naming the line and column.
#include "core/rfid/EpcDecoder.h"
#include "core/rfid/TagTableCsv.h"
#include "core/sim/SceneGenerator.h"
#include "core/sim/SimulationOutputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

using namespace scantag::rfid;

namespace {

const std::string kHeader(kTagTableHeader);

TagRecord wall() {
    TagRecord t;
    t.epc = "3034257bf400004000000001";
    t.element = Element::Wall;
    t.lengthM = 4.2;
    t.heightM = 2.7;
    t.openings = 1;
    t.colour = Rgb{255, 255, 255};
    t.position = Eigen::Vector3d(2.1, 0.0, 1.2);
    t.label = "W1";
    t.rssiDbm = -51.5;
    t.antenna = 2;
    t.readCount = 17;
    return t;
}

// The row error for a one-row table, or "" if it parsed.
std::string rowError(const std::string& row) {
    auto r = parseTagTable(kHeader + "\n" + row + "\n", "t.csv");
    return r.ok() ? std::string() : r.error().message;
}

} // namespace

TEST(RfidTagTable, HeaderMatchesTheSimulatorsAndTheCliContract) {
    EXPECT_EQ(kHeader, std::string(scantag::sim::kTagsCsvHeader));
}

TEST(RfidTagTable, SimulatorTagsCsvReadsWithoutErrorForSeveralScenes) {
    int scenes = 0;
    for (std::uint64_t seed : {1u, 2u, 3u, 7u}) {
        for (auto layout : {scantag::sim::RoomLayout::Rectangular, scantag::sim::RoomLayout::LShaped}) {
            scantag::sim::SceneOptions o;
            o.seed = seed;
            o.layout = layout;
            auto scene = scantag::sim::makeScene(o);
            if (!scene) continue; // Degenerate seeds are the simulator's business
            const std::string csv = scantag::sim::tagsCsv(*scene);
            auto tags = parseTagTable(csv, "sim-tags.csv");
            ASSERT_TRUE(tags.ok()) << "seed " << seed << ": " << tags.error().describe();
            ASSERT_EQ(tags->size(), scene->tags.size());
            for (std::size_t i = 0; i < tags->size(); ++i) {
                const auto& got = (*tags)[i];
                const auto& want = scene->tags[i];
                EXPECT_EQ(got.epc, want.epc);
                EXPECT_EQ(toString(got.element), want.element);
                EXPECT_EQ(toString(got.kind), want.kind);
                EXPECT_EQ(got.label, want.label);
                ASSERT_TRUE(got.position.has_value());
                // tags.csv positions are in scan 0's frame (the UCS), not the room frame.
                const Eigen::Vector3d ucs = scene->scanners.front().worldFromScan.inverse() * want.position;
                EXPECT_NEAR((*got.position - ucs).norm(), 0.0, 1e-3);
                auto epc = decodeEpc(got.epc);
                ASSERT_TRUE(epc.ok());
                EXPECT_EQ(epc->scheme, EpcScheme::Sgtin96);
            }
            // And our own writer reproduces what we read.
            auto again = formatTagTable(*tags);
            ASSERT_TRUE(again.ok()) << again.error().describe();
            auto reread = parseTagTable(*again, "rewritten");
            ASSERT_TRUE(reread.ok()) << reread.error().describe();
            EXPECT_EQ(*reread, *tags);
            ++scenes;
        }
    }
    EXPECT_GE(scenes, 6);
}

TEST(RfidTagTable, RoundTripIsLosslessForAwkwardNumbersAndLabels) {
    std::vector<TagRecord> tags;
    TagRecord a = wall();
    a.lengthM = 0.1 + 0.2; // 0.30000000000000004
    a.heightM = 1e-300;
    a.position = Eigen::Vector3d(-0.0, 1.0 / 3.0, -123456.789012345);
    a.label = "Wall \"north\", by the door";
    a.rssiDbm = -0.0;
    tags.push_back(a);
    TagRecord b;
    b.epc = "E2801160600002054CC2F4A1"; // written lowercase, documented
    b.element = Element::Opening;
    b.kind = Kind::Closet;
    b.widthM = 0.8;
    b.heightM = 2.0;
    b.label = "  padded  ";
    tags.push_back(b);
    TagRecord c;
    c.epc = "3034257bf400024000000009";
    c.element = Element::Molding;
    c.kind = Kind::WallMolding;
    c.lengthM = 3.75;
    c.depthM = 0.012;
    c.label = "señal ✓";
    tags.push_back(c);

    auto text = formatTagTable(tags);
    ASSERT_TRUE(text.ok()) << text.error().describe();
    auto back = parseTagTable(*text, "mem");
    ASSERT_TRUE(back.ok()) << back.error().describe();
    tags[1].epc = "e2801160600002054cc2f4a1";
    ASSERT_EQ(back->size(), 3u);
    EXPECT_EQ((*back)[0], tags[0]);
    EXPECT_EQ((*back)[1], tags[1]);
    EXPECT_EQ((*back)[2], tags[2]);
    EXPECT_TRUE(std::signbit((*back)[0].position->x()));
    EXPECT_NE(text->find("\"Wall \"\"north\"\", by the door\""), std::string::npos) << *text;
    EXPECT_NE(text->find(",molding,wall,3.75,,,0.012,"), std::string::npos) << *text;
}

TEST(RfidTagTable, RandomRecordsRoundTripThroughAFile) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> dim(1e-3, 50.0), pos(-100, 100);
    std::vector<TagRecord> tags;
    for (int i = 0; i < 300; ++i) {
        TagRecord t;
        t.epc = "3034257bf4" + std::to_string(10000000000000ull + std::uint64_t(i)).substr(0, 14);
        t.element = Element(1 + i % kElementCount);
        const ElementRule& rule = elementRule(t.element);
        if (!rule.kinds.empty() && (rule.kindRequired || i % 2)) t.kind = rule.kinds[std::size_t(i) % rule.kinds.size()];
        for (int f = 0; f < kFieldCount; ++f) {
            if (!rule.required[std::size_t(f)] && !(rule.allowed[std::size_t(f)] && rng() % 2)) continue;
            if (Field(f) == Field::Openings) t.openings = int(rng() % 5);
            else t.dimension(Field(f)) = dim(rng);
        }
        if (rng() % 2) t.colour = Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
        if (rng() % 2) t.position = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
        if (rng() % 2) t.rssiDbm = -30 - dim(rng);
        if (rng() % 2) t.antenna = 1 + int(rng() % 4);
        if (rng() % 2) t.readCount = 1 + int(rng() % 1000);
        if (rng() % 2) t.label = "L," + std::to_string(i) + "\"";
        tags.push_back(t);
    }
    const auto file = std::filesystem::path(SCANTAG_TEST_TMP) / "rfid_random_tags.csv";
    ASSERT_TRUE(writeTagTable(file, tags).ok());
    auto back = readTagTable(file);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    ASSERT_EQ(back->size(), tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) EXPECT_EQ((*back)[i], tags[i]) << "record " << i;
}

TEST(RfidTagTable, AcceptsBomCrlfAndBlankLines) {
    const std::string text = "\xEF\xBB\xBF" + kHeader + "\r\n\r\n" +
                             "3034257bf400004000000001,wall,,4.2,,2.7,,,,,,1,#FFFFFF,1,2,3,W1,-50,1,3\r\n";
    auto r = parseTagTable(text, "crlf.csv");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->size(), 1u);
    EXPECT_EQ((*r)[0].colour, (Rgb{255, 255, 255}));
}

TEST(RfidTagTable, ErrorsNameFileLineColumnAndProblem) {
    // A wall without a height: column 6 is height_m.
    EXPECT_EQ(rowError("aa00,wall,,4.2,,,,,,,,,,,,,,,,"), "tag table: t.csv: line 2, column 6 (height_m): wall needs height_m");
    // A field that does not apply: area on a wall (column 8).
    EXPECT_EQ(rowError("aa00,wall,,4.2,,2.7,,3,,,,,,,,,,,,"),
              "tag table: t.csv: line 2, column 8 (area_m2): area_m2 does not apply to wall");
    // An opening needs a kind in its set.
    EXPECT_NE(rowError("aa00,opening,,,0.9,2.0,,,,,,,,,,,,,,").find("column 3 (kind): opening needs a kind"), std::string::npos);
    EXPECT_NE(rowError("aa00,opening,cylinder,,0.9,2.0,,,,,,,,,,,,,,").find("expected door|window|closet|hole"),
              std::string::npos);
    EXPECT_NE(rowError("aa00,table,door,,,0.7,,1.2,,,,,,,,,,,,").find("it takes no kind"), std::string::npos);
    EXPECT_NE(rowError("aa00,stool,,,,,,,,,,,,,,,,,,").find("column 2 (element)"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,,#fff,,,,,,,").find("column 13 (colour)"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,abc,,,,,,,,,,,,,,").find("column 6 (height_m): 'abc' is not a number"),
              std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,-2.7,,,,,,,,,,,,,,").find("must be a finite number > 0"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,,,1,,3,,,,").find("column 15 (y)"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,,,,,,,,0,").find("column 19 (antenna): must be >= 1"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,1.5,,,,,,,,").find("column 12 (openings)"), std::string::npos);
    EXPECT_NE(rowError(",wall,,4.2,,2.7,,,,,,,,,,,,,,").find("column 1 (epc): every tag needs an EPC"), std::string::npos);
    EXPECT_NE(rowError("aa0,wall,,4.2,,2.7,,,,,,,,,,,,,,").find("16-bit words"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,").find("line 2: expected 20 cells, found 11"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,,,,,,\"W1,,,").find("unterminated quoted cell"), std::string::npos);
    EXPECT_NE(rowError("aa00,wall,,4.2,,2.7,,,,,,,,,,,\"W1\"x,,,").find("column 17: text after the closing quote"),
              std::string::npos);

    auto dup = parseTagTable(kHeader + "\naa00,floor,,,,,,20,,,,,,,,,,,,\nAA00,ceiling,,,,,,20,,,,,,,,,,,,\n", "d.csv");
    ASSERT_FALSE(dup.ok());
    EXPECT_EQ(dup.error().message, "tag table: d.csv: line 3, column 1 (epc): EPC aa00 already used on line 2");

    auto header = parseTagTable("epc,element\n", "h.csv");
    ASSERT_FALSE(header.ok());
    EXPECT_NE(header.error().message.find("h.csv: line 1: header is not the canonical tag header"), std::string::npos);
    EXPECT_FALSE(parseTagTable("", "e.csv").ok());

    auto missing = readTagTable("/nonexistent/dir/tags.csv");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, scantag::ErrorCode::NotFound);
}

TEST(RfidTagTable, WriterRefusesInvalidRecords) {
    TagRecord t = wall();
    t.heightM.reset();
    std::vector<TagRecord> v{t};
    auto r = formatTagTable(v);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("height_m: wall needs height_m"), std::string::npos) << r.error().message;
    v[0] = wall();
    v[0].label = "two\nlines";
    EXPECT_FALSE(formatTagTable(v).ok());
    v[0] = wall();
    v[0].label = std::string("\xC0\xAF"); // overlong '/'
    EXPECT_FALSE(formatTagTable(v).ok());
}

TEST(RfidTagTable, Utf8Validator) {
    EXPECT_TRUE(isValidUtf8("plain"));
    EXPECT_TRUE(isValidUtf8("\xE2\x9C\x93"));         // ✓
    EXPECT_TRUE(isValidUtf8("\xF0\x9F\x98\x80"));     // 😀
    EXPECT_FALSE(isValidUtf8("\xE2\x9C"));            // truncated
    EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));        // surrogate
    EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));    // > U+10FFFF
    EXPECT_FALSE(isValidUtf8("\x80"));
}

TEST(RfidTagTable, AnEmptyElementIsAnUnknownElementWithReadMetadataOnly) {
    // A tag read without its user memory (an inventory item): EPC, position, label, read data.
    const std::string row = "3039606000000000000000aa,,,,,,,,,,,,,3.45,-0.98,1.5,jacket 42,-61,3,5";
    auto r = parseTagTable(kHeader + "\n" + row + "\n", "u.csv");
    ASSERT_TRUE(r.ok()) << r.error().describe();
    ASSERT_EQ(r->size(), 1u);
    const TagRecord& t = (*r)[0];
    EXPECT_EQ(t.element, Element::Unknown);
    EXPECT_EQ(t.label, "jacket 42");
    EXPECT_EQ(t.readCount, 5);
    auto text = formatTagTable(*r);
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, kHeader + "\n" + row + "\n");
    // It takes neither kind nor dimensions.
    EXPECT_NE(rowError("aa00,,door,,,,,,,,,,,,,,,,,").find("column 3 (kind): 'door' is not a kind of an unknown element"),
              std::string::npos);
    EXPECT_NE(rowError("aa00,,,4.2,,,,,,,,,,,,,,,,").find("column 4 (length_m): length_m does not apply to an unknown element"),
              std::string::npos);
    EXPECT_EQ(parseElement(""), Element::Unknown);
    EXPECT_EQ(toString(Element::Unknown), "");
}
