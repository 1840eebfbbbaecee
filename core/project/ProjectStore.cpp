// Opening, creating, validating and migrating project files; transactions; whole-project
// save/load and the summary. Scans are in ProjectScans.cpp, the small tables in ProjectTables.cpp.
#include "core/project/ProjectStore.h"

#include "core/project/ProjectSchema.h"
#include "core/project/Sqlite.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include <fcntl.h>
#include <unistd.h>

namespace scantag::project {

namespace fs = std::filesystem;
using detail::Db;
using detail::Stmt;

namespace {

std::string subjectFor(const fs::path& file) { return "project: " + file.string(); }

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08x", v);
    return buf;
}

std::uint32_t bigEndian32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// Reads the 100-byte SQLite header ourselves, so a foreign or damaged file is refused before SQLite
// ever opens it (and so before anything could try to write to it).
Status checkHeader(const fs::path& file) {
    const std::string subject = subjectFor(file);
    std::error_code ec;
    if (!fs::exists(file, ec)) return Error{ErrorCode::NotFound, subject + ": no such file"};
    if (fs::is_directory(file, ec)) return Error{ErrorCode::IoError, subject + ": is a directory"};
    std::ifstream in(file, std::ios::binary);
    if (!in) return Error{ErrorCode::IoError, subject + ": cannot open for reading"};
    std::array<unsigned char, 100> h{};
    in.read(reinterpret_cast<char*>(h.data()), h.size());
    const auto got = in.gcount();
    if (got == 0) return Error{ErrorCode::MalformedFile, subject + ": empty file, not a project"};
    if (got < 100 || std::memcmp(h.data(), "SQLite format 3\0", 16) != 0)
        return Error{ErrorCode::MalformedFile, subject + ": not a SQLite database (no \"SQLite format 3\" header), so not a "
                                                         "ScanTag project"};
    const std::uint32_t appId = bigEndian32(h.data() + 68);
    if (appId != std::uint32_t(kApplicationId))
        return Error{ErrorCode::UnsupportedFormat, subject + ": a SQLite database but not a ScanTag project (application_id " +
                                                       hex32(appId) + ", expected " + hex32(kApplicationId) + ")"};
    return {};
}

Error newerSchema(const fs::path& file, std::int64_t version) {
    return Error{ErrorCode::UnsupportedFormat,
                 subjectFor(file) + ": written by a newer ScanTag Studio (schema version " + std::to_string(version) +
                     "); this version reads schema versions up to " + std::to_string(kSchemaVersion)};
}

// quick_check is O(file) but only walks b-tree pages and overflow chains; point blobs are
// verified by their own checksums when decoded.
Status quickCheck(Db& db) {
    Stmt s(db, "PRAGMA quick_check(8)");
    if (!s.prepared()) return s.prepareError();
    std::string problems;
    for (;;) {
        auto row = s.step();
        if (!row) return db.error(ErrorCode::MalformedFile, "damaged database");
        if (!*row) break;
        const std::string line = s.text(0);
        if (line == "ok") return {};
        problems += (problems.empty() ? "" : "; ") + line;
    }
    return Error{ErrorCode::MalformedFile, db.subject() + ": damaged database: " + problems};
}

// Runs the read-only checks on an open connection; returns the schema version.
Result<int> validateOpen(Db& db, const fs::path& file) {
    auto appId = db.pragmaInt("application_id");
    if (!appId) return db.error(ErrorCode::MalformedFile, "damaged database header");
    if (*appId != kApplicationId)
        return Error{ErrorCode::UnsupportedFormat, db.subject() + ": not a ScanTag project (application_id " +
                                                       hex32(std::uint32_t(*appId)) + ")"};
    auto version = db.pragmaInt("user_version");
    if (!version) return db.error(ErrorCode::MalformedFile, "damaged database header");
    if (*version > kSchemaVersion) return newerSchema(file, *version);
    if (*version < 1)
        return Error{ErrorCode::MalformedFile, db.subject() + ": schema version " + std::to_string(*version) +
                                                   " (an unfinished project: expected 1.." +
                                                   std::to_string(kSchemaVersion) + ")"};
    if (auto st = quickCheck(db); !st) return st.error();
    if (*version == kSchemaVersion) {
        // A damaged schema record can drop a table while every b-tree stays well formed.
        Stmt q(db, "SELECT COUNT(*) FROM sqlite_schema WHERE type = 'table' AND name IN ('metadata', 'scans', "
                   "'scan_chunks', 'picks', 'targets', 'registrations', 'registration_poses', 'registration_targets', "
                   "'tags', 'elements', 'corrections', 'fitted_objects', 'review_decisions', 'parameter_sets', "
                   "'undo_checkpoints')");
        auto row = q.step();
        if (!row) return db.error(ErrorCode::MalformedFile, "damaged schema");
        if (q.i64(0) != 15) return Error{ErrorCode::MalformedFile, db.subject() + ": damaged schema: tables are missing"};
    }
    return int(*version);
}

Status configureWriter(Db& db) {
    // synchronous=FULL: in WAL mode the WAL is synced at each commit, so a committed save survives a
    // power cut too, not just a killed process; it costs one fsync per save.
    return db.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON; "
                   "PRAGMA journal_size_limit=67108864; PRAGMA cache_size=-65536");
}

} // namespace

