#pragma once
// Stores for the HTTP handler threads: one connection per concurrent user.
#include "service/store/store.h"

#include <memory>
#include <string>

namespace snowdem::service {

/// A pool of connections to the store at `spec` (a SQLite file, or a
/// postgresql:// URL).
///
/// A SQLite file that cannot be written at start (read-only file system or
/// file) puts the pool in read-only mode: it lends read-only Stores, so reads
/// are served and writes fail with SQLITE_READONLY (the API answers 503).
/// While in that mode, acquire() tries a writable connection again at most
/// every `kReopenInterval_s`; once one opens (and migrates) the pool is
/// writable again and its read-only Stores are dropped, without a restart.
class StorePool {
public:
    /// Seconds between two tries to open the file writable while read-only.
    static constexpr double kReopenInterval_s = 0.5;

    /// Opens and migrates the store once (fails early on a bad spec).
    explicit StorePool(std::string spec, int busy_timeout_ms = 5000);
    ~StorePool();

    /// RAII loan of a Store; returned to the pool on destruction.
    class Lease {
    public:
        Lease(StorePool& pool, std::unique_ptr<Store> store) : pool_(&pool), store_(std::move(store)) {}
        Lease(Lease&&) = default;
        ~Lease();
        Store& operator*() { return *store_; }
        Store* operator->() { return store_.get(); }

    private:
        StorePool* pool_;
        std::unique_ptr<Store> store_;
    };
    Lease acquire();
    const std::string& path() const { return path_; }
    /// True while the file cannot be written (see the class comment).
    bool read_only() const;

private:
    struct Impl;
    void try_writable();

    std::string path_;
    int busy_timeout_ms_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace snowdem::service
