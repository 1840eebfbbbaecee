// Scans and their points. Each attribute is cut into chunks of kChunkPoints elements, each chunk a
// row of scan_chunks holding one zstd frame (PointCodec). Chunks are compressed and decompressed
// on worker threads while this thread talks to SQLite, so I/O and coding overlap.
#include "core/project/ProjectStore.h"

#include "core/project/CoderThreads.h"
#include "core/project/PointCodec.h"
#include "core/project/Sqlite.h"
#include "core/project/StoredValues.h"

#include <array>
#include <cstring>
#include <deque>
#include <future>
#include <sstream>

namespace scantag::project {

using detail::Stmt;
using detail::Transform;

namespace {

// Two coder threads in flight: the machine this was tuned on has two cores, and this thread's
// SQLite work overlaps them.
constexpr std::size_t kCodersInFlight = 2;
// Bounds for what a file may claim, so a damaged count can't size an allocation.
constexpr std::int64_t kMaxChunkPoints = std::int64_t(1) << 24;
constexpr std::int64_t kMaxScanPoints = std::int64_t(INT32_MAX);

struct FieldDef {
    const char* name;
    std::size_t elementSize;
    Transform transform;
};
constexpr FieldDef kFields[] = {
    {"xyz", 12, Transform::Shuffle},  {"intensity", 4, Transform::Shuffle}, {"rgb", 3, Transform::Shuffle},
    {"normals", 12, Transform::Shuffle}, {"grid", 4, Transform::DeltaShuffle},
};
const FieldDef* fieldDef(const std::string& name) {
    for (const auto& f : kFields)
        if (name == f.name) return &f;
    return nullptr;
}

// A field's bytes in a cloud, for saving (const) and loading (after the arrays are sized).
struct FieldView {
    const FieldDef* def;
    std::uint8_t* data;
    std::size_t count;
};

std::vector<FieldView> fieldViews(Cloud& c) {
    static_assert(sizeof(Eigen::Vector3f) == 12 && sizeof(Rgb8) == 3, "the codec stores packed elements");
    std::vector<FieldView> v;
    v.push_back({&kFields[0], reinterpret_cast<std::uint8_t*>(c.positions.data()), c.positions.size()});
    if (c.hasIntensity()) v.push_back({&kFields[1], reinterpret_cast<std::uint8_t*>(c.intensity.data()), c.intensity.size()});
    if (c.hasRgb()) v.push_back({&kFields[2], reinterpret_cast<std::uint8_t*>(c.rgb.data()), c.rgb.size()});
    if (c.hasNormals()) v.push_back({&kFields[3], reinterpret_cast<std::uint8_t*>(c.normals.data()), c.normals.size()});
    if (c.isOrganised())
        v.push_back({&kFields[4], reinterpret_cast<std::uint8_t*>(c.grid.cellToPoint.data()), c.grid.cellToPoint.size()});
    return v;
}

std::string joinFields(const std::vector<FieldView>& v) {
    std::string s;
    for (const auto& f : v) s += (s.empty() ? "" : ",") + std::string(f.def->name);
    return s;
}

std::vector<std::string> splitFields(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
}

std::size_t chunkCount(std::size_t n, std::size_t per) { return (n + per - 1) / per; }


} // namespace

Status ProjectStore::saveScan(const Scan& scan, const std::string& sourceChecksum, const TaskContext& ctx,
                              const Eigen::Isometry3d* worldFromScan) {
    const std::string what = "scan '" + scan.name + "'";
    if (scan.name.empty()) return fail(ErrorCode::InvalidArgument, "a scan needs a name");
    if (auto st = scan.cloud.validate(db_->subject() + ": " + what); !st)
        return Error{ErrorCode::InvalidArgument, st.error().message};
    if (std::int64_t(scan.cloud.size()) > kMaxScanPoints)
        return fail(ErrorCode::InvalidArgument, what + ": more than 2^31 points");
    return atomically("save_scan", [&]() -> Status {
        std::int64_t position = 0;
        {
            Stmt q(*db_, "SELECT position FROM scans WHERE name = ?");
            q.bind(1, scan.name);
            auto row = q.step();
            if (!row) return row.error();
            if (*row) {
                position = q.i64(0);
            } else {
                Stmt m(*db_, "SELECT COALESCE(MAX(position) + 1, 0) FROM scans");
                auto r = m.step();
                if (!r) return r.error();
                position = m.i64(0);
            }
        }
        {
            Stmt del(*db_, "DELETE FROM scans WHERE name = ?");
            if (auto st = del.bind(1, scan.name).run(); !st) return st;
        }
        auto& cloud = const_cast<Cloud&>(scan.cloud); // fieldViews only reads here
        const auto views = fieldViews(cloud);
        const auto pose = detail::poseBlob(worldFromScan ? *worldFromScan : scan.worldFromScan);
        const auto scanner = detail::vecBlob(scan.scannerOrigin);
        const auto origin = detail::vecBlob(scan.cloud.origin);
        Stmt ins(*db_, "INSERT INTO scans(position, name, source_path, source_checksum, world_from_scan, scanner_origin, "
                       "cloud_origin, point_count, fields, grid_rows, grid_cols, chunk_points) "
                       "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
        ins.bind(1, position).bind(2, scan.name).bind(3, scan.sourceFile.string()).bind(4, sourceChecksum);
        ins.bindBlob(5, pose.data(), pose.size()).bindBlob(6, scanner.data(), scanner.size());
        ins.bindBlob(7, origin.data(), origin.size()).bind(8, scan.cloud.size()).bind(9, joinFields(views));
        ins.bind(10, scan.cloud.grid.rows).bind(11, scan.cloud.grid.cols).bind(12, kChunkPoints);
        if (auto st = ins.run(); !st) return st;
        const std::int64_t id = sqlite3_last_insert_rowid(db_->get());

        struct Job {
            const FieldView* field;
            std::size_t chunk, count;
        };
        std::vector<Job> jobs;
        std::size_t totalBytes = 0;
        for (const auto& f : views) {
            for (std::size_t k = 0; k < chunkCount(f.count, kChunkPoints); ++k)
                jobs.push_back({&f, k, std::min(kChunkPoints, f.count - k * kChunkPoints)});
            totalBytes += f.count * f.def->elementSize;
        }
        Stmt chunk(*db_, "INSERT INTO scan_chunks(scan_id, field, chunk, element_count, codec, data) VALUES(?, ?, ?, ?, ?, ?)");
        // Output slots reused round-robin: at most kCodersInFlight + 1 jobs are out at once.
        std::array<detail::ByteBuffer, kCodersInFlight + 2> slots;
        std::deque<std::future<void>> inFlight;
        std::size_t next = 0, doneBytes = 0;
        auto launch = [&] {
            const Job& j = jobs[next];
            detail::ByteBuffer* out = &slots[next % slots.size()];
            ++next;
            const std::uint8_t* src = j.field->data + j.chunk * kChunkPoints * j.field->def->elementSize;
            inFlight.push_back(detail::CoderThreads::instance().submit([src, j, out] {
                detail::encodeChunk(src, j.count, j.field->def->elementSize, j.field->def->transform, *out);
            }));
        };
        auto drain = [&] {
            for (auto& f : inFlight) f.wait();
            inFlight.clear();
        };
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            while (next < jobs.size() && inFlight.size() < kCodersInFlight + 1) launch();
            try {
                inFlight.front().get();
            } catch (...) {
                inFlight.pop_front();
                drain();
                throw;
            }
            inFlight.pop_front();
            if (ctx.cancelled()) {
                drain();
                return Error{ErrorCode::Cancelled, db_->subject() + ": saving " + what + " cancelled"};
            }
            const Job& j = jobs[k];
            const auto& blob = slots[k % slots.size()];
            chunk.bind(1, id).bind(2, j.field->def->name).bind(3, j.chunk).bind(4, j.count)
                .bind(5, detail::codecName(j.field->def->transform)).bindBlob(6, blob.data.get(), blob.size);
            if (auto st = chunk.run(); !st) {
                drain();
                return st;
            }
            doneBytes += j.count * j.field->def->elementSize;
            ctx.report(totalBytes ? double(doneBytes) / double(totalBytes) : 1);
        }
        ctx.report(1);
        return {};
    });
}

Status ProjectStore::updateScanRow(const Scan& scan, const std::string& sourceChecksum,
                                   const Eigen::Isometry3d& worldFromScan) {
    return atomically("scan_row", [&]() -> Status {
        const std::string what = "scan '" + scan.name + "'";
        Stmt q(*db_, "SELECT point_count, fields, grid_rows, grid_cols, cloud_origin FROM scans WHERE name = ?");
        q.bind(1, scan.name);
        auto row = q.step();
        if (!row) return row.error();
        if (!*row) return fail(ErrorCode::NotFound, "no " + what);
        auto& cloud = const_cast<Cloud&>(scan.cloud); // fieldViews only reads here
        const auto origin = detail::vecBlob(scan.cloud.origin);
        const auto stored = q.blob(4);
        if (q.i64(0) != std::int64_t(scan.cloud.size()) || q.text(1) != joinFields(fieldViews(cloud)) ||
            q.i64(2) != scan.cloud.grid.rows || q.i64(3) != scan.cloud.grid.cols || stored.size() != origin.size() ||
            std::memcmp(stored.data(), origin.data(), origin.size()) != 0)
            return fail(ErrorCode::InvalidArgument, what + ": the stored points are not these");
        const auto pose = detail::poseBlob(worldFromScan);
        const auto scanner = detail::vecBlob(scan.scannerOrigin);
        Stmt u(*db_, "UPDATE scans SET world_from_scan = ?, scanner_origin = ?, source_path = ?, source_checksum = ? "
                     "WHERE name = ?");
        u.bindBlob(1, pose.data(), pose.size()).bindBlob(2, scanner.data(), scanner.size());
        return u.bind(3, scan.sourceFile.string()).bind(4, sourceChecksum).bind(5, scan.name).run();
    });
}

Status ProjectStore::removeScan(const std::string& name) {
    return atomically("remove_scan", [&]() -> Status {
        Stmt q(*db_, "DELETE FROM scans WHERE name = ?");
        if (auto st = q.bind(1, name).run(); !st) return st;
        if (sqlite3_changes(db_->get()) == 0) return fail(ErrorCode::NotFound, "no scan '" + name + "'");
        return {};
    });
}

Status ProjectStore::setScanPose(const std::string& name, const Eigen::Isometry3d& worldFromScan) {
    return atomically("scan_pose", [&]() -> Status {
        const auto pose = detail::poseBlob(worldFromScan);
        Stmt q(*db_, "UPDATE scans SET world_from_scan = ? WHERE name = ?");
        if (auto st = q.bindBlob(1, pose.data(), pose.size()).bind(2, name).run(); !st) return st;
        if (sqlite3_changes(db_->get()) == 0) return fail(ErrorCode::NotFound, "no scan '" + name + "'");
        return {};
    });
}

namespace {

// Reads and checks one scans row (columns as selected in kScanColumns).
constexpr const char* kScanColumns =
    "id, name, source_path, source_checksum, world_from_scan, scanner_origin, cloud_origin, point_count, fields, "
    "grid_rows, grid_cols, chunk_points, (SELECT COALESCE(SUM(length(data)), 0) FROM scan_chunks WHERE scan_id = scans.id)";

struct ScanRow {
    std::int64_t id = 0, chunkPoints = 0;
    ScanInfo info;
    Eigen::Vector3d cloudOrigin = Eigen::Vector3d::Zero();
};

Result<ScanRow> readScanRow(const Stmt& q, const std::string& subject) {
    ScanRow r;
    r.id = q.i64(0);
    auto& i = r.info;
    i.name = q.text(1);
    const std::string what = subject + ": scan '" + i.name + "'";
    i.sourcePath = q.text(2);
    i.sourceChecksum = q.text(3);
    auto pose = detail::poseFromBlob(q.blob(4), what);
    if (!pose) return pose.error();
    i.worldFromScan = *pose;
    auto scanner = detail::vecFromBlob(q.blob(5), what + ": scanner origin");
    if (!scanner) return scanner.error();
    i.scannerOrigin = *scanner;
    auto origin = detail::vecFromBlob(q.blob(6), what + ": cloud origin");
    if (!origin) return origin.error();
    r.cloudOrigin = *origin;
    const std::int64_t points = q.i64(7), rows = q.i64(9), cols = q.i64(10);
    r.chunkPoints = q.i64(11);
    if (points < 0 || points > kMaxScanPoints) return Error{ErrorCode::MalformedFile, what + ": bad point count " + std::to_string(points)};
    if (rows < 0 || cols < 0 || (rows == 0) != (cols == 0) || rows * cols > kMaxScanPoints * 4)
        return Error{ErrorCode::MalformedFile, what + ": bad grid " + std::to_string(rows) + " x " + std::to_string(cols)};
    if (r.chunkPoints < 1 || r.chunkPoints > kMaxChunkPoints)
        return Error{ErrorCode::MalformedFile, what + ": bad chunk size " + std::to_string(r.chunkPoints)};
    i.pointCount = std::uint64_t(points);
    i.gridRows = int(rows);
    i.gridCols = int(cols);
    i.fields = splitFields(q.text(8));
    if (i.fields.empty() || i.fields[0] != "xyz") return Error{ErrorCode::MalformedFile, what + ": fields '" + q.text(8) + "' lack xyz"};
    for (const auto& f : i.fields)
        if (!fieldDef(f)) return Error{ErrorCode::MalformedFile, what + ": unknown field '" + f + "'"};
    if ((rows > 0) != (std::find(i.fields.begin(), i.fields.end(), "grid") != i.fields.end()))
        return Error{ErrorCode::MalformedFile, what + ": grid size and grid field disagree"};
    i.storedBytes = std::uint64_t(q.i64(12));
    return r;
}

} // namespace

Result<std::vector<ScanInfo>> ProjectStore::scans() {
    std::vector<ScanInfo> out;
    Stmt q(*db_, (std::string("SELECT ") + kScanColumns + " FROM scans ORDER BY position").c_str());
    for (;;) {
        auto row = q.step();
        if (!row) return row.error();
        if (!*row) break;
        auto r = readScanRow(q, db_->subject());
        if (!r) return r.error();
        out.push_back(std::move(r->info));
    }
    return out;
}

Result<Scan> ProjectStore::loadScan(const std::string& name, const TaskContext& ctx) {
    ScanRow row;
    {
        Stmt q(*db_, (std::string("SELECT ") + kScanColumns + " FROM scans WHERE name = ?").c_str());
        q.bind(1, name);
        auto found = q.step();
        if (!found) return found.error();
        if (!*found) return fail(ErrorCode::NotFound, "no scan '" + name + "'");
        auto r = readScanRow(q, db_->subject());
        if (!r) return r.error();
        row = std::move(*r);
    }
    const std::string what = db_->subject() + ": scan '" + name + "'";
    const ScanInfo& info = row.info;
    const std::size_t n = info.pointCount, per = std::size_t(row.chunkPoints);
    const std::size_t cells = std::size_t(info.gridRows) * std::size_t(info.gridCols);

    // Check the chunk table against the scan row before sizing anything from it: every field
    // needs chunks 0..k-1 with the element counts the chunk size implies.
    struct Expected { const FieldDef* def; std::size_t count; };
    std::vector<Expected> fields;
    for (const auto& f : info.fields) fields.push_back({fieldDef(f), f == "grid" ? cells : n});
    {
        Stmt q(*db_, "SELECT field, chunk, element_count, codec FROM scan_chunks WHERE scan_id = ? ORDER BY field, chunk");
        q.bind(1, row.id);
        std::map<std::string, std::size_t> seen;
        for (;;) {
            auto r = q.step();
            if (!r) return r.error();
            if (!*r) break;
            const std::string field = q.text(0);
            const auto it = std::find_if(fields.begin(), fields.end(), [&](const Expected& e) { return field == e.def->name; });
            const std::string where = what + ", field " + field + ", chunk " + std::to_string(q.i64(1));
            if (it == fields.end()) return Error{ErrorCode::MalformedFile, where + ": field not listed for the scan"};
            const std::size_t k = seen[field]++;
            Transform t;
            if (q.i64(1) != std::int64_t(k)) return Error{ErrorCode::MalformedFile, where + ": chunk " + std::to_string(k) + " is missing"};
            if (!detail::parseCodecName(q.text(3), t) || t != it->def->transform)
                return Error{ErrorCode::MalformedFile, where + ": unknown codec '" + q.text(3) + "'"};
            const std::size_t expect = k * per < it->count ? std::min(per, it->count - k * per) : 0;
            if (q.i64(2) != std::int64_t(expect) || expect == 0)
                return Error{ErrorCode::MalformedFile, where + ": holds " + std::to_string(q.i64(2)) + " elements, expected " +
                                                           std::to_string(expect)};
        }
        for (const auto& e : fields)
            if (seen[e.def->name] != chunkCount(e.count, per))
                return Error{ErrorCode::MalformedFile, what + ", field " + e.def->name + ": " +
                                                           std::to_string(seen[e.def->name]) + " chunks, expected " +
                                                           std::to_string(chunkCount(e.count, per))};
    }

    Scan scan;
    scan.name = info.name;
    scan.sourceFile = info.sourcePath;
    scan.worldFromScan = info.worldFromScan;
    scan.scannerOrigin = info.scannerOrigin;
    Cloud& c = scan.cloud;
    c.origin = row.cloudOrigin;
    // No huge-page advice: as for Cloud::reserve, it made loads slower here (docs/benchmarks.md).
    c.positions.resize(n);
    for (const auto& f : info.fields) {
        if (f == "intensity") c.intensity.resize(n);
        if (f == "rgb") c.rgb.resize(n);
        if (f == "normals") c.normals.resize(n);
    }
    if (cells) {
        c.grid.rows = info.gridRows;
        c.grid.cols = info.gridCols;
        c.grid.cellToPoint.resize(cells);
    }
    const auto views = fieldViews(c);

    std::size_t totalBytes = 0, doneBytes = 0;
    for (const auto& v : views) totalBytes += v.count * v.def->elementSize;
    // Blobs are read with sqlite3_blob_read straight into reused slots: no SQLite-side copy of
    // each chunk and no fresh buffer per chunk.
    Stmt q(*db_, "SELECT id, field, chunk, element_count FROM scan_chunks WHERE scan_id = ? ORDER BY field, chunk");
    q.bind(1, row.id);
    std::array<detail::ByteBuffer, kCodersInFlight + 1> slots;
    sqlite3_blob* handle = nullptr;
    struct BlobClose { sqlite3_blob*& h; ~BlobClose() { if (h) sqlite3_blob_close(h); } } closeHandle{handle};
    std::deque<std::future<Status>> inFlight;
    Status firstError;
    auto settle = [&](std::size_t keep) {
        while (inFlight.size() > keep) {
            auto st = inFlight.front().get();
            inFlight.pop_front();
            if (!st && firstError) firstError = st;
        }
    };
    for (std::size_t job = 0;; ++job) {
        auto r = q.step();
        if (!r) { settle(0); return r.error(); }
        if (!*r) break;
        const std::int64_t rowid = q.i64(0);
        const std::string field = q.text(1);
        const auto view = std::find_if(views.begin(), views.end(), [&](const FieldView& v) { return field == v.def->name; });
        const std::size_t k = std::size_t(q.i64(2)), count = std::size_t(q.i64(3));
        std::string where = what + ", field " + field + ", chunk " + std::to_string(k);
        settle(kCodersInFlight - 1);
        if (!firstError) break;
        if (ctx.cancelled()) { settle(0); return Error{ErrorCode::Cancelled, what + ": loading cancelled"}; }
        const int rc = handle ? sqlite3_blob_reopen(handle, rowid)
                              : sqlite3_blob_open(db_->get(), "main", "scan_chunks", "data", rowid, 0, &handle);
        if (rc != SQLITE_OK) { settle(0); return fail(ErrorCode::Internal, where + ": cannot read"); }
        detail::ByteBuffer& slot = slots[job % slots.size()];
        slot.resize(std::size_t(sqlite3_blob_bytes(handle)));
        if (sqlite3_blob_read(handle, slot.data.get(), int(slot.size), 0) != SQLITE_OK) {
            settle(0);
            return fail(ErrorCode::Internal, where + ": cannot read");
        }
        std::uint8_t* dst = view->data + k * per * view->def->elementSize;
        const FieldDef* def = view->def;
        const std::span<const std::uint8_t> blob(slot.data.get(), slot.size);
        inFlight.push_back(detail::CoderThreads::instance().submit([blob, dst, count, def, where = std::move(where)] {
            return detail::decodeChunk(blob, dst, count, def->elementSize, def->transform, where);
        }));
        doneBytes += count * def->elementSize;
        ctx.report(totalBytes ? double(doneBytes) / double(totalBytes) : 1);
    }
    settle(0);
    if (!firstError) return firstError.error();
    if (auto st = c.validate(what); !st) return Error{ErrorCode::MalformedFile, st.error().message};
    ctx.report(1);
    return scan;
}

} // namespace scantag::project
