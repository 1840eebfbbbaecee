#include "core/project/Sqlite.h"

namespace scantag::project::detail {

Db::~Db() { close(); }

Db& Db::operator=(Db&& o) noexcept {
    if (this != &o) {
        close();
        db_ = o.db_;
        subject_ = std::move(o.subject_);
        o.db_ = nullptr;
    }
    return *this;
}

void Db::close() {
    if (db_) sqlite3_close_v2(db_);
    db_ = nullptr;
}

Result<Db> Db::open(const std::string& file, int flags, std::string subject) {
    Db db;
    db.subject_ = std::move(subject);
    const int rc = sqlite3_open_v2(file.c_str(), &db.db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
    if (rc != SQLITE_OK) {
        const std::string msg = db.db_ ? sqlite3_errmsg(db.db_) : sqlite3_errstr(rc);
        return Error{rc == SQLITE_CANTOPEN ? ErrorCode::IoError : ErrorCode::MalformedFile,
                     db.subject_ + ": cannot open: " + msg};
    }
    sqlite3_extended_result_codes(db.db_, 1);
    // A second connection (a GUI reader while a save runs) waits instead of failing at once.
    sqlite3_busy_timeout(db.db_, 5000);
    return db;
}

Error Db::error(ErrorCode code, std::string_view what) const {
    const int rc = db_ ? sqlite3_errcode(db_) : SQLITE_ERROR;
    const int primary = rc & 0xFF;
    if (code == ErrorCode::Internal) {
        // Our SQL is fixed and tested, so an SQL-level failure on a file that passed validation
        // means the file's schema or pages are damaged.
        switch (primary) {
        case SQLITE_CORRUPT: case SQLITE_NOTADB: case SQLITE_ERROR: case SQLITE_SCHEMA: case SQLITE_FORMAT:
        case SQLITE_RANGE:
            code = ErrorCode::MalformedFile;
            break;
        case SQLITE_IOERR: case SQLITE_FULL: case SQLITE_READONLY: case SQLITE_CANTOPEN: case SQLITE_BUSY:
        case SQLITE_LOCKED: case SQLITE_PERM: case SQLITE_NOMEM: case SQLITE_PROTOCOL:
            code = ErrorCode::IoError;
            break;
        case SQLITE_CONSTRAINT: case SQLITE_MISMATCH: case SQLITE_TOOBIG:
            code = ErrorCode::InvalidArgument;
            break;
        default:
            break;
        }
    }
    std::string msg = subject_ + ": " + std::string(what);
    if (db_) msg += std::string(": ") + sqlite3_errmsg(db_);
    return Error{code, std::move(msg)};
}

Status Db::exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        Error e = error(ErrorCode::Internal, "SQL failed");
        sqlite3_free(err);
        return e;
    }
    return {};
}

Result<std::int64_t> Db::pragmaInt(const std::string& name) {
    Stmt s(*this, ("PRAGMA " + name).c_str());
    if (!s.prepared()) return s.prepareError();
    auto row = s.step();
    if (!row) return row.error();
    if (!*row) return error(ErrorCode::MalformedFile, "PRAGMA " + name + " gave no value");
    return s.i64(0);
}

Stmt::Stmt(Db& db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db.get(), sql, -1, &s_, nullptr) != SQLITE_OK) {
        prepErr_ = db.error(ErrorCode::Internal, "cannot prepare statement");
        s_ = nullptr;
    }
}

Stmt::~Stmt() {
    if (s_) sqlite3_finalize(s_);
}

Stmt& Stmt::bind(int i, std::int64_t v) { sqlite3_bind_int64(s_, i, v); return *this; }
Stmt& Stmt::bind(int i, double v) { sqlite3_bind_double(s_, i, v); return *this; }
Stmt& Stmt::bind(int i, std::string_view t) {
    sqlite3_bind_text64(s_, i, t.data(), t.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
    return *this;
}
Stmt& Stmt::bindBlob(int i, const void* data, std::size_t size) {
    // SQLITE_STATIC: callers keep the buffer alive until step(); saves a copy of every chunk.
    sqlite3_bind_blob64(s_, i, size ? data : "", size, SQLITE_STATIC);
    return *this;
}
Stmt& Stmt::bindNull(int i) { sqlite3_bind_null(s_, i); return *this; }

Result<bool> Stmt::step() {
    if (!s_) return prepErr_;
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    return db_.error(ErrorCode::Internal, "statement failed");
}

Status Stmt::run() {
    auto r = step();
    if (!r) return r.error();
    reset();
    return {};
}

void Stmt::reset() {
    if (!s_) return;
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
}

std::string Stmt::text(int c) const {
    const auto* p = sqlite3_column_text(s_, c);
    return p ? std::string(reinterpret_cast<const char*>(p), std::size_t(sqlite3_column_bytes(s_, c))) : std::string();
}

std::span<const std::uint8_t> Stmt::blob(int c) const {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s_, c));
    return {p, p ? std::size_t(sqlite3_column_bytes(s_, c)) : 0};
}

} // namespace scantag::project::detail