std::string_view toString(Decision d) {
    switch (d) {
    case Decision::Pending: return "pending";
    case Decision::Accepted: return "accepted";
    case Decision::Rejected: return "rejected";
    }
    return "pending";
}

ProjectStore::ProjectStore(fs::path file, std::unique_ptr<Db> db, int version, bool writable)
    : file_(std::move(file)), db_(std::move(db)), schemaVersion_(version), writable_(writable) {}

ProjectStore::~ProjectStore() {
    if (inTransaction_ && db_) (void)db_->exec("ROLLBACK"); // nothing more to do if even that fails
}

Error ProjectStore::fail(ErrorCode code, const std::string& what) const { return db_->error(code, what); }

Status ProjectStore::requireWritable() const {
    if (!writable_) return Error{ErrorCode::InvalidArgument, subjectFor(file_) + ": opened read-only"};
    return {};
}

Status ProjectStore::checkJson(const std::string& json, const std::string& what) const {
    if (!nlohmann::json::accept(json))
        return Error{ErrorCode::InvalidArgument, subjectFor(file_) + ": " + what + ": not valid JSON"};
    return {};
}

Result<int> ProjectStore::validate(const fs::path& file) {
    if (auto st = checkHeader(file); !st) return st.error();
    auto db = Db::open(file.string(), SQLITE_OPEN_READONLY, subjectFor(file));
    if (!db) return db.error();
    return validateOpen(*db, file);
}

Result<std::unique_ptr<ProjectStore>> ProjectStore::create(const fs::path& file) {
    const std::string subject = subjectFor(file);
    std::error_code ec;
    if (fs::exists(file, ec)) return Error{ErrorCode::InvalidArgument, subject + ": already exists"};
    const fs::path temp = file.string() + ".creating";
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(temp.string() + suffix, ec);
    {
        auto db = Db::open(temp.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, subject);
        if (!db) return db.error();
        // page_size before the first table; 64 KiB pages keep each point chunk's overflow chain short.
        const std::string setup = "PRAGMA page_size=65536; PRAGMA application_id=" + std::to_string(kApplicationId) +
                                  "; PRAGMA journal_mode=WAL; BEGIN; " + detail::schemaSql() +
                                  "PRAGMA user_version=" + std::to_string(kSchemaVersion) + "; COMMIT;";
        if (auto st = db->exec(setup); !st) {
            db->close();
            fs::remove(temp, ec);
            return Error{ErrorCode::IoError, subject + ": cannot create: " + st.error().message};
        }
    } // closing checkpoints the WAL into the file
    fs::rename(temp, file, ec);
    if (ec) return Error{ErrorCode::IoError, subject + ": cannot create: " + ec.message()};
    return open(file, Access::ReadWrite);
}

