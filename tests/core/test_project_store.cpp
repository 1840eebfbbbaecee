// ProjectStore: round trips of every table and of the points (bit-exact), the incremental API,
// transactions, cancellation, migrations and the checksums it relies on.
#include "project_test_asserts.h"
#include "test_project_common.h"

#include "core/project/PointCodec.h"
#include "core/project/ProjectSchema.h"
#include "core/project/SourceChecksum.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace scantag;
using namespace scantag::project;
using namespace scantag::project::testing;

namespace {

const fs::path kTmp = fs::path(SCANTAG_TEST_TMP) / "project";

fs::path freshFile(const std::string& name) {
    fs::create_directories(kTmp);
    const fs::path f = kTmp / name;
    for (const char* s : {"", "-wal", "-shm", ".creating"}) fs::remove(f.string() + s);
    return f;
}

const ProjectContent& simulated() {
    static const ProjectContent c = [] {
        auto c = simulatedContent(3, 1.0);
        c.scans.push_back(std::make_shared<const Scan>(syntheticScan("synthetic_all_fields", 3 * kChunkPoints / 2 + 17, 5)));
        auto empty = std::make_shared<Scan>();
        empty->name = "empty";
        c.scans.push_back(empty);
        return c;
    }();
    return c;
}

void rawSql(const fs::path& file, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
    const std::string msg = err ? err : "";
    sqlite3_free(err);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << msg;
}

} // namespace

TEST(ProjectChecksum, Xxh64KnownVectorsAndZstdAgrees) {
    EXPECT_EQ(xxh64("", 0), 0xEF46DB3751D8E999ULL);
    EXPECT_EQ(xxh64("a", 1), 0xD24EC4F1A98C6E5BULL);
    EXPECT_EQ(xxh64("abc", 3), 0x44BC2CF5AD770999ULL);
    // zstd stores the low 32 bits of XXH64(content) at the end of a checksummed frame: an
    // independent implementation to check every code path (stripes, 8/4/1-byte tails) against.
    std::string data(1000, '\0');
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = char((i * 131) ^ (i >> 3));
    for (std::size_t n : {0, 1, 3, 4, 7, 8, 31, 32, 33, 63, 64, 100, 999, 1000}) {
        ZSTD_CCtx* c = ZSTD_createCCtx();
        ZSTD_CCtx_setParameter(c, ZSTD_c_checksumFlag, 1);
        std::string frame(ZSTD_compressBound(n), '\0');
        const std::size_t w = ZSTD_compress2(c, frame.data(), frame.size(), data.data(), n);
        ZSTD_freeCCtx(c);
        ASSERT_FALSE(ZSTD_isError(w));
        std::uint32_t stored;
        std::memcpy(&stored, frame.data() + w - 4, 4);
        EXPECT_EQ(stored, std::uint32_t(xxh64(data.data(), n))) << n;
    }
}

TEST(ProjectChecksum, FileChecksumStreamsAndNamesMissingFiles) {
    const fs::path f = freshFile("checksum.bin");
    std::string data(5 * 1024 * 1024 + 11, 'x');
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = char(i % 251);
    std::ofstream(f, std::ios::binary) << data;
    char expect[32];
    std::snprintf(expect, sizeof expect, "xxh64:%016llx", (unsigned long long)xxh64(data.data(), data.size()));
    EXPECT_EQ(orThrow(checksumFile(f)), expect);
    auto missing = checksumFile(kTmp / "nope.ptx");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
    EXPECT_NE(missing.error().message.find("nope.ptx"), std::string::npos);
}

TEST(ProjectCodec, EveryTransformRoundTripsAndDamageIsCaught) {
    std::vector<std::int32_t> grid(100000);
    for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = (i % 13 == 0) ? -1 : std::int32_t(i * 3 - 7);
    detail::ByteBuffer encoded;
    detail::encodeChunk(grid.data(), grid.size(), 4, detail::Transform::DeltaShuffle, encoded);
    const std::vector<std::uint8_t> blob(encoded.data.get(), encoded.data.get() + encoded.size);
    EXPECT_LT(blob.size(), grid.size() * 4 / 20); // mostly constant differences compress far
    std::vector<std::int32_t> back(grid.size());
    ASSERT_TRUE(isOk(detail::decodeChunk(blob, back.data(), back.size(), 4, detail::Transform::DeltaShuffle, "grid")));
    EXPECT_EQ(back, grid);
    auto bad = blob;
    bad[bad.size() / 2] ^= 0x40;
    auto st = detail::decodeChunk(bad, back.data(), back.size(), 4, detail::Transform::DeltaShuffle, "scan 'a', field grid");
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("scan 'a', field grid"), std::string::npos) << st.error().message;
    st = detail::decodeChunk(blob, back.data(), back.size() - 1, 4, detail::Transform::DeltaShuffle, "g");
    EXPECT_FALSE(st); // a chunk table that disagrees with the frame is refused before decoding
}

