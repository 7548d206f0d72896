#pragma once
// Thin RAII layer over the SQLite C API: a connection, a prepared statement,
// and a transaction that rolls back unless committed.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace snowdem::service {

/// Any SQLite failure. `code` is the extended result code.
struct SqliteError : std::runtime_error {
    SqliteError(int code, const std::string& what) : std::runtime_error(what), code(code) {}
    int code;
    /// The store cannot take writes now (disk full, read-only, I/O error, locked):
    /// the API answers 503 and the caller may retry later.
    bool unavailable() const;
};

class Statement;

/// How a connection opens its file.
enum class OpenMode {
    read_write,  ///< creates the file if needed, sets WAL; throws SQLITE_READONLY if it cannot write
    read_only,   ///< never writes: the file exists and its file system (or the file) cannot be written
};

/// One connection. Opened with WAL, busy timeout, foreign keys on.
class Db {
public:
    /// Opens the database file; `busy_timeout_ms` covers lock waits.
    explicit Db(const std::string& path, int busy_timeout_ms = 5000, OpenMode mode = OpenMode::read_write);
    ~Db();
    Db(const Db&) = delete;
    Db& operator=(const Db&) = delete;

    /// Runs one or more statements without results.
    void exec(std::string_view sql);
    Statement prepare(std::string_view sql);
    std::int64_t last_insert_rowid() const;
    int changes() const;
    sqlite3* handle() const { return db_; }
    const std::string& path() const { return path_; }
    /// True for a read_only connection: every write fails with SQLITE_READONLY.
    bool read_only() const { return read_only_; }

    /// Throws SqliteError for `rc` unless it is SQLITE_OK/ROW/DONE.
    void check(int rc, std::string_view context) const;

private:
    void open_read_only(int busy_timeout_ms);

    sqlite3* db_ = nullptr;
    std::string path_;
    bool read_only_ = false;
};

/// A prepared statement: bind (1-based), step, read columns (0-based), reset.
class Statement {
public:
    Statement(Db& db, std::string_view sql);
    ~Statement();
    Statement(Statement&& other) noexcept;
    Statement& operator=(Statement&&) = delete;
    Statement(const Statement&) = delete;

    Statement& bind(int i, std::int64_t v);
    Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
    Statement& bind(int i, double v);
    Statement& bind(int i, std::string_view v);
    Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
    Statement& bind_blob(int i, std::string_view bytes);
    Statement& bind_null(int i);
    /// NaN and infinities are stored as NULL (SQLite would store NaN as NULL anyway).
    Statement& bind_finite(int i, double v);
    template <class T>
    Statement& bind(int i, const std::optional<T>& v) { return v ? bind(i, *v) : bind_null(i); }

    /// Advances; true while a row is available.
    bool step();
    /// Steps to completion, expecting no rows.
    void run();
    void reset();

    bool is_null(int col) const;
    std::int64_t int64(int col) const;
    double real(int col) const;
    /// NULL reads as `if_null`.
    double real_or(int col, double if_null) const;
    std::string text(int col) const;
    std::optional<std::string> text_opt(int col) const;
    std::optional<double> real_opt(int col) const;
    std::string blob(int col) const;

private:
    Db* db_;
    sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE (takes the write lock up front, so busy_timeout applies: a
/// deferred transaction's lock upgrade fails at once with SQLITE_BUSY).
/// Rolls back in the destructor unless commit() was called.
class Transaction {
public:
    explicit Transaction(Db& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Db& db_;
    bool done_ = false;
};

}  // namespace snowdem::service
