#pragma once
// Renews a claimed job's lease on its own thread and connection while the
// job runs, writes the latest progress, and learns of cancel requests and of
// a lost lease. RAII: the thread is joined on destruction.
#include "service/store/store.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace snowdem::service {

class LeaseKeeper {
public:
    LeaseKeeper(const std::string& db_path, int busy_timeout_ms, const ClaimedJob& job, std::string owner,
                double lease_s, double renew_interval_s, std::atomic<double>& alive);
    ~LeaseKeeper();
    LeaseKeeper(const LeaseKeeper&) = delete;
    LeaseKeeper& operator=(const LeaseKeeper&) = delete;

    /// Latest progress, written at the next renewal.
    void report(double fraction, const std::string& phase);
    bool cancel_requested() const { return cancel_requested_.load(); }
    bool lease_lost() const { return lease_lost_.load(); }

private:
    void loop();

    std::string db_path_;
    int busy_timeout_ms_;
    ClaimedJob job_;
    std::string owner_;
    double lease_s_, renew_interval_s_;
    std::atomic<double>& alive_;

    std::mutex mutex_;
    std::condition_variable cv_;
    bool stopping_ = false;
    double fraction_ = 0;
    std::string phase_;
    std::atomic<bool> cancel_requested_{false}, lease_lost_{false};
    std::thread thread_;
};

}  // namespace snowdem::service
