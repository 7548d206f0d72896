#pragma once
// The optional retention limits of `snowdem serve`: finished studies older
// than a given age, or beyond the newest N, are deleted with their runs and
// results, at start and then periodically, on a thread of their own.
#include "service/store/store_pool.h"

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace snowdem::service {

struct RetentionOptions {
    double max_age_s = 0;     ///< a finished study older than this goes (s); 0: no age limit
    long max_studies = 0;     ///< finished studies beyond the newest this many go; 0: no count limit
    double check_every_s = 3600;  ///< time between two purges (s)

    bool any() const { return max_age_s > 0 || max_studies > 0; }
};

/// Deletes the studies whose runs all ended before `now_s - max_age_s`, then
/// the finished ones beyond the newest max_studies (each limit where set);
/// returns how many.
long purge_finished_studies(Store& store, const RetentionOptions& limits, double now_s);

/// Purges at start and every check_every_s until destroyed (joined).
class RetentionSweeper {
public:
    RetentionSweeper(std::shared_ptr<StorePool> stores, RetentionOptions options);
    ~RetentionSweeper();
    RetentionSweeper(const RetentionSweeper&) = delete;
    RetentionSweeper& operator=(const RetentionSweeper&) = delete;

private:
    void loop();

    std::shared_ptr<StorePool> stores_;
    RetentionOptions options_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stopping_ = false;
    std::thread thread_;
};

}  // namespace snowdem::service
