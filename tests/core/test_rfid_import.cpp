// Merging reads into tag records, and importReads over real and written files: the importer
// chosen per file, per-file counts, problems with positions, and the merged table written and
// read back through the canonical CSV.
#include "RfidRobotSim.h"
#include "core/rfid/TagImport.h"
#include "core/rfid/TagTableCsv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace scantag::rfid;
namespace fs = std::filesystem;

namespace {

const fs::path kLlrp = fs::path(SCANTAG_SHARED_DATA) / "rfid" / "llrp-captures";
const fs::path kSamples = fs::path(SCANTAG_SOURCE_DIR) / "docs" / "formats" / "samples";

fs::path writeTemp(const std::string& name, const std::string& text) {
    const fs::path p = fs::path(SCANTAG_TEST_TMP) / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

TagReadImporterRegistry builtins() {
    TagReadImporterRegistry reg;
    for (auto& i : builtinTagReadImporters()) EXPECT_TRUE(reg.add(std::move(i)).ok());
    return reg;
}

TagRead read(std::string epc, std::optional<double> rssi, std::optional<int> antenna, std::optional<std::int64_t> t,
             int count = 1) {
    TagRead r;
    r.epc = std::move(epc);
    r.rssiDbm = rssi;
    r.antenna = antenna;
    r.firstUs = t;
    r.count = count;
    return r;
}

} // namespace

TEST(RfidMerge, StrongestRssiItsAntennaTotalCountFirstAndLastSeen) {
    ReadLog a, b;
    a.reads = {read("aaaa", -60, 1, 500), read("bbbb", std::nullopt, 3, 100), read("aaaa", -48.5, 2, 300, 4)};
    b.reads = {read("aaaa", -55, 3, 900), read("bbbb", std::nullopt, 1, 50, 2), read("aaaa", -48.5, 4, 100)};
    b.reads[0].lastUs = 1200;
    std::vector<ReadProblem> problems;
    const auto tags = mergeReads({a, b}, {"a.csv", "b.csv"}, problems);
    EXPECT_TRUE(problems.empty());
    ASSERT_EQ(tags.size(), 2u);
    const TagRecord& t = tags[0];
    EXPECT_EQ(t.epc, "aaaa");
    EXPECT_EQ(t.element, Element::Unknown);
    EXPECT_EQ(t.rssiDbm, -48.5);
    EXPECT_EQ(t.antenna, 2); // the first of the two strongest reads
    EXPECT_EQ(t.readCount, 7);
    EXPECT_EQ(t.firstSeenUs, 100);
    EXPECT_EQ(t.lastSeenUs, 1200);
    EXPECT_FALSE(validateTag(t)) << validateTag(t)->problem;
    const TagRecord& u = tags[1];
    EXPECT_FALSE(u.rssiDbm);
    EXPECT_EQ(u.antenna, 3); // no RSSI anywhere: the first read's antenna
    EXPECT_EQ(u.readCount, 3);
    EXPECT_EQ(u.firstSeenUs, 50);
    EXPECT_EQ(u.lastSeenUs, 100);
}

TEST(RfidMerge, PayloadGivesTheElementAndAConflictingOneIsReported) {
    TagRecord wall;
    wall.element = Element::Wall;
    wall.lengthM = 4;
    wall.heightM = 2.5;
    TagRecord other = wall;
    other.lengthM = 3;
    ReadLog log;
    log.reads = {read("cccc", -70, 1, 10), read("cccc", -65, 2, 20), read("cccc", -80, 1, 30), read("cccc", -66, 1, 40)};
    log.reads[1].payload = wall;
    log.reads[2].payload = other;
    log.reads[2].line = 4;
    log.reads[3].payload = wall;
    std::vector<ReadProblem> problems;
    const auto tags = mergeReads({log}, {"u.csv"}, problems);
    ASSERT_EQ(tags.size(), 1u);
    EXPECT_EQ(tags[0].element, Element::Wall);
    EXPECT_EQ(tags[0].lengthM, 4.0);
    EXPECT_EQ(tags[0].rssiDbm, -65.0);
    EXPECT_EQ(tags[0].antenna, 2);
    EXPECT_EQ(tags[0].readCount, 4);
    EXPECT_EQ(tags[0].firstSeenUs, 10);
    EXPECT_EQ(tags[0].lastSeenUs, 40);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].describe(), "u.csv: line 4: EPC cccc: user memory differs from an earlier read of the same tag; "
                                      "the earlier one is kept");
}