Status ProjectStore::writeNew(const fs::path& file, const ProjectContent& content, const TaskContext& ctx) {
    const std::string subject = subjectFor(file);
    const fs::path temp = file.string() + ".saving";
    std::error_code ec;
    auto removeTemp = [&] {
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(temp.string() + suffix, ec);
    };
    removeTemp();
    {
        auto db = Db::open(temp.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, subject);
        if (!db) return db.error();
        // No journal and no syncs while building: nobody sees this file until the rename.
        const std::string setup = "PRAGMA page_size=65536; PRAGMA application_id=" + std::to_string(kApplicationId) +
                                  "; PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; PRAGMA foreign_keys=ON; "
                                  "PRAGMA cache_size=-65536; BEGIN; " + detail::schemaSql() +
                                  "PRAGMA user_version=" + std::to_string(kSchemaVersion) + "; COMMIT;";
        if (auto st = db->exec(setup); !st) {
            db->close();
            removeTemp();
            return Error{ErrorCode::IoError, subject + ": cannot create: " + st.error().message};
        }
        ProjectStore store(file, std::make_unique<Db>(std::move(*db)), kSchemaVersion, true);
        Status st = store.saveAll(content, ctx);
        // WAL from here on, for the incremental saves into the finished file (a header change).
        if (st) st = store.db_->exec("PRAGMA journal_mode=WAL");
        if (!st) {
            store.db_->close();
            removeTemp();
            return st;
        }
    }
    {
        // Durable before it is visible: the data, then the rename, then the directory entry.
        const int fd = ::open(temp.c_str(), O_RDONLY);
        const bool synced = fd >= 0 && ::fsync(fd) == 0;
        if (fd >= 0) ::close(fd);
        if (!synced) {
            removeTemp();
            return Error{ErrorCode::IoError, subject + ": cannot sync the new file"};
        }
    }
    // A stale WAL beside the target would be replayed into the new file.
    for (const char* suffix : {"-wal", "-shm"}) fs::remove(file.string() + suffix, ec);
    fs::rename(temp, file, ec);
    if (ec) {
        removeTemp();
        return Error{ErrorCode::IoError, subject + ": cannot replace: " + ec.message()};
    }
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY); fd >= 0) {
        (void)::fsync(fd); // best effort: the file is complete either way
        ::close(fd);
    }
    return {};
}

Result<std::unique_ptr<ProjectStore>> ProjectStore::open(const fs::path& file, Access access) {
    return openImpl(file, access, detail::builtinMigrations(), kSchemaVersion);
}

Result<std::unique_ptr<ProjectStore>> ProjectStore::openWithMigrations(const fs::path& file,
                                                                       std::span<const detail::Migration> steps,
                                                                       int targetVersion) {
    return openImpl(file, Access::ReadWrite, steps, targetVersion);
}

Result<std::unique_ptr<ProjectStore>> ProjectStore::openImpl(const fs::path& file, Access access,
                                                             std::span<const detail::Migration> steps, int targetVersion) {
    if (auto st = checkHeader(file); !st) return st.error();
    const std::string subject = subjectFor(file);
    int version = 0;
    {
        auto ro = Db::open(file.string(), SQLITE_OPEN_READONLY, subject);
        if (!ro) return ro.error();
        auto v = validateOpen(*ro, file);
        // The test hook may target a version above kSchemaVersion; validateOpen only knows ours.
        if (!v) return v.error();
        version = *v;
    }
    if (version > targetVersion) return newerSchema(file, version);
    if (access == Access::ReadOnly) {
        if (version != targetVersion)
            return Error{ErrorCode::UnsupportedFormat, subject + ": schema version " + std::to_string(version) +
                                                           " must be migrated to " + std::to_string(targetVersion) +
                                                           " first: open it for writing"};
        auto ro = Db::open(file.string(), SQLITE_OPEN_READONLY, subject);
        if (!ro) return ro.error();
        return std::unique_ptr<ProjectStore>(
            new ProjectStore(file, std::make_unique<Db>(std::move(*ro)), version, false));
    }
    auto rw = Db::open(file.string(), SQLITE_OPEN_READWRITE, subject);
    if (!rw) return rw.error();
    if (auto st = configureWriter(*rw); !st) return st.error();
    if (version < targetVersion) {
        if (auto st = rw->exec("BEGIN IMMEDIATE"); !st) return st.error();
        if (auto st = detail::migrate(*rw, version, targetVersion, steps); !st) {
            (void)rw->exec("ROLLBACK");
            return st.error();
        }
        if (auto st = rw->exec("COMMIT"); !st) return st.error();
        version = targetVersion;
    }
    return std::unique_ptr<ProjectStore>(new ProjectStore(file, std::make_unique<Db>(std::move(*rw)), version, true));
}

