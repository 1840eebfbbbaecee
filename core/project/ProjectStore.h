#pragma once
// ProjectStore: one .stproj file, a SQLite database in WAL mode (docs/formats/project.md).
//
// Contract:
// - Every write method is atomic. Inside a Transaction (see below) all writes commit together or
//   not at all, so a crash, kill -9 or cancel leaves the last committed state.
// - open() first validates the file read-only (header magic, application_id, user_version,
//   PRAGMA quick_check) and never writes to a file it refuses. Errors name the file and the
//   problem: NotFound, IoError, MalformedFile (not SQLite, damaged, bad blob checksum),
//   UnsupportedFormat (not a ScanTag project, or a newer schema: the message gives both versions).
// - Older schemas are migrated forward in one transaction when opened for writing.
// - Point data is stored in chunks of kChunkPoints points; saveScan/loadScan report progress and
//   stop on ctx.stop (Cancelled; a cancelled save leaves the file as it was).
// - Not thread-safe: use one store from one thread at a time. loadScan decodes on two threads.
#include "core/params/ParameterSet.h"
#include "core/project/ProjectTypes.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace scantag::project {

namespace detail {
class Db;
struct Migration;
}

inline constexpr std::size_t kChunkPoints = std::size_t(1) << 20;

enum class Access { ReadOnly, ReadWrite };

class ProjectStore {
public:
    // Fails (InvalidArgument) if the file exists. The schema is built under "<file>.creating" and
    // renamed into place, so a crash during creation leaves no half-made project.
    static Result<std::unique_ptr<ProjectStore>> create(const std::filesystem::path& file);
    static Result<std::unique_ptr<ProjectStore>> open(const std::filesystem::path& file, Access access = Access::ReadWrite);
    // open() if the file exists, else create().
    static Result<std::unique_ptr<ProjectStore>> openOrCreate(const std::filesystem::path& file);
    // Writes a complete new project to `file`, replacing a file there only once it is complete:
    // built in "<file>.saving" without a journal (the rename gives the atomicity, so SQLite need
    // not write every page twice), synced, switched to WAL, renamed into place. A cancel, failure
    // or crash leaves `file` as it was (and at worst a stale ".saving" file, removed next time).
    static Status writeNew(const std::filesystem::path& file, const ProjectContent& content, const TaskContext& ctx = {});
    // The read-only checks open() starts with; returns the file's schema version.
    static Result<int> validate(const std::filesystem::path& file);

    ~ProjectStore();
    ProjectStore(const ProjectStore&) = delete;
    ProjectStore& operator=(const ProjectStore&) = delete;

    const std::filesystem::path& file() const { return file_; }
    int schemaVersion() const { return schemaVersion_; }

    // Groups writes into one atomic save. Destroyed without commit(): rolls everything back.
    // Only one may be open at a time.
    class Transaction {
    public:
        ~Transaction();
        Status commit();
        Transaction(Transaction&& o) noexcept : store_(o.store_) { o.store_ = nullptr; }
        Transaction(const Transaction&) = delete;
        Transaction& operator=(const Transaction&) = delete;
    private:
        friend class ProjectStore;
        explicit Transaction(ProjectStore* s) : store_(s) {}
        ProjectStore* store_;
    };
    Result<Transaction> begin();

    Status setMetadata(const std::string& key, const std::string& value);
    Result<std::map<std::string, std::string>> metadata();

    // Replaces the scan of the same name (points and all); new scans go after the existing ones.
    // `worldFromScan`, when given, is stored instead of scan.worldFromScan.
    Status saveScan(const Scan& scan, const std::string& sourceChecksum, const TaskContext& ctx = {},
                    const Eigen::Isometry3d* worldFromScan = nullptr);
    // Rewrites the stored row of scan.name (pose, source, scanner origin) and keeps its points.
    // NotFound if absent; InvalidArgument if the stored point count, fields or cloud origin differ
    // from `scan` (then the points are not the same and saveScan is needed).
    Status updateScanRow(const Scan& scan, const std::string& sourceChecksum, const Eigen::Isometry3d& worldFromScan);
    Status removeScan(const std::string& name);        // NotFound if absent
    Status setScanPose(const std::string& name, const Eigen::Isometry3d& worldFromScan);
    Result<std::vector<ScanInfo>> scans();              // in order, without points
    Result<Scan> loadScan(const std::string& name, const TaskContext& ctx = {});

