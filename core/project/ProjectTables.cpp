// The small tables: metadata, picks, targets, registrations, tags, elements, corrections, fitted
// objects, review decisions, parameter sets and undo checkpoints. Each replace* rewrites its table
// in one savepoint; each reader checks what it reads, since a file is untrusted input.
#include "core/project/ProjectStore.h"

#include "core/project/Sqlite.h"
#include "core/project/StoredValues.h"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace scantag::project {

using detail::Stmt;

namespace {

// Reads every row of `q` through `row`, stopping at the first error.
template <typename F>
Status eachRow(Stmt& q, F&& row) {
    for (;;) {
        auto r = q.step();
        if (!r) return r.error();
        if (!*r) return {};
        if (auto st = row(); !st) return st;
    }
}

std::optional<double> optReal(const Stmt& q, int c) { return q.isNull(c) ? std::nullopt : std::optional<double>(q.f64(c)); }
std::optional<std::int64_t> optInt(const Stmt& q, int c) {
    return q.isNull(c) ? std::nullopt : std::optional<std::int64_t>(q.i64(c));
}

} // namespace

Status ProjectStore::setMetadata(const std::string& key, const std::string& value) {
    return atomically("metadata", [&]() -> Status {
        Stmt q(*db_, "INSERT INTO metadata(key, value) VALUES(?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
        return q.bind(1, key).bind(2, value).run();
    });
}

Result<std::map<std::string, std::string>> ProjectStore::metadata() {
    std::map<std::string, std::string> out;
    Stmt q(*db_, "SELECT key, value FROM metadata");
    if (auto st = eachRow(q, [&]() -> Status { out[q.text(0)] = q.text(1); return {}; }); !st) return st.error();
    return out;
}

Status ProjectStore::replacePicks(std::span<const registration::Pick> picks) {
    return atomically("picks", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM picks"); !st) return st;
        Stmt q(*db_, "INSERT INTO picks(seq, target, scan, x_m, y_m, z_m) VALUES(?, ?, ?, ?, ?, ?)");
        for (std::size_t i = 0; i < picks.size(); ++i) {
            const auto& p = picks[i];
            if (!p.local.allFinite()) return fail(ErrorCode::InvalidArgument, "pick " + p.target + " has a non-finite position");
            if (auto st = q.bind(1, i).bind(2, p.target).bind(3, p.scan).bind(4, p.local.x()).bind(5, p.local.y())
                              .bind(6, p.local.z()).run();
                !st)
                return st;
        }
        return {};
    });
}

Result<std::vector<registration::Pick>> ProjectStore::picks() {
    std::vector<registration::Pick> out;
    Stmt q(*db_, "SELECT target, scan, x_m, y_m, z_m FROM picks ORDER BY seq");
    auto st = eachRow(q, [&]() -> Status {
        registration::Pick p{q.text(0), q.text(1), {q.f64(2), q.f64(3), q.f64(4)}};
        if (!p.local.allFinite()) return fail(ErrorCode::MalformedFile, "pick " + p.target + ": non-finite position");
        out.push_back(std::move(p));
        return {};
    });
    if (!st) return st.error();
    return out;
}

Status ProjectStore::replaceTargets(std::span<const Target> targets) {
    return atomically("targets", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM targets"); !st) return st;
        Stmt q(*db_, "INSERT INTO targets(seq, id, display_name, excluded) VALUES(?, ?, ?, ?)");
        for (std::size_t i = 0; i < targets.size(); ++i)
            if (auto st = q.bind(1, i).bind(2, targets[i].id).bind(3, targets[i].displayName)
                              .bind(4, targets[i].excluded ? 1 : 0).run();
                !st)
                return st;
        return {};
    });
}

Result<std::vector<Target>> ProjectStore::targets() {
    std::vector<Target> out;
    Stmt q(*db_, "SELECT id, display_name, excluded FROM targets ORDER BY seq");
    auto st = eachRow(q, [&]() -> Status { out.push_back({q.text(0), q.text(1), q.i64(2) != 0}); return {}; });
    if (!st) return st.error();
    return out;
}