TEST(ProjectRoundTrip, EveryTableAndEveryPointBitExact) {
    const fs::path f = freshFile("roundtrip.stproj");
    const auto& c = simulated();
    ASSERT_GE(c.scans.size(), 4u);
    ASSERT_TRUE(c.scans[0]->cloud.isOrganised());
    ASSERT_TRUE(c.scans[0]->cloud.hasIntensity());
    ASSERT_GT(c.tags.size(), 5u);
    ASSERT_TRUE(isOk(saveProject(f, c)));
    auto back = loadProject(f);
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(contentDifference(c, *back), "");

    auto store = orThrow(ProjectStore::open(f, Access::ReadOnly));
    EXPECT_EQ(store->schemaVersion(), kSchemaVersion);
    const auto s = orThrow(store->summary());
    EXPECT_EQ(s.scans, c.scans.size());
    std::uint64_t points = 0;
    for (const auto& sc : c.scans) points += sc->cloud.size();
    EXPECT_EQ(s.points, points);
    EXPECT_EQ(s.tags, c.tags.size());
    EXPECT_EQ(s.picks, c.picks.size());
    EXPECT_EQ(s.elementsByType.at("wall"), 2u);
    EXPECT_EQ(s.elementsByType.at("opening"), 1u);
    EXPECT_EQ(s.objectsByType.at("table"), 1u);
    EXPECT_EQ(s.undoCheckpoints, 2u);
    EXPECT_GT(s.pointBytes, 0u);
    const auto infos = orThrow(store->scans());
    EXPECT_EQ(infos[0].sourceChecksum, c.sourceChecksums.at(c.scans[0]->name));
    EXPECT_EQ(infos[0].fields.front(), "xyz");
    EXPECT_EQ(infos[0].fields[1], "intensity");
    EXPECT_EQ(infos[0].fields.back(), "grid");
    EXPECT_EQ(infos[infos.size() - 2].fields, (std::vector<std::string>{"xyz", "intensity", "rgb", "normals"}));
    EXPECT_EQ(infos.back().pointCount, 0u);
    // Read-only means read-only.
    auto w = store->setMetadata("x", "y");
    ASSERT_FALSE(w);
    EXPECT_NE(w.error().message.find("read-only"), std::string::npos);
}

TEST(ProjectRoundTrip, SecondSaveReplacesEverythingAndKeepsScanOrder) {
    const fs::path f = freshFile("resave.stproj");
    auto c = simulated();
    ASSERT_TRUE(isOk(saveProject(f, c)));
    std::swap(c.scans[0], c.scans[1]);
    c.sourceChecksums.erase(c.scans[2]->name);
    c.scans.erase(c.scans.begin() + 2);
    c.tags.pop_back();
    c.tags[0].label = "relabelled";
    c.metadata.erase("operator");
    c.undoCheckpoints.push_back({7, "Accept table 10", "abc"});
    c.reviewDecisions[0].decision = Decision::Pending;
    ASSERT_TRUE(isOk(saveProject(f, c)));
    auto back = orThrow(loadProject(f));
    EXPECT_EQ(contentDifference(c, back), "");
}

namespace {
// The rowids of every stored point chunk: a chunk rewritten gets a new one.
std::string chunkIds(const fs::path& file) {
    sqlite3* db = nullptr;
    std::string ids;
    if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt* q = nullptr;
        sqlite3_prepare_v2(db, "SELECT id FROM scan_chunks ORDER BY id", -1, &q, nullptr);
        while (sqlite3_step(q) == SQLITE_ROW) ids += std::to_string(sqlite3_column_int64(q, 0)) + ",";
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return ids;
}
} // namespace