Result<std::unique_ptr<ProjectStore>> ProjectStore::openOrCreate(const fs::path& file) {
    std::error_code ec;
    return fs::exists(file, ec) ? open(file, Access::ReadWrite) : create(file);
}

ProjectStore::Transaction::~Transaction() {
    if (store_ && store_->inTransaction_) {
        (void)store_->db_->exec("ROLLBACK");
        store_->inTransaction_ = false;
    }
}

Status ProjectStore::Transaction::commit() {
    if (!store_ || !store_->inTransaction_) return Error{ErrorCode::InvalidArgument, "project: no open transaction"};
    auto st = store_->db_->exec("COMMIT");
    if (!st) return st.error();
    store_->inTransaction_ = false;
    return {};
}

Status ProjectStore::atomically(const char* name, const std::function<Status()>& body) {
    if (auto st = requireWritable(); !st) return st;
    const std::string sp(name);
    if (auto st = db_->exec("SAVEPOINT " + sp); !st) return st;
    Status result;
    try {
        result = body();
    } catch (const std::exception& e) {
        // A bug or out of memory inside a save must not leave the savepoint open.
        result = Error{ErrorCode::Internal, subjectFor(file_) + ": " + sp + ": " + e.what()};
    }
    if (result) {
        if (auto st = db_->exec("RELEASE " + sp); !st) {
            (void)db_->exec("ROLLBACK TO " + sp + "; RELEASE " + sp);
            return st;
        }
        return {};
    }
    (void)db_->exec("ROLLBACK TO " + sp + "; RELEASE " + sp);
    return result;
}

Result<ProjectStore::Transaction> ProjectStore::begin() {
    if (auto st = requireWritable(); !st) return st.error();
    if (inTransaction_) return Error{ErrorCode::InvalidArgument, subjectFor(file_) + ": a transaction is already open"};
    if (auto st = db_->exec("BEGIN IMMEDIATE"); !st) return st.error();
    inTransaction_ = true;
    return Transaction(this);
}

Result<ProjectSummary> ProjectStore::summary() {
    ProjectSummary s;
    s.file = file_.string();
    s.schemaVersion = schemaVersion_;
    auto count = [&](const char* table) -> Result<std::size_t> {
        Stmt q(*db_, (std::string("SELECT COUNT(*) FROM ") + table).c_str());
        auto row = q.step();
        if (!row) return row.error();
        return std::size_t(q.i64(0));
    };
    struct { const char* table; std::size_t* out; } counts[] = {
        {"scans", &s.scans}, {"picks", &s.picks}, {"targets", &s.targets}, {"registrations", &s.registrations},
        {"tags", &s.tags}, {"corrections", &s.corrections}, {"review_decisions", &s.reviewDecisions},
        {"parameter_sets", &s.parameterSets}, {"undo_checkpoints", &s.undoCheckpoints}};
    for (auto& c : counts) {
        auto n = count(c.table);
        if (!n) return n.error();
        *c.out = *n;
    }
    {
        Stmt q(*db_, "SELECT COALESCE(SUM(point_count), 0) FROM scans");
        auto row = q.step();
        if (!row) return row.error();
        s.points = std::uint64_t(q.i64(0));
        Stmt b(*db_, "SELECT COALESCE(SUM(length(data)), 0) FROM scan_chunks");
        row = b.step();
        if (!row) return row.error();
        s.pointBytes = std::uint64_t(b.i64(0));
    }
    for (auto [table, out] : {std::pair{"elements", &s.elementsByType}, std::pair{"fitted_objects", &s.objectsByType}}) {
        Stmt q(*db_, (std::string("SELECT type, COUNT(*) FROM ") + table + " GROUP BY type ORDER BY type").c_str());
        for (;;) {
            auto row = q.step();
            if (!row) return row.error();
            if (!*row) break;
            (*out)[q.text(0)] = std::size_t(q.i64(1));
        }
    }
    return s;
}