Result<std::int64_t> ProjectStore::addRegistration(const RegistrationRecord& r) {
    std::int64_t id = 0;
    auto st = atomically("registration", [&]() -> Status {
        Stmt q(*db_, "INSERT INTO registrations(label, method, rms_m) VALUES(?, ?, ?)");
        if (auto s = q.bind(1, r.label).bind(2, r.method).bind(3, r.rmsM).run(); !s) return s;
        id = sqlite3_last_insert_rowid(db_->get());
        Stmt p(*db_, "INSERT INTO registration_poses(registration_id, seq, scan, world_from_scan, reason) VALUES(?, ?, ?, ?, ?)");
        for (std::size_t i = 0; i < r.poses.size(); ++i) {
            const auto& pose = r.poses[i];
            p.bind(1, id).bind(2, i).bind(3, pose.scan).bind(5, pose.reason);
            std::array<std::uint8_t, 128> blob{};
            if (pose.worldFromScan) {
                blob = detail::poseBlob(*pose.worldFromScan);
                p.bindBlob(4, blob.data(), blob.size());
            } else {
                p.bindNull(4);
            }
            if (auto s = p.run(); !s) return s;
        }
        Stmt t(*db_, "INSERT INTO registration_targets(registration_id, seq, target, observations, residual_m) VALUES(?, ?, ?, ?, ?)");
        for (std::size_t i = 0; i < r.targets.size(); ++i)
            if (auto s = t.bind(1, id).bind(2, i).bind(3, r.targets[i].id).bind(4, r.targets[i].observations)
                             .bind(5, r.targets[i].residualM).run();
                !s)
                return s;
        return {};
    });
    if (!st) return st.error();
    return id;
}

Status ProjectStore::clearRegistrations() {
    return atomically("registrations", [&]() -> Status { return db_->exec("DELETE FROM registrations"); });
}

Result<std::vector<RegistrationRecord>> ProjectStore::registrations() {
    std::vector<RegistrationRecord> out;
    Stmt q(*db_, "SELECT id, label, method, rms_m FROM registrations ORDER BY id");
    auto st = eachRow(q, [&]() -> Status {
        RegistrationRecord r;
        r.id = q.i64(0);
        r.label = q.text(1);
        r.method = q.text(2);
        r.rmsM = q.f64(3);
        const std::string what = "registration " + std::to_string(r.id);
        Stmt p(*db_, "SELECT scan, world_from_scan, reason FROM registration_poses WHERE registration_id = ? ORDER BY seq");
        p.bind(1, r.id);
        if (auto s = eachRow(p, [&]() -> Status {
                RegisteredPose pose{p.text(0), std::nullopt, p.text(2)};
                if (!p.isNull(1)) {
                    auto m = detail::poseFromBlob(p.blob(1), db_->subject() + ": " + what + ", scan " + pose.scan);
                    if (!m) return m.error();
                    pose.worldFromScan = *m;
                }
                r.poses.push_back(std::move(pose));
                return {};
            });
            !s)
            return s;
        Stmt t(*db_, "SELECT target, observations, residual_m FROM registration_targets WHERE registration_id = ? ORDER BY seq");
        t.bind(1, r.id);
        if (auto s = eachRow(t, [&]() -> Status {
                r.targets.push_back({t.text(0), int(t.i64(1)), t.f64(2)});
                return {};
            });
            !s)
            return s;
        out.push_back(std::move(r));
        return {};
    });
    if (!st) return st.error();
    return out;
}

Status ProjectStore::replaceTags(std::span<const rfid::TagRecord> tags) {
    return atomically("tags", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM tags"); !st) return st;
        Stmt q(*db_, "INSERT INTO tags VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
        for (std::size_t i = 0; i < tags.size(); ++i) {
            const auto& t = tags[i];
            if (auto issue = rfid::validateTag(t))
                return fail(ErrorCode::InvalidArgument, "tag " + std::to_string(i + 1) + " (" + t.epc + "), " +
                                                            issue->column + ": " + issue->problem);
            q.bind(1, i).bind(2, t.epc).bind(3, rfid::toString(t.element)).bind(4, rfid::toString(t.kind));
            for (int f = 0; f < int(rfid::Field::Openings); ++f) q.bindOpt(5 + f, t.dimension(rfid::Field(f)));
            auto wide = [](const std::optional<int>& v) {
                return v ? std::optional<std::int64_t>(*v) : std::nullopt;
            };
            q.bindOpt(13, wide(t.openings));
            if (t.colour) q.bind(14, rfid::toHex(*t.colour)); else q.bindNull(14);
            for (int k = 0; k < 3; ++k)
                q.bindOpt(15 + k, t.position ? std::optional<double>((*t.position)[k]) : std::nullopt);
            q.bind(18, t.label).bindOpt(19, t.rssiDbm);
            q.bindOpt(20, wide(t.antenna)).bindOpt(21, wide(t.readCount));
            q.bindOpt(22, t.firstSeenUs).bindOpt(23, t.lastSeenUs);
            if (auto st = q.run(); !st) return st;
        }
        return {};
    });
}