TEST(RfidImport, LlrpCaptureAndUserMemoryLogMergeIntoOneTable) {
    // The user-memory log names the capture's first tag: its element comes from there, its read
    // statistics from both files.
    const fs::path mem = writeTemp("import_mem.csv", "EPC,RSSI,Antenna,Timestamp,UserMemory\n"
                                                     "3005FB63AC1F3841EC880467,-45,3,2013-11-27T20:44:00Z,"
                                                     "5354010017010003050000106800000a8c01ffffffd53f\n"
                                                     "3005FB63AC1F3841EC880467,-45,3,2013-11-27T20:44:00Z,not hex\n");
    const auto reg = builtins();
    double lastProgress = 0;
    scantag::TaskContext ctx;
    ctx.progress = [&](double f) { lastProgress = f; };
    auto r = importReads({kLlrp / "ro_access_report_stream_45msgs.bin", mem, kLlrp / "reader_event_notification_captured.bin"},
                         reg, ctx);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(lastProgress, 1.0);
    ASSERT_EQ(r->files.size(), 3u);
    EXPECT_EQ(r->files[0].importerId, "rfid-llrp");
    EXPECT_EQ(r->files[0].reads, 45u);
    EXPECT_EQ(r->files[1].importerId, "rfid-user-memory-log");
    EXPECT_EQ(r->files[1].reads, 1u);
    EXPECT_EQ(r->files[1].skipped, 1u);
    EXPECT_EQ(r->files[2].reads, 0u);
    ASSERT_EQ(r->problems.size(), 1u);
    EXPECT_NE(r->problems[0].describe().find("import_mem.csv: line 3: "), std::string::npos) << r->problems[0].describe();

    // Expected statistics, straight from the independent decoding of the capture.
    std::map<std::string, std::tuple<double, int, long long, long long, int>> expect; // rssi, antenna, first, last, count
    std::ifstream csv(kLlrp / "ro_access_report_stream_45msgs.decoded.csv");
    std::string line;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
        std::vector<std::string> c;
        std::istringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
        const std::string epc = c[1].empty() ? c[2] : c[1];
        const double rssi = std::stod(c[5]);
        const long long t = std::stoll(c[6]);
        auto [it, fresh] = expect.try_emplace(epc, rssi, std::stoi(c[4]), t, t, 0);
        auto& [best, ant, first, last, count] = it->second;
        if (rssi > best) { best = rssi; ant = std::stoi(c[4]); }
        first = std::min(first, t);
        last = std::max(last, t);
        count += std::stoi(c[7]);
    }
    ASSERT_EQ(r->tags.size(), expect.size());
    for (const TagRecord& t : r->tags) {
        SCOPED_TRACE(t.epc);
        ASSERT_EQ(expect.count(t.epc), 1u);
        auto [best, ant, first, last, count] = expect.at(t.epc);
        if (t.epc == "3005fb63ac1f3841ec880467") {
            EXPECT_EQ(t.element, Element::Wall);
            EXPECT_EQ(t.lengthM, 4.2);
            best = std::max(best, -45.0);
            ant = best == -45.0 ? 3 : ant;
            first = std::min<long long>(first, 1385585040000000);
            count += 1;
        } else {
            EXPECT_EQ(t.element, Element::Unknown);
        }
        EXPECT_EQ(t.rssiDbm, best);
        EXPECT_EQ(t.antenna, ant);
        EXPECT_EQ(t.firstSeenUs, first);
        EXPECT_EQ(t.lastSeenUs, last);
        EXPECT_EQ(t.readCount, count);
    }

    // The merged table round-trips through the canonical CSV (times are not columns).
    const fs::path out = fs::path(SCANTAG_TEST_TMP) / "import_merged.csv";
    ASSERT_TRUE(writeTagTable(out, r->tags).ok());
    auto back = readTagTable(out);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    ASSERT_EQ(back->size(), r->tags.size());
    for (std::size_t i = 0; i < back->size(); ++i) {
        TagRecord expected = r->tags[i];
        expected.firstSeenUs.reset();
        expected.lastSeenUs.reset();
        EXPECT_EQ((*back)[i], expected) << i;
    }
}

