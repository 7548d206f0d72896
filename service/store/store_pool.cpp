#include "service/store/store_pool.h"

#include "service/common/log.h"
#include "service/store/open_store.h"
#include "service/store/sqlite_store.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <vector>

namespace snowdem::service {

struct StorePool::Impl {
    std::mutex mutex;
    std::vector<std::unique_ptr<Store>> idle;
    std::atomic<bool> read_only{false};
    std::atomic<bool> reopening{false};      ///< one try_writable() at a time
    std::atomic<double> next_reopen_s{0.0};  ///< steady seconds of the next try
};

namespace {

double steady_now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Errors of a file that exists but cannot be written now: serve it read-only.
bool cannot_write(const SqliteError& e) {
    switch (e.code & 0xff) {
        case SQLITE_READONLY:
        case SQLITE_CANTOPEN:
        case SQLITE_PERM:
        case SQLITE_IOERR:
        case SQLITE_FULL:
            return true;
        default:
            return false;
    }
}

}  // namespace

StorePool::StorePool(std::string spec, int busy_timeout_ms)
    : path_(std::move(spec)), busy_timeout_ms_(busy_timeout_ms), impl_(std::make_unique<Impl>()) {
    try {
        impl_->idle.push_back(open_store(path_, busy_timeout_ms_));  // migrates once, fails early
    } catch (const SqliteError& e) {
        if (!cannot_write(e)) throw;
        try {
            impl_->idle.push_back(std::make_unique<SqliteStore>(SqliteStore::ReadOnly{}, path_, busy_timeout_ms_));
        } catch (const std::exception& ro) {
            throw SqliteError(e.code, std::string(e.what()) + "; read-only neither: " + ro.what());
        }
        impl_->read_only = true;
        impl_->next_reopen_s = steady_now_s() + kReopenInterval_s;
        log_line("store", std::string("'") + printable_store_spec(path_) + "' cannot be written (" + e.what() +
                              "): serving reads, answering writes 503 until it can");
    }
}

StorePool::~StorePool() = default;

bool StorePool::read_only() const { return impl_->read_only; }

void StorePool::try_writable() {
    if (steady_now_s() < impl_->next_reopen_s || impl_->reopening.exchange(true)) return;
    // Outside the mutex: the migration's BEGIN IMMEDIATE may wait up to the busy timeout.
    std::unique_ptr<Store> writable;
    try {
        writable = open_store(path_, busy_timeout_ms_);
    } catch (const SqliteError& e) {
        if (!cannot_write(e) && (e.code & 0xff) != SQLITE_BUSY) log_line("store", std::string("reopen: ") + e.what());
    }
    if (writable) {
        std::lock_guard lock(impl_->mutex);
        impl_->idle.clear();  // the read-only ones; those on loan are dropped on return
        impl_->idle.push_back(std::move(writable));
        impl_->read_only = false;
        log_line("store", "'" + path_ + "' can be written again: accepting writes");
    }
    impl_->next_reopen_s = steady_now_s() + kReopenInterval_s;
    impl_->reopening = false;
}

StorePool::Lease StorePool::acquire() {
    if (impl_->read_only) try_writable();
    {
        std::lock_guard lock(impl_->mutex);
        if (!impl_->idle.empty()) {
            auto s = std::move(impl_->idle.back());
            impl_->idle.pop_back();
            return Lease(*this, std::move(s));
        }
    }
    if (impl_->read_only)
        return Lease(*this, std::make_unique<SqliteStore>(SqliteStore::ReadOnly{}, path_, busy_timeout_ms_));
    return Lease(*this, open_store(path_, busy_timeout_ms_, /*migrate_schema=*/false));
}

StorePool::Lease::~Lease() {
    if (!store_) return;
    std::lock_guard lock(pool_->impl_->mutex);
    // a read-only Store lent before the file became writable again is dropped
    if (store_->read_only() != pool_->impl_->read_only.load()) return;
    pool_->impl_->idle.push_back(std::move(store_));
}

}  // namespace snowdem::service