Result<std::vector<rfid::TagRecord>> ProjectStore::tags() {
    std::vector<rfid::TagRecord> out;
    Stmt q(*db_, "SELECT * FROM tags ORDER BY seq");
    auto st = eachRow(q, [&]() -> Status {
        const std::string what = "tag " + std::to_string(out.size() + 1);
        rfid::TagRecord t;
        t.epc = q.text(1);
        const auto element = rfid::parseElement(q.text(2));
        const auto kind = rfid::parseKind(q.text(3));
        if (!element || !kind) return fail(ErrorCode::MalformedFile, what + ": unknown element or kind");
        t.element = *element;
        t.kind = *kind;
        for (int f = 0; f < int(rfid::Field::Openings); ++f) t.dimension(rfid::Field(f)) = optReal(q, 4 + f);
        auto narrow = [](std::optional<std::int64_t> v) -> std::optional<int> {
            if (!v || *v < INT32_MIN || *v > INT32_MAX) return v ? std::optional<int>(-1) : std::nullopt;
            return int(*v);
        };
        t.openings = narrow(optInt(q, 12));
        if (!q.isNull(13)) {
            t.colour = rfid::parseHexColour(q.text(13));
            if (!t.colour) return fail(ErrorCode::MalformedFile, what + ": bad colour '" + q.text(13) + "'");
        }
        if (!q.isNull(14) || !q.isNull(15) || !q.isNull(16)) {
            if (q.isNull(14) || q.isNull(15) || q.isNull(16)) return fail(ErrorCode::MalformedFile, what + ": partial position");
            t.position = Eigen::Vector3d(q.f64(14), q.f64(15), q.f64(16));
        }
        t.label = q.text(17);
        t.rssiDbm = optReal(q, 18);
        t.antenna = narrow(optInt(q, 19));
        t.readCount = narrow(optInt(q, 20));
        t.firstSeenUs = optInt(q, 21);
        t.lastSeenUs = optInt(q, 22);
        if (auto issue = rfid::validateTag(t))
            return fail(ErrorCode::MalformedFile, what + ", " + issue->column + ": " + issue->problem);
        out.push_back(std::move(t));
        return {};
    });
    if (!st) return st.error();
    return out;
}

namespace {
const char* insertSql(const char* table) {
    if (std::string_view(table) == "elements") return "INSERT INTO elements(id, type, json) VALUES(?, ?, ?)";
    return "INSERT INTO fitted_objects(id, type, json) VALUES(?, ?, ?)";
}
} // namespace

Status ProjectStore::replaceElements(std::span<const JsonRecord> elements) {
    return atomically("elements", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM elements"); !st) return st;
        Stmt q(*db_, insertSql("elements"));
        for (const auto& e : elements) {
            if (auto st = checkJson(e.json, "element " + std::to_string(e.id)); !st) return st;
            if (auto st = q.bind(1, e.id).bind(2, e.type).bind(3, e.json).run(); !st) return st;
        }
        return {};
    });
}

Status ProjectStore::replaceFittedObjects(std::span<const JsonRecord> objects) {
    return atomically("objects", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM fitted_objects"); !st) return st;
        Stmt q(*db_, insertSql("fitted_objects"));
        for (const auto& e : objects) {
            if (auto st = checkJson(e.json, "fitted object " + std::to_string(e.id)); !st) return st;
            if (auto st = q.bind(1, e.id).bind(2, e.type).bind(3, e.json).run(); !st) return st;
        }
        return {};
    });
}

namespace {
Result<std::vector<JsonRecord>> readJsonTable(detail::Db& db, const char* sql, const char* what) {
    std::vector<JsonRecord> out;
    Stmt q(db, sql);
    auto st = eachRow(q, [&]() -> Status {
        JsonRecord r{q.i64(0), q.text(1), q.text(2)};
        if (!nlohmann::json::accept(r.json))
            return Error{ErrorCode::MalformedFile, db.subject() + ": " + what + " " + std::to_string(r.id) + ": not valid JSON"};
        out.push_back(std::move(r));
        return {};
    });
    if (!st) return st.error();
    return out;
}
} // namespace

Result<std::vector<JsonRecord>> ProjectStore::elements() {
    return readJsonTable(*db_, "SELECT id, type, json FROM elements ORDER BY id", "element");
}

Result<std::vector<JsonRecord>> ProjectStore::fittedObjects() {
    return readJsonTable(*db_, "SELECT id, type, json FROM fitted_objects ORDER BY id", "fitted object");
}

Status ProjectStore::replaceCorrections(std::span<const Correction> corrections) {
    return atomically("corrections", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM corrections"); !st) return st;
        Stmt q(*db_, "INSERT INTO corrections(id, element_id, type, json) VALUES(?, ?, ?, ?)");
        for (const auto& c : corrections) {
            if (auto st = checkJson(c.json, "correction " + std::to_string(c.id)); !st) return st;
            if (auto st = q.bind(1, c.id).bind(2, c.elementId).bind(3, c.type).bind(4, c.json).run(); !st) return st;
        }
        return {};
    });
}

