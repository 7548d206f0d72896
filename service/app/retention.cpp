#include "service/app/retention.h"

#include "service/common/clock.h"
#include "service/common/log.h"

#include <chrono>
#include <exception>
#include <string>
#include <vector>

namespace snowdem::service {

namespace {

long logged(const std::vector<std::int64_t>& deleted, const std::string& why) {
    if (!deleted.empty())
        log_line("retention", "deleted " + std::to_string(deleted.size()) + " finished studies " + why + " (ids " +
                                  std::to_string(deleted.front()) + " to " + std::to_string(deleted.back()) + ")");
    return static_cast<long>(deleted.size());
}

}  // namespace

long purge_finished_studies(Store& store, const RetentionOptions& limits, double now_s) {
    long n = 0;
    if (limits.max_age_s > 0)
        n += logged(store.delete_studies_finished_before(now_s - limits.max_age_s), "past the age limit");
    if (limits.max_studies > 0)
        n += logged(store.delete_studies_beyond_newest(limits.max_studies),
                    "beyond the newest " + std::to_string(limits.max_studies));
    return n;
}

RetentionSweeper::RetentionSweeper(std::shared_ptr<StorePool> stores, RetentionOptions options)
    : stores_(std::move(stores)), options_(options), thread_([this] { loop(); }) {}

RetentionSweeper::~RetentionSweeper() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void RetentionSweeper::loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_) {
        lock.unlock();
        try {
            purge_finished_studies(*stores_->acquire(), options_, unix_now_s());
        } catch (const std::exception& e) {
            // the store away (restarting, full disk): the next turn tries again
            log_line("retention", std::string("purge failed: ") + e.what());
        }
        lock.lock();
        wake_.wait_for(lock, std::chrono::duration<double>(options_.check_every_s), [this] { return stopping_; });
    }
}

}  // namespace snowdem::service
