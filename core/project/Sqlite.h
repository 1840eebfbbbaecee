#pragma once
// Private to core/project: a thin RAII layer over the SQLite C API. Errors carry SQLite's message
// and are turned into scantag Errors naming the project file by the caller (ProjectStore).
#include "core/base/Result.h"

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace scantag::project::detail {

class Db {
public:
    Db() = default;
    ~Db();
    Db(const Db&) = delete;
    Db& operator=(const Db&) = delete;
    Db(Db&& o) noexcept : db_(o.db_), subject_(std::move(o.subject_)) { o.db_ = nullptr; }
    Db& operator=(Db&& o) noexcept;

    // `subject` prefixes every error, e.g. "project: room.stproj".
    static Result<Db> open(const std::string& file, int flags, std::string subject);
    sqlite3* get() const { return db_; }
    const std::string& subject() const { return subject_; }
    Status exec(const std::string& sql);
    Result<std::int64_t> pragmaInt(const std::string& name);
    Error error(ErrorCode code, std::string_view what) const; // "<subject>: <what>: <sqlite message>"
    void close();

private:
    sqlite3* db_ = nullptr;
    std::string subject_;
};

// A prepared statement; bind indices start at 1, column indices at 0.
class Stmt {
public:
    Stmt(Db& db, const char* sql);
    ~Stmt();
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;

    bool prepared() const { return s_ != nullptr; }
    const Error& prepareError() const { return prepErr_; }

    Stmt& bind(int i, std::int64_t v);
    Stmt& bind(int i, int v) { return bind(i, std::int64_t(v)); }
    Stmt& bind(int i, std::size_t v) { return bind(i, std::int64_t(v)); }
    Stmt& bind(int i, double v);
    Stmt& bind(int i, std::string_view text);
    Stmt& bindBlob(int i, const void* data, std::size_t size);
    Stmt& bindNull(int i);
    template <typename T>
    Stmt& bindOpt(int i, const std::optional<T>& v) { return v ? bind(i, *v) : bindNull(i); }

    // Row available: true; done: false; error: Error.
    Result<bool> step();
    Status run(); // step to completion, expecting no rows
    void reset();

    bool isNull(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
    std::int64_t i64(int c) const { return sqlite3_column_int64(s_, c); }
    double f64(int c) const { return sqlite3_column_double(s_, c); }
    std::string text(int c) const;
    std::span<const std::uint8_t> blob(int c) const;
    int type(int c) const { return sqlite3_column_type(s_, c); }

private:
    Db& db_;
    sqlite3_stmt* s_ = nullptr;
    Error prepErr_;
};

} // namespace scantag::project::detail
