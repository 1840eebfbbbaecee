#include "core/project/ProjectSchema.h"

#include "core/project/Sqlite.h"

namespace scantag::project::detail {

const char* schemaSql() {
    // Poses and origins are little-endian double blobs (16 and 3 values): exact, and compact.
    // STRICT tables make SQLite refuse a value of the wrong type instead of storing it anyway.
    return R"sql(
CREATE TABLE metadata(key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT;
CREATE TABLE scans(
  id INTEGER PRIMARY KEY,
  position INTEGER NOT NULL,
  name TEXT NOT NULL UNIQUE,
  source_path TEXT NOT NULL,
  source_checksum TEXT NOT NULL,
  world_from_scan BLOB NOT NULL,
  scanner_origin BLOB NOT NULL,
  cloud_origin BLOB NOT NULL,
  point_count INTEGER NOT NULL,
  fields TEXT NOT NULL,
  grid_rows INTEGER NOT NULL,
  grid_cols INTEGER NOT NULL,
  chunk_points INTEGER NOT NULL) STRICT;
CREATE TABLE scan_chunks(
  id INTEGER PRIMARY KEY,
  scan_id INTEGER NOT NULL REFERENCES scans(id) ON DELETE CASCADE,
  field TEXT NOT NULL,
  chunk INTEGER NOT NULL,
  element_count INTEGER NOT NULL,
  codec TEXT NOT NULL,
  data BLOB NOT NULL,
  UNIQUE(scan_id, field, chunk)) STRICT;
CREATE TABLE picks(
  seq INTEGER PRIMARY KEY, target TEXT NOT NULL, scan TEXT NOT NULL,
  x_m REAL NOT NULL, y_m REAL NOT NULL, z_m REAL NOT NULL) STRICT;
CREATE TABLE targets(
  seq INTEGER PRIMARY KEY, id TEXT NOT NULL UNIQUE, display_name TEXT NOT NULL,
  excluded INTEGER NOT NULL CHECK(excluded IN (0, 1))) STRICT;
CREATE TABLE registrations(
  id INTEGER PRIMARY KEY, label TEXT NOT NULL, method TEXT NOT NULL, rms_m REAL NOT NULL) STRICT;
CREATE TABLE registration_poses(
  registration_id INTEGER NOT NULL REFERENCES registrations(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL, scan TEXT NOT NULL, world_from_scan BLOB, reason TEXT NOT NULL,
  PRIMARY KEY(registration_id, seq)) STRICT;
CREATE TABLE registration_targets(
  registration_id INTEGER NOT NULL REFERENCES registrations(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL, target TEXT NOT NULL, observations INTEGER NOT NULL, residual_m REAL NOT NULL,
  PRIMARY KEY(registration_id, seq)) STRICT;
CREATE TABLE tags(
  seq INTEGER PRIMARY KEY, epc TEXT NOT NULL, element TEXT NOT NULL, kind TEXT NOT NULL,
  length_m REAL, width_m REAL, height_m REAL, depth_m REAL, area_m2 REAL, volume_m3 REAL,
  leg_length_m REAL, leg_separation_m REAL, openings INTEGER, colour TEXT,
  x REAL, y REAL, z REAL, label TEXT NOT NULL,
  rssi_dbm REAL, antenna INTEGER, read_count INTEGER, first_seen_us INTEGER, last_seen_us INTEGER) STRICT;
CREATE TABLE elements(id INTEGER PRIMARY KEY, type TEXT NOT NULL, json TEXT NOT NULL) STRICT;
CREATE TABLE corrections(
  id INTEGER PRIMARY KEY, element_id INTEGER NOT NULL, type TEXT NOT NULL, json TEXT NOT NULL) STRICT;
CREATE TABLE fitted_objects(id INTEGER PRIMARY KEY, type TEXT NOT NULL, json TEXT NOT NULL) STRICT;
CREATE TABLE review_decisions(
  object_id INTEGER PRIMARY KEY,
  decision TEXT NOT NULL CHECK(decision IN ('pending', 'accepted', 'rejected')),
  note TEXT NOT NULL) STRICT;
CREATE TABLE parameter_sets(name TEXT PRIMARY KEY, json TEXT NOT NULL) STRICT;
CREATE TABLE undo_checkpoints(sequence INTEGER PRIMARY KEY, label TEXT NOT NULL, data BLOB NOT NULL) STRICT;
)sql";
}

std::span<const Migration> builtinMigrations() { return {}; }

Status migrate(Db& db, int fromVersion, int toVersion, std::span<const Migration> steps) {
    for (int v = fromVersion; v < toVersion; ++v) {
        const Migration* step = nullptr;
        for (const auto& m : steps)
            if (m.fromVersion == v) step = &m;
        if (!step)
            return Error{ErrorCode::UnsupportedFormat, db.subject() + ": no migration from schema version " +
                                                           std::to_string(v) + " to " + std::to_string(v + 1)};
        if (auto st = db.exec(step->sql); !st)
            return Error{st.error().code, db.subject() + ": migration from schema version " + std::to_string(v) +
                                              " failed: " + st.error().message};
    }
    return db.exec("PRAGMA user_version = " + std::to_string(toVersion));
}

} // namespace scantag::project::detail