Status ProjectStore::saveAll(const ProjectContent& c, const TaskContext& ctx, const SaveOptions& options) {
    auto tx = begin();
    if (!tx) return tx.error();
    {
        if (auto st = db_->exec("DELETE FROM metadata"); !st) return st;
        for (const auto& [k, v] : c.metadata)
            if (auto st = setMetadata(k, v); !st) return st;
    }
    auto stored = scans();
    if (!stored) return stored.error();
    {
        // Scans are stored by name: a second scan of the same name would silently replace the first.
        std::set<std::string> names;
        for (const auto& s : c.scans) {
            if (!s) return Error{ErrorCode::InvalidArgument, subjectFor(file_) + ": a null scan in the content"};
            if (!names.insert(s->name).second)
                return Error{ErrorCode::InvalidArgument, subjectFor(file_) + ": two scans are named '" + s->name +
                                                             "'; scans in a project need distinct names"};
        }
    }
    for (const auto& info : *stored) {
        bool kept = false;
        for (const auto& s : c.scans) kept = kept || s->name == info.name;
        if (!kept)
            if (auto st = removeScan(info.name); !st) return st;
    }
    // Progress counts only the scans whose points are written.
    std::vector<bool> full(c.scans.size(), true);
    std::uint64_t total = 0, done = 0;
    for (std::size_t i = 0; i < c.scans.size(); ++i) {
        const Scan& s = *c.scans[i];
        const auto pose = c.poses.find(s.name);
        const Eigen::Isometry3d& worldFromScan = pose == c.poses.end() ? s.worldFromScan : pose->second;
        const auto sum = c.sourceChecksums.find(s.name);
        const std::string checksum = sum == c.sourceChecksums.end() ? std::string() : sum->second;
        if (options.pointsUnchanged.count(s.name)) {
            auto st = updateScanRow(s, checksum, worldFromScan);
            if (st) full[i] = false;
            else if (st.error().code != ErrorCode::NotFound && st.error().code != ErrorCode::InvalidArgument) return st;
        }
        if (full[i]) total += s.cloud.size();
    }
    const double tablesShare = 0.02;
    for (std::size_t i = 0; i < c.scans.size(); ++i) {
        if (!full[i]) continue;
        const Scan& s = *c.scans[i];
        const auto it = c.sourceChecksums.find(s.name);
        const auto pose = c.poses.find(s.name);
        const double begin = tablesShare + (1 - tablesShare) * (total ? double(done) / double(total) : 0);
        done += s.cloud.size();
        const double end = tablesShare + (1 - tablesShare) * (total ? double(done) / double(total) : 1);
        if (auto st = saveScan(s, it == c.sourceChecksums.end() ? std::string() : it->second, ctx.sub(begin, end),
                               pose == c.poses.end() ? nullptr : &pose->second);
            !st)
            return st;
    }
    {
        // The content's order is the project's order, also for scans that were already stored.
        Stmt q(*db_, "UPDATE scans SET position = ? WHERE name = ?");
        for (std::size_t i = 0; i < c.scans.size(); ++i)
            if (auto st = q.bind(1, i).bind(2, c.scans[i]->name).run(); !st) return st;
    }
    if (auto st = replacePicks(c.picks); !st) return st;
    if (auto st = replaceTargets(c.targets); !st) return st;
    if (auto st = clearRegistrations(); !st) return st;
    for (const auto& r : c.registrations)
        if (auto id = addRegistration(r); !id) return id.error();
    if (auto st = replaceTags(c.tags); !st) return st;
    if (auto st = replaceElements(c.elements); !st) return st;
    if (auto st = replaceCorrections(c.corrections); !st) return st;
    if (auto st = replaceFittedObjects(c.fittedObjects); !st) return st;
    if (auto st = replaceReviewDecisions(c.reviewDecisions); !st) return st;
    if (auto st = db_->exec("DELETE FROM parameter_sets"); !st) return st;
    for (const auto& [name, json] : c.parameterSets) {
        if (auto st = checkJson(json, "parameter set '" + name + "'"); !st) return st;
        Stmt q(*db_, "INSERT INTO parameter_sets(name, json) VALUES(?, ?)");
        if (auto st = q.bind(1, name).bind(2, json).run(); !st) return st;
    }
    if (auto st = db_->exec("DELETE FROM undo_checkpoints"); !st) return st;
    for (const auto& u : c.undoCheckpoints)
        if (auto st = addUndoCheckpoint(u); !st) return st;
    if (ctx.cancelled()) return Error{ErrorCode::Cancelled, subjectFor(file_) + ": save cancelled"};
    auto st = tx->commit();
    if (st) ctx.report(1);
    return st;
}