TEST(RfidImport, WholeFileFailuresAreErrorsNamingTheFile) {
    const auto reg = builtins();
    auto missing = importReads({fs::path(SCANTAG_TEST_TMP) / "no_such_reads.csv"}, reg);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, scantag::ErrorCode::NotFound);
    const fs::path points = writeTemp("import_points.csv", "x,y,z\n1,2,3\n");
    auto unknown = importReads({points}, reg);
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().code, scantag::ErrorCode::UnsupportedFormat);
    EXPECT_NE(unknown.error().message.find("import_points.csv"), std::string::npos);
    std::stop_source stop;
    stop.request_stop();
    scantag::TaskContext cancelled{stop.get_token(), {}, {}};
    auto c = importReads({kLlrp / "ro_access_report_stream_45msgs.bin"}, reg, cancelled);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().code, scantag::ErrorCode::Cancelled);
}

TEST(RfidImport, RobotTrackGivesPositionsToTagsWithoutOne) {
    const auto run = scantag::testing::simulateRobotRun(11);
    const fs::path reads = writeTemp("import_robot_reads.csv", scantag::testing::readsCsv(run));
    ImportOptions options;
    options.track = RobotTrack{run.poses, run.antennas, scantag::testing::kReaderLagS};
    auto r = importReads({reads}, builtins(), {}, options);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->files[0].importerId, "rfid-reader-csv");
    ASSERT_EQ(r->tags.size(), run.tags.size());
    for (const TagRecord& t : r->tags) {
        ASSERT_TRUE(t.position) << t.epc;
        const auto truth = std::find_if(run.tags.begin(), run.tags.end(), [&](const auto& s) { return s.epc == t.epc; });
        ASSERT_NE(truth, run.tags.end());
        EXPECT_LT((*t.position - truth->position).head<2>().norm(), 0.25) << t.epc;
    }
}

TEST(RfidImport, RegistryChoosesByContentAndListsFormats) {
    const auto reg = builtins();
    EXPECT_EQ(reg.importers().size(), 3u);
    EXPECT_EQ(reg.choose("a.txt", "EPC,RSSI\n")->info().id, "rfid-reader-csv");
    EXPECT_EQ(reg.choose("a.csv", "EPC;UserMemory\n")->info().id, "rfid-user-memory-log");
    EXPECT_EQ(reg.choose("a.dat", std::string("\x04\x3d\x00\x00\x00\x0a\x00\x00\x00\x01", 10))->info().id, "rfid-llrp");
    EXPECT_EQ(reg.choose("a.bin", "hello"), nullptr);
    const std::string filter = reg.fileDialogFilter();
    EXPECT_EQ(filter.rfind("Reader exports (*.csv *.tsv *.txt *.log *.bin *.llrp)", 0), 0u) << filter;
    auto again = builtins();
    EXPECT_FALSE(again.add(makeBuiltinTagReadImporter("rfid-llrp")).ok());
    EXPECT_EQ(makeBuiltinTagReadImporter("nope"), nullptr);
}