    // Small tables: replace the whole table, or read it back in the order given.
    Status replacePicks(std::span<const registration::Pick> picks);
    Result<std::vector<registration::Pick>> picks();
    Status replaceTargets(std::span<const Target> targets);
    Result<std::vector<Target>> targets();
    Result<std::int64_t> addRegistration(const RegistrationRecord& r); // returns the new id
    Status clearRegistrations();
    Result<std::vector<RegistrationRecord>> registrations();             // oldest first
    Status replaceTags(std::span<const rfid::TagRecord> tags);           // each must pass validateTag
    Result<std::vector<rfid::TagRecord>> tags();
    Status replaceElements(std::span<const JsonRecord> elements);
    Result<std::vector<JsonRecord>> elements();
    Status replaceCorrections(std::span<const Correction> corrections);
    Result<std::vector<Correction>> corrections();
    Status replaceFittedObjects(std::span<const JsonRecord> objects);
    Result<std::vector<JsonRecord>> fittedObjects();
    Status replaceReviewDecisions(std::span<const ReviewDecision> decisions);
    Result<std::vector<ReviewDecision>> reviewDecisions();
    Status saveParameterSet(const ParameterSet& params);                 // by params.name()
    Result<std::map<std::string, std::string>> parameterSets();          // name -> JSON
    Status loadParameterSet(ParameterSet& into);                        // NotFound if not stored
    Status addUndoCheckpoint(const UndoCheckpoint& c);                  // replaces the same sequence
    Status trimUndoCheckpoints(std::int64_t keepFromSequence);          // drops older ones
    Result<std::vector<UndoCheckpoint>> undoCheckpoints();

    Result<ProjectSummary> summary();

    // Whole-project save (one transaction: replaces every table and the scans) and load.
    // options.pointsUnchanged: scans whose points are kept (see SaveOptions); a cancel or failure
    // rolls the whole save back.
    Status saveAll(const ProjectContent& content, const TaskContext& ctx = {}, const SaveOptions& options = {});
    Result<ProjectContent> loadAll(const TaskContext& ctx = {});

    // Test hook for the migration mechanism: opens `file` for writing and migrates it to
    // `targetVersion` through `steps` instead of the built-in table.
    static Result<std::unique_ptr<ProjectStore>> openWithMigrations(const std::filesystem::path& file,
                                                                    std::span<const detail::Migration> steps,
                                                                    int targetVersion);

private:
    ProjectStore(std::filesystem::path file, std::unique_ptr<detail::Db> db, int version, bool writable);
    static Result<std::unique_ptr<ProjectStore>> openImpl(const std::filesystem::path& file, Access access,
                                                          std::span<const detail::Migration> steps, int targetVersion);
    Status requireWritable() const;
    Error fail(ErrorCode code, const std::string& what) const;
    Status checkJson(const std::string& json, const std::string& what) const;
    // Runs `body` in a savepoint: nested inside a Transaction or standing alone.
    Status atomically(const char* name, const std::function<Status()>& body);

    std::filesystem::path file_;
    std::unique_ptr<detail::Db> db_;
    int schemaVersion_ = 0;
    bool writable_ = false;
    bool inTransaction_ = false;
};

// Saves `content` into `file` in one transaction, or (no such file) writes it with writeNew.
Status saveProject(const std::filesystem::path& file, const ProjectContent& content, const TaskContext& ctx = {},
                   const SaveOptions& options = {});
Result<ProjectContent> loadProject(const std::filesystem::path& file, const TaskContext& ctx = {});

} // namespace scantag::project
