// Damaged, truncated and foreign files: every one gets a clear error naming the file (or, where the
// damage hit bytes nothing reads, loads with every point intact), nothing crashes, and the file is
// never modified.
#include "project_test_asserts.h"
#include "test_project_common.h"

#include "core/project/SourceChecksum.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace scantag;
using namespace scantag::project;
using namespace scantag::project::testing;

namespace {

const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "project-corrupt";

void writeAll(const fs::path& f, const std::string& bytes) {
    fs::create_directories(f.parent_path());
    for (const char* s : {"-wal", "-shm"}) fs::remove(f.string() + s);
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
}

// A small project (two scans, every table) and its bytes, made once.
struct Original {
    fs::path file;
    std::string bytes;
    ProjectContent content;
};
const Original& original() {
    static const Original o = [] {
        fs::create_directories(kTmp);
        Original o;
        o.file = kTmp / "original.stproj";
        for (const char* s : {"", "-wal", "-shm"}) fs::remove(o.file.string() + s);
        o.content = simulatedContent(4, 2.5);
        o.content.scans.resize(1);
        o.content.scans.push_back(std::make_shared<const Scan>(syntheticScan("synthetic", 20000, 9)));
        if (auto st = saveProject(o.file, o.content); !st) throw std::runtime_error(st.error().describe());
        o.bytes = readAll(o.file);
        return o;
    }();
    return o;
}

enum class Outcome { Refused, LoadedIntact };

// Opens `file` as the app would (validate, read-only open, full load) and checks the contract.
Outcome openDamaged(const fs::path& file, const std::string& label) {
    const std::string before = readAll(file);
    Outcome outcome = Outcome::Refused;
    std::string error;
    auto c = loadProject(file);
    if (c) {
        // Nothing checks a flipped byte inside a REAL cell, but points are checksummed: if the
        // load succeeds they must be the original points exactly.
        const auto& o = original().content;
        EXPECT_EQ(c->scans.size(), o.scans.size()) << label;
        for (std::size_t i = 0; i < std::min(c->scans.size(), o.scans.size()); ++i)
            EXPECT_EQ(cloudDifference(c->scans[i]->cloud, o.scans[i]->cloud), "") << label;
        outcome = Outcome::LoadedIntact;
    } else {
        error = c.error().message;
        EXPECT_NE(error.find(file.string()), std::string::npos) << label << ": " << error;
        EXPECT_NE(c.error().code, ErrorCode::Internal) << label << ": " << error;
    }
    // A writable open of the same file must not change it either (it is refused or reads only).
    { auto rw = ProjectStore::open(file, Access::ReadWrite); }
    EXPECT_TRUE(readAll(file) == before) << label << ": file was modified";
    return outcome;
}

// File offsets of the stored point blobs' first bytes, found by searching the file for each blob.
std::vector<std::size_t> blobOffsets(const Original& o) {
    std::vector<std::size_t> at;
    sqlite3* db = nullptr;
    sqlite3_open_v2(o.file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT data FROM scan_chunks", -1, &s, nullptr);
    while (sqlite3_step(s) == SQLITE_ROW) {
        const std::string head(static_cast<const char*>(sqlite3_column_blob(s, 0)), 64);
        const auto pos = o.bytes.find(head);
        if (pos != std::string::npos) at.push_back(pos);
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return at;
}

} // namespace

TEST(ProjectCorrupt, NotSqliteEmptyAndForeignSqliteAreRefusedByName) {
    const auto f = kTmp / "notes.stproj";
    writeAll(f, "This is a text file, not a project.\n");
    auto r = ProjectStore::open(f);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
    EXPECT_NE(r.error().message.find(f.string()), std::string::npos);
    EXPECT_NE(r.error().message.find("not a SQLite database"), std::string::npos) << r.error().message;
    EXPECT_EQ(readAll(f), "This is a text file, not a project.\n");

    writeAll(f, "");
    r = ProjectStore::open(f);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("empty file"), std::string::npos) << r.error().message;

    const auto foreign = kTmp / "foreign.stproj";
    fs::create_directories(kTmp);
    fs::remove(foreign);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(foreign.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE photos(id INTEGER, path TEXT); INSERT INTO photos VALUES(1, 'a.jpg')",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    const std::string before = readAll(foreign);
    r = ProjectStore::open(foreign);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(r.error().message.find("not a ScanTag project"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(foreign.string()), std::string::npos);
    EXPECT_EQ(readAll(foreign), before);

    EXPECT_EQ(ProjectStore::open(kTmp / "missing.stproj").error().code, ErrorCode::NotFound);
    EXPECT_EQ(ProjectStore::open(kTmp).error().code, ErrorCode::IoError);
}

TEST(ProjectCorrupt, NewerSchemaIsRefusedNamingBothVersions) {
    const auto& o = original();
    const auto f = kTmp / "newer.stproj";
    auto bytes = o.bytes;
    bytes[60 + 3] = 7; // user_version, big-endian at offset 60
    writeAll(f, bytes);
    auto r = ProjectStore::open(f);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(r.error().message.find("schema version 7"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("up to " + std::to_string(kSchemaVersion)), std::string::npos);
    EXPECT_EQ(readAll(f), bytes);
}

TEST(ProjectCorrupt, TruncationsAreRefused) {
    const auto& o = original();
    const auto f = kTmp / "truncated.stproj";
    std::vector<std::size_t> lengths{0, 1, 16, 99, 100, 4096, 65535, 65536, 65537};
    for (int k = 1; k < 40; ++k) lengths.push_back(o.bytes.size() * std::size_t(k) / 40);
    lengths.push_back(o.bytes.size() - 65536);
    lengths.push_back(o.bytes.size() - 1);
    int refused = 0;
    for (std::size_t n : lengths) {
        writeAll(f, o.bytes.substr(0, n));
        if (openDamaged(f, "truncated to " + std::to_string(n)) == Outcome::Refused) ++refused;
    }
    // Every truncation cuts pages a table or a chunk needs.
    EXPECT_EQ(refused, int(lengths.size()));
}

TEST(ProjectCorrupt, FlippedBytesNeverCrashNorGiveWrongPoints) {
    const auto& o = original();
    const auto f = kTmp / "flipped.stproj";
    std::mt19937_64 rng(20261213);
    std::vector<std::size_t> positions;
    for (std::size_t p = 0; p < 100; ++p) positions.push_back(p); // the whole SQLite header
    for (int k = 0; k < 150; ++k) positions.push_back(std::size_t(rng() % o.bytes.size()));
    int refused = 0, intact = 0;
    for (std::size_t p : positions) {
        auto bytes = o.bytes;
        bytes[p] = char(bytes[p] ^ (1 << (rng() % 8)));
        writeAll(f, bytes);
        (openDamaged(f, "byte " + std::to_string(p) + " flipped") == Outcome::Refused ? refused : intact)++;
    }
    EXPECT_GT(refused, 10);
    EXPECT_GT(intact, 10); // most of the file is free space and unused header bytes
}

TEST(ProjectCorrupt, DamageInsidePointBlobsIsReportedAsABadChecksum) {
    const auto& o = original();
    const auto offsets = blobOffsets(o);
    ASSERT_GE(offsets.size(), 3u);
    const auto f = kTmp / "blob.stproj";
    for (std::size_t at : offsets)
        for (std::size_t delta : {0, 5, 40, 300}) {
            auto bytes = o.bytes;
            bytes[at + delta] = char(bytes[at + delta] ^ 0x10);
            writeAll(f, bytes);
            auto r = loadProject(f);
            ASSERT_FALSE(r) << "blob at " << at << " + " << delta;
            EXPECT_EQ(r.error().code, ErrorCode::MalformedFile);
            EXPECT_NE(r.error().message.find("compressed data"), std::string::npos) << r.error().message;
            EXPECT_NE(r.error().message.find("chunk"), std::string::npos) << r.error().message;
            EXPECT_EQ(readAll(f), bytes);
        }
}

TEST(ProjectCorrupt, InconsistentChunkTableIsRefusedBeforeAllocating) {
    const auto& o = original();
    const auto f = kTmp / "chunks.stproj";
    const char* edits[] = {
        "UPDATE scans SET point_count = 2000000000 WHERE name = 'synthetic'",
        "UPDATE scans SET point_count = -5",
        "UPDATE scan_chunks SET element_count = element_count + 1 WHERE field = 'xyz'",
        "DELETE FROM scan_chunks WHERE field = 'intensity'",
        "UPDATE scan_chunks SET codec = 'lzma'",
        "UPDATE scan_chunks SET chunk = 4 WHERE field = 'rgb'",
        "UPDATE scans SET fields = 'xyz,colour'",
        "UPDATE scans SET grid_rows = 3, grid_cols = 0",
        "UPDATE scans SET chunk_points = 0",
        "UPDATE scans SET world_from_scan = zeroblob(128)",
        "UPDATE scans SET cloud_origin = x'00'",
        "UPDATE scan_chunks SET data = substr(data, 1, length(data) - 9) WHERE field = 'normals'",
        "UPDATE tags SET element = 'spaceship' WHERE seq = 0",
        "UPDATE tags SET length_m = -1 WHERE seq = 0",
        "UPDATE elements SET json = '{broken'",
        "UPDATE review_decisions SET decision = 'maybe'",
    };
    for (const char* sql : edits) {
        fs::remove(f.string() + "-wal");
        writeAll(f, o.bytes);
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open(f.c_str(), &db), SQLITE_OK);
        // CHECK constraints would stop the last edit; a damaged or hand-edited file has no such luck.
        sqlite3_exec(db, "PRAGMA ignore_check_constraints = ON", nullptr, nullptr, nullptr);
        char* err = nullptr;
        ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, &err), SQLITE_OK) << sql << ": " << (err ? err : "");
        sqlite3_close(db);
        auto r = loadProject(f);
        ASSERT_FALSE(r) << sql;
        EXPECT_EQ(r.error().code, ErrorCode::MalformedFile) << sql << ": " << r.error().message;
        EXPECT_NE(r.error().message.find(f.string()), std::string::npos) << sql << ": " << r.error().message;
    }
}
