#include "service/worker/lease_keeper.h"

#include "service/common/clock.h"
#include "service/common/log.h"
#include "service/store/open_store.h"

#include <chrono>

namespace snowdem::service {

LeaseKeeper::LeaseKeeper(const std::string& db_path, int busy_timeout_ms, const ClaimedJob& job, std::string owner,
                         double lease_s, double renew_interval_s, std::atomic<double>& alive)
    : db_path_(db_path), busy_timeout_ms_(busy_timeout_ms), job_(job), owner_(std::move(owner)),
      lease_s_(lease_s), renew_interval_s_(renew_interval_s), alive_(alive) {
    thread_ = std::thread([this] { loop(); });
}

LeaseKeeper::~LeaseKeeper() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    cv_.notify_all();
    thread_.join();
}

void LeaseKeeper::report(double fraction, const std::string& phase) {
    std::lock_guard lock(mutex_);
    fraction_ = fraction;
    phase_ = phase;
}

void LeaseKeeper::loop() {
    std::unique_ptr<Store> store;
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        cv_.wait_for(lock, std::chrono::duration<double>(renew_interval_s_), [this] { return stopping_; });
        if (stopping_) break;
        const double fraction = fraction_;
        const std::string phase = phase_;
        lock.unlock();
        try {
            if (!store) store = open_store(db_path_, busy_timeout_ms_, /*migrate_schema=*/false);
            const LeaseState s = store->renew(job_, owner_, lease_s_, fraction, phase);
            alive_ = unix_now_s();
            if (!s.held) lease_lost_ = true;
            if (s.cancel_requested) cancel_requested_ = true;
        } catch (const std::exception& e) {
            // The store is unavailable for now; the lease may expire and the job be re-run.
            log_line(owner_, std::string("lease renewal of run ") + std::to_string(job_.run_id) + " failed: " + e.what());
            store.reset();
        }
        lock.lock();
        if (lease_lost_) break;
    }
}

}  // namespace snowdem::service
