#pragma once
// One builder of a bed per key on a host: an exclusive flock on a file beside
// the bed. The holder touches the file while it builds; a waiter stops waiting
// for a holder silent for `stale_s` (stopped, hung) and builds the bed itself.
// Two builders are safe: a bed file is written under a temporary name and renamed.
#include <chrono>
#include <functional>
#include <string>

namespace snowdem::service {

class BedFileLock {
public:
    /// Waits for the lock on `path` (created when missing). `keep_waiting` is
    /// asked at each poll; false ends the wait with solver::Cancelled.
    BedFileLock(const std::string& path, double stale_s, const std::function<bool()>& keep_waiting);
    /// Closing the file releases the lock.
    ~BedFileLock();
    BedFileLock(const BedFileLock&) = delete;
    BedFileLock& operator=(const BedFileLock&) = delete;

    /// True when this process holds the lock; false when the wait ended on a
    /// silent holder (or the file could not be opened): build privately.
    bool held() const { return held_; }
    /// Marks the holder alive for waiters (the file's mtime); at most one write a second.
    void touch();

    /// Seconds between two looks at the lock while waiting.
    static constexpr double kPoll_s = 0.2;

private:
    int fd_ = -1;
    bool held_ = false;
    std::chrono::steady_clock::time_point touched_{};
};

/// Seconds since the file at `fd` was last modified (its holder's last touch).
double seconds_since_modified(int fd);

}  // namespace snowdem::service