TEST(ProjectIncremental, UnchangedPointsAreNotRewrittenAndPoseOverridesAreStored) {
    const fs::path f = freshFile("unchanged.stproj");
    ProjectContent c;
    c.scans = {std::make_shared<const Scan>(syntheticScan("a", 3000, 1)),
               std::make_shared<const Scan>(syntheticScan("b", 4000, 2))};
    ASSERT_TRUE(isOk(saveProject(f, c)));
    const std::string before = chunkIds(f);
    ASSERT_FALSE(before.empty());

    // Same points, a new pose for b given beside the scan, the order swapped: rows only.
    const Eigen::Isometry3d pose(Eigen::Translation3d(4, 5, 6) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
    c.poses["b"] = pose;
    std::swap(c.scans[0], c.scans[1]);
    SaveOptions keep;
    keep.pointsUnchanged = {"a", "b"};
    ASSERT_TRUE(isOk(saveProject(f, c, {}, keep)));
    EXPECT_EQ(chunkIds(f), before);
    auto back = orThrow(loadProject(f));
    ASSERT_EQ(back.scans.size(), 2u);
    EXPECT_EQ(back.scans[0]->name, "b");
    Scan expectB = *c.scans[0];
    expectB.worldFromScan = pose;
    EXPECT_EQ(scanDifference(*back.scans[0], expectB), "");
    EXPECT_EQ(scanDifference(*back.scans[1], *c.scans[1]), "");

    // A caller wrong about "unchanged" (other point count) still gets its points saved.
    c.scans[1] = std::make_shared<const Scan>(syntheticScan("a", 2500, 7));
    ASSERT_TRUE(isOk(saveProject(f, c, {}, keep)));
    back = orThrow(loadProject(f));
    EXPECT_EQ(scanDifference(*back.scans[1], *c.scans[1]), "");
}

TEST(ProjectIncremental, ScansPosesTablesParametersUndo) {
    const fs::path f = freshFile("incremental.stproj");
    auto store = orThrow(ProjectStore::create(f));
    EXPECT_FALSE(ProjectStore::create(f)); // never over an existing file
    auto a = syntheticScan("a", 5000, 1), b = syntheticScan("b", 7000, 2);
    ASSERT_TRUE(isOk(store->saveScan(a, "xxh64:1")));
    ASSERT_TRUE(isOk(store->saveScan(b, "")));
    a.cloud.positions[10].x() = 99.f;
    ASSERT_TRUE(isOk(store->saveScan(a, "xxh64:2"))); // replaced in place
    auto infos = orThrow(store->scans());
    ASSERT_EQ(infos.size(), 2u);
    EXPECT_EQ(infos[0].name, "a");
    EXPECT_EQ(infos[0].sourceChecksum, "xxh64:2");
    EXPECT_EQ(scanDifference(orThrow(store->loadScan("a")), a), "");
    const Eigen::Isometry3d pose(Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()));
    ASSERT_TRUE(isOk(store->setScanPose("b", pose)));
    b.worldFromScan = pose;
    EXPECT_EQ(scanDifference(orThrow(store->loadScan("b")), b), "");
    EXPECT_EQ(store->setScanPose("zz", pose).error().code, ErrorCode::NotFound);
    EXPECT_EQ(store->removeScan("zz").error().code, ErrorCode::NotFound);
    ASSERT_TRUE(isOk(store->removeScan("a")));
    EXPECT_EQ(store->loadScan("a").error().code, ErrorCode::NotFound);

    RegistrationRecord r{0, "first", "pick-chain", 0.002, {{"b", pose, ""}}, {{"T1", 2, 0.001}}};
    const auto id1 = orThrow(store->addRegistration(r));
    const auto id2 = orThrow(store->addRegistration(r));
    EXPECT_LT(id1, id2);
    EXPECT_EQ(orThrow(store->registrations()).size(), 2u);

    ParameterSet params("fit", {ParamSpec::real("tolerance_m", "Tolerance", "m", 0.01, 0, 1)});
    EXPECT_EQ(store->loadParameterSet(params).error().code, ErrorCode::NotFound);
    ASSERT_TRUE(isOk(params.set("tolerance_m", 0.125)));
    ASSERT_TRUE(isOk(store->saveParameterSet(params)));
    ParameterSet loaded("fit", {ParamSpec::real("tolerance_m", "Tolerance", "m", 0.01, 0, 1)});
    ASSERT_TRUE(isOk(store->loadParameterSet(loaded)));
    EXPECT_EQ(loaded.getDouble("tolerance_m"), 0.125);

    for (int i = 1; i <= 5; ++i) ASSERT_TRUE(isOk(store->addUndoCheckpoint({i, "step " + std::to_string(i), std::string(i, 'z')})));
    ASSERT_TRUE(isOk(store->trimUndoCheckpoints(4)));
    const auto undo = orThrow(store->undoCheckpoints());
    ASSERT_EQ(undo.size(), 2u);
    EXPECT_EQ(undo[0].label, "step 4");

    // Bad records are refused with a reason, not stored.
    rfid::TagRecord bad;
    bad.epc = "xyz";
    const std::vector<rfid::TagRecord> badTags{bad};
    EXPECT_EQ(store->replaceTags(badTags).error().code, ErrorCode::InvalidArgument);
    const std::vector<JsonRecord> badJson{{1, "wall", "{not json"}};
    EXPECT_EQ(store->replaceElements(badJson).error().code, ErrorCode::InvalidArgument);
    Scan broken = syntheticScan("broken", 10, 3);
    broken.cloud.intensity.pop_back();
    EXPECT_EQ(store->saveScan(broken, "").error().code, ErrorCode::InvalidArgument);
    EXPECT_EQ(orThrow(store->scans()).size(), 1u);
}