Result<std::vector<Correction>> ProjectStore::corrections() {
    std::vector<Correction> out;
    Stmt q(*db_, "SELECT id, element_id, type, json FROM corrections ORDER BY id");
    auto st = eachRow(q, [&]() -> Status {
        Correction c{q.i64(0), q.i64(1), q.text(2), q.text(3)};
        if (!nlohmann::json::accept(c.json)) return fail(ErrorCode::MalformedFile, "correction " + std::to_string(c.id) + ": not valid JSON");
        out.push_back(std::move(c));
        return {};
    });
    if (!st) return st.error();
    return out;
}

Status ProjectStore::replaceReviewDecisions(std::span<const ReviewDecision> decisions) {
    return atomically("reviews", [&]() -> Status {
        if (auto st = db_->exec("DELETE FROM review_decisions"); !st) return st;
        Stmt q(*db_, "INSERT INTO review_decisions(object_id, decision, note) VALUES(?, ?, ?)");
        for (const auto& d : decisions)
            if (auto st = q.bind(1, d.objectId).bind(2, toString(d.decision)).bind(3, d.note).run(); !st) return st;
        return {};
    });
}

Result<std::vector<ReviewDecision>> ProjectStore::reviewDecisions() {
    std::vector<ReviewDecision> out;
    Stmt q(*db_, "SELECT object_id, decision, note FROM review_decisions ORDER BY object_id");
    auto st = eachRow(q, [&]() -> Status {
        const std::string d = q.text(1);
        ReviewDecision r{q.i64(0), Decision::Pending, q.text(2)};
        if (d == "accepted") r.decision = Decision::Accepted;
        else if (d == "rejected") r.decision = Decision::Rejected;
        else if (d != "pending") return fail(ErrorCode::MalformedFile, "review decision '" + d + "'");
        out.push_back(std::move(r));
        return {};
    });
    if (!st) return st.error();
    return out;
}

Status ProjectStore::saveParameterSet(const ParameterSet& params) {
    return atomically("params", [&]() -> Status {
        Stmt q(*db_, "INSERT INTO parameter_sets(name, json) VALUES(?, ?) ON CONFLICT(name) DO UPDATE SET json = excluded.json");
        return q.bind(1, params.name()).bind(2, params.toJson()).run();
    });
}

Result<std::map<std::string, std::string>> ProjectStore::parameterSets() {
    std::map<std::string, std::string> out;
    Stmt q(*db_, "SELECT name, json FROM parameter_sets");
    auto st = eachRow(q, [&]() -> Status {
        if (!nlohmann::json::accept(q.text(1))) return fail(ErrorCode::MalformedFile, "parameter set '" + q.text(0) + "': not valid JSON");
        out[q.text(0)] = q.text(1);
        return {};
    });
    if (!st) return st.error();
    return out;
}

Status ProjectStore::loadParameterSet(ParameterSet& into) {
    Stmt q(*db_, "SELECT json FROM parameter_sets WHERE name = ?");
    q.bind(1, into.name());
    auto row = q.step();
    if (!row) return row.error();
    if (!*row) return fail(ErrorCode::NotFound, "no parameter set '" + into.name() + "'");
    if (auto st = into.fromJson(q.text(0)); !st)
        return Error{ErrorCode::MalformedFile, db_->subject() + ": " + st.error().message};
    return {};
}

Status ProjectStore::addUndoCheckpoint(const UndoCheckpoint& c) {
    return atomically("undo", [&]() -> Status {
        Stmt q(*db_, "INSERT OR REPLACE INTO undo_checkpoints(sequence, label, data) VALUES(?, ?, ?)");
        return q.bind(1, c.sequence).bind(2, c.label).bindBlob(3, c.data.data(), c.data.size()).run();
    });
}

Status ProjectStore::trimUndoCheckpoints(std::int64_t keepFromSequence) {
    return atomically("undo_trim", [&]() -> Status {
        Stmt q(*db_, "DELETE FROM undo_checkpoints WHERE sequence < ?");
        return q.bind(1, keepFromSequence).run();
    });
}

Result<std::vector<UndoCheckpoint>> ProjectStore::undoCheckpoints() {
    std::vector<UndoCheckpoint> out;
    Stmt q(*db_, "SELECT sequence, label, data FROM undo_checkpoints ORDER BY sequence");
    auto st = eachRow(q, [&]() -> Status {
        const auto b = q.blob(2);
        out.push_back({q.i64(0), q.text(1), std::string(reinterpret_cast<const char*>(b.data()), b.size())});
        return {};
    });
    if (!st) return st.error();
    return out;
}

} // namespace scantag::project