Result<ProjectContent> ProjectStore::loadAll(const TaskContext& ctx) {
    ProjectContent c;
    auto meta = metadata();
    if (!meta) return meta.error();
    c.metadata = std::move(*meta);
    auto infos = scans();
    if (!infos) return infos.error();
    std::uint64_t total = 0, done = 0;
    for (const auto& i : *infos) total += i.pointCount;
    for (const auto& i : *infos) {
        const double begin = total ? double(done) / double(total) : 0;
        done += i.pointCount;
        auto scan = loadScan(i.name, ctx.sub(begin, total ? double(done) / double(total) : 1));
        if (!scan) return scan.error();
        c.scans.push_back(std::make_shared<const Scan>(std::move(*scan)));
        if (!i.sourceChecksum.empty()) c.sourceChecksums[i.name] = i.sourceChecksum;
    }
#define SCANTAG_LOAD(field, call)                                                                                      \
    {                                                                                                                  \
        auto r = call;                                                                                                 \
        if (!r) return r.error();                                                                                      \
        c.field = std::move(*r);                                                                                       \
    }
    SCANTAG_LOAD(picks, picks())
    SCANTAG_LOAD(targets, targets())
    SCANTAG_LOAD(registrations, registrations())
    SCANTAG_LOAD(tags, tags())
    SCANTAG_LOAD(elements, elements())
    SCANTAG_LOAD(corrections, corrections())
    SCANTAG_LOAD(fittedObjects, fittedObjects())
    SCANTAG_LOAD(reviewDecisions, reviewDecisions())
    SCANTAG_LOAD(parameterSets, parameterSets())
    SCANTAG_LOAD(undoCheckpoints, undoCheckpoints())
#undef SCANTAG_LOAD
    ctx.report(1);
    return c;
}

Status saveProject(const fs::path& file, const ProjectContent& content, const TaskContext& ctx, const SaveOptions& options) {
    std::error_code ec;
    if (!fs::exists(file, ec)) return ProjectStore::writeNew(file, content, ctx);
    auto store = ProjectStore::open(file, Access::ReadWrite);
    if (!store) return store.error();
    return (*store)->saveAll(content, ctx, options);
}

Result<ProjectContent> loadProject(const fs::path& file, const TaskContext& ctx) {
    auto store = ProjectStore::open(file, Access::ReadOnly);
    if (!store) return store.error();
    return (*store)->loadAll(ctx);
}

} // namespace scantag::project