TEST(ProjectTransactions, UncommittedWorkRollsBackAndCancelLeavesTheLastSave) {
    const fs::path f = freshFile("tx.stproj");
    const auto& c = simulated();
    ASSERT_TRUE(isOk(saveProject(f, c)));
    {
        auto store = orThrow(ProjectStore::open(f));
        auto tx = orThrow(store->begin());
        ASSERT_TRUE(isOk(store->removeScan(c.scans[0]->name)));
        ASSERT_TRUE(isOk(store->replaceTags({})));
        ASSERT_TRUE(isOk(store->setMetadata("name", "changed")));
        EXPECT_FALSE(store->begin()); // one at a time
    } // no commit
    EXPECT_EQ(contentDifference(c, orThrow(loadProject(f))), "");

    auto changed = c;
    changed.metadata["name"] = "cancelled save";
    auto moved = std::make_shared<Scan>(*changed.scans[0]);
    for (auto& p : moved->cloud.positions) p.z() += 1;
    changed.scans[0] = moved;
    std::stop_source stop;
    TaskContext ctx;
    ctx.stop = stop.get_token();
    std::vector<double> seen;
    ctx.progress = [&](double v) {
        seen.push_back(v);
        if (v > 0.5) stop.request_stop();
    };
    auto store = orThrow(ProjectStore::open(f));
    auto st = store->saveAll(changed, ctx);
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, ErrorCode::Cancelled);
    EXPECT_EQ(contentDifference(c, orThrow(store->loadAll())), "");
    store.reset();
    EXPECT_EQ(contentDifference(c, orThrow(loadProject(f))), "");
    ASSERT_GT(seen.size(), 3u);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);

    // The same save, not cancelled, goes through and reports 1 at the end.
    seen.clear();
    TaskContext plain;
    plain.progress = [&](double v) { seen.push_back(v); };
    ASSERT_TRUE(isOk(saveProject(f, changed, plain)));
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_EQ(contentDifference(changed, orThrow(loadProject(f))), "");
}

TEST(ProjectTransactions, LoadCancelsToo) {
    const fs::path f = freshFile("loadcancel.stproj");
    ASSERT_TRUE(isOk(saveProject(f, simulated())));
    std::stop_source stop;
    stop.request_stop();
    TaskContext ctx;
    ctx.stop = stop.get_token();
    auto r = loadProject(f, ctx);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Cancelled);
}

TEST(ProjectSchemaVersions, ForwardMigrationRunsInOneTransaction) {
    const fs::path f = freshFile("migrate.stproj");
    const auto& c = simulated();
    ASSERT_TRUE(isOk(saveProject(f, c)));
    // A synthetic next version: the mechanism is what is tested while v1 is the only real schema.
    const detail::Migration broken[] = {{1, "ALTER TABLE review_decisions ADD COLUMN reviewer TEXT NOT NULL DEFAULT ''; "
                                            "ALTER TABLE no_such_table ADD COLUMN x INTEGER"}};
    auto failed = ProjectStore::openWithMigrations(f, broken, 2);
    ASSERT_FALSE(failed);
    EXPECT_NE(failed.error().message.find("migration from schema version 1"), std::string::npos) << failed.error().message;
    EXPECT_EQ(orThrow(ProjectStore::validate(f)), 1); // rolled back: still v1, still valid
    EXPECT_EQ(contentDifference(c, orThrow(loadProject(f))), "");

    const detail::Migration none[] = {{2, "SELECT 1"}};
    auto missing = ProjectStore::openWithMigrations(f, none, 3);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no migration from schema version 1 to 2"), std::string::npos);

    const detail::Migration step[] = {{1, "ALTER TABLE review_decisions ADD COLUMN reviewer TEXT NOT NULL DEFAULT 'lead'"}};
    {
        auto store = orThrow(ProjectStore::openWithMigrations(f, step, 2));
        EXPECT_EQ(store->schemaVersion(), 2);
        auto back = orThrow(store->loadAll());
        EXPECT_EQ(contentDifference(c, back), "");
    }
    // This build now meets a file newer than itself and refuses it, naming both versions.
    auto refused = ProjectStore::open(f);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::UnsupportedFormat);
    const auto& msg = refused.error().message;
    EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("schema version 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("up to 1"), std::string::npos) << msg;
}

TEST(ProjectSchemaVersions, OlderVersionNeedsWritableOpenAndBuiltinTableIsEmpty) {
    EXPECT_TRUE(detail::builtinMigrations().empty());
    const fs::path f = freshFile("v0.stproj");
    ASSERT_TRUE(isOk(saveProject(f, ProjectContent{})));
    rawSql(f, "PRAGMA user_version = 0");
    auto r = ProjectStore::open(f, Access::ReadOnly);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("schema version 0"), std::string::npos) << r.error().message;
}
