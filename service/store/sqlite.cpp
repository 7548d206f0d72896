#include "service/store/sqlite.h"

#include <cctype>
#include <cmath>
#include <utility>

namespace snowdem::service {

bool SqliteError::unavailable() const {
    switch (code & 0xff) {
        case SQLITE_FULL:
        case SQLITE_READONLY:
        case SQLITE_IOERR:
        case SQLITE_CANTOPEN:
        case SQLITE_BUSY:
        case SQLITE_LOCKED:
        case SQLITE_PERM:
        case SQLITE_NOLFS:
            return true;
        default:
            return false;
    }
}

namespace {

/// Opens `uri_or_path` with `flags`; throws SqliteError (closing the handle) on failure.
sqlite3* open_handle(const std::string& uri_or_path, int flags, const std::string& path) {
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(uri_or_path.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
    if (rc != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
        const int code = db ? sqlite3_extended_errcode(db) : rc;
        sqlite3_close_v2(db);
        throw SqliteError(code, "cannot open database '" + path + "': " + msg);
    }
    sqlite3_extended_result_codes(db, 1);
    return db;
}

/// "file:" URI of a path (RFC 3986 percent-encoding of what a URI path may not hold).
std::string file_uri(const std::string& path, const char* query) {
    static const char* hex = "0123456789ABCDEF";
    std::string uri = "file:";
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
            uri += static_cast<char>(c);
        } else {
            uri += '%';
            uri += hex[c >> 4];
            uri += hex[c & 15];
        }
    }
    return uri + "?" + query;
}

}  // namespace

Db::Db(const std::string& path, int busy_timeout_ms, OpenMode mode) : path_(path) {
    if (mode == OpenMode::read_only) {
        open_read_only(busy_timeout_ms);
        return;
    }
    db_ = open_handle(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, path);
    // SQLite opens a file it cannot write read-only without saying so; say it.
    if (sqlite3_db_readonly(db_, "main") == 1) {
        sqlite3_close_v2(db_);
        db_ = nullptr;
        throw SqliteError(SQLITE_READONLY, "database '" + path + "' cannot be written (read-only file or file system)");
    }
    sqlite3_busy_timeout(db_, busy_timeout_ms);
    try {
        // WAL: readers never block the writer. synchronous=FULL: an accepted job
        // survives power loss, not only a crash.
        exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;");
    } catch (...) {
        sqlite3_close_v2(db_);
        db_ = nullptr;
        throw;
    }
}

void Db::open_read_only(int busy_timeout_ms) {
    read_only_ = true;
    // A WAL file opened read-only needs its -shm file, or a directory to make it
    // in; on a read-only file system after a clean shutdown neither exists, and
    // only `immutable=1` (no locks, no -shm) reads it. Immutable is true there:
    // nothing can change the file while its file system is read-only, and the
    // pool drops these connections as soon as the file can be written again.
    for (const char* query : {"mode=ro", "immutable=1"}) {
        db_ = open_handle(file_uri(path_, query), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, path_);
        sqlite3_busy_timeout(db_, busy_timeout_ms);
        const int rc = sqlite3_exec(db_, "SELECT count(*) FROM sqlite_schema", nullptr, nullptr, nullptr);
        if (rc == SQLITE_OK) {
            exec("PRAGMA foreign_keys = ON;");
            return;
        }
        const int code = sqlite3_extended_errcode(db_);
        const std::string msg = sqlite3_errmsg(db_);
        sqlite3_close_v2(db_);
        db_ = nullptr;
        if ((code & 0xff) != SQLITE_CANTOPEN || std::string_view(query) != "mode=ro")
            throw SqliteError(code, "cannot read database '" + path_ + "' (read-only): " + msg);
    }
}

Db::~Db() { sqlite3_close_v2(db_); }

void Db::check(int rc, std::string_view context) const {
    if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
    throw SqliteError(sqlite3_extended_errcode(db_),
                      std::string(context) + ": " + sqlite3_errmsg(db_));
}

void Db::exec(std::string_view sql) {
    const std::string s(sql);
    char* err = nullptr;
    const int rc = sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err);
    if (rc != SQLITE_OK) {
        std::string msg = err ? err : sqlite3_errstr(rc);
        sqlite3_free(err);
        throw SqliteError(sqlite3_extended_errcode(db_), "sql failed: " + msg);
    }
}

Statement Db::prepare(std::string_view sql) { return Statement(*this, sql); }
std::int64_t Db::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
int Db::changes() const { return sqlite3_changes(db_); }

Statement::Statement(Db& db, std::string_view sql) : db_(&db) {
    db.check(sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr),
             "prepare");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::bind(int i, std::int64_t v) {
    db_->check(sqlite3_bind_int64(stmt_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, double v) {
    db_->check(sqlite3_bind_double(stmt_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
    db_->check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT), "bind");
    return *this;
}
Statement& Statement::bind_blob(int i, std::string_view bytes) {
    db_->check(sqlite3_bind_blob(stmt_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT),
               "bind");
    return *this;
}
Statement& Statement::bind_null(int i) {
    db_->check(sqlite3_bind_null(stmt_, i), "bind");
    return *this;
}
Statement& Statement::bind_finite(int i, double v) { return std::isfinite(v) ? bind(i, v) : bind_null(i); }

bool Statement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    db_->check(rc, "step");
    return false;
}

void Statement::run() {
    while (step()) {
    }
}

void Statement::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
std::int64_t Statement::int64(int col) const { return sqlite3_column_int64(stmt_, col); }
double Statement::real(int col) const { return sqlite3_column_double(stmt_, col); }
double Statement::real_or(int col, double if_null) const { return is_null(col) ? if_null : real(col); }

std::string Statement::text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}
std::optional<std::string> Statement::text_opt(int col) const {
    if (is_null(col)) return std::nullopt;
    return text(col);
}
std::optional<double> Statement::real_opt(int col) const {
    if (is_null(col)) return std::nullopt;
    return real(col);
}
std::string Statement::blob(int col) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}

Transaction::Transaction(Db& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
    if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
    db_.exec("COMMIT");
    done_ = true;
}

}  // namespace snowdem::service
