#pragma once
// The worker loop: reap expired leases, claim a job, run it while a second
// thread renews the lease, and end it in the store. The same loop runs as
// in-process threads of `snowdem serve` and as `snowdem worker` processes.
#include "service/store/store.h"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace snowdem::service {

/// Handed to the runner: report progress; false means stop now (throw solver::Cancelled).
struct JobControl {
    std::function<bool(double fraction, const std::string& phase)> progress;
};

/// Runs one claimed job. Throws solver::Cancelled when progress() said stop,
/// solver::NumericalFailure / InvalidScenario / anything else on failure.
using JobRunner = std::function<RunResults(const ClaimedJob& job, const JobControl& control)>;

struct WorkerOptions {
    std::string db_path;             ///< a SQLite file or a postgresql:// URL
    std::string name = "worker";     ///< lease owner; unique per worker
    double lease_s = 15.0;           ///< a lease not renewed for this long expires (s)
    double renew_interval_s = 2.0;   ///< lease renewal and progress write period (s)
    double poll_interval_s = 0.5;    ///< idle wait between claims (s)
    int busy_timeout_ms = 5000;
};

/// A stop flag with a wait that wakes at once when stopped or poked.
class StopSignal {
public:
    void stop();
    bool stopped() const { return stopped_.load(); }
    /// Waits up to `seconds`, returning early on stop() or poke().
    void wait_for(double seconds);
    void poke();

private:
    std::atomic<bool> stopped_{false};
    std::mutex mutex_;
    std::condition_variable cv_;
    bool poked_ = false;
};

class Worker {
public:
    Worker(WorkerOptions options, JobRunner runner);
    /// Loops until `stop` is stopped; a job running then is released back to the queue.
    void run(StopSignal& stop);
    /// Unix seconds of the loop's last turn (for liveness).
    double last_alive() const { return last_alive_.load(); }
    const std::string& name() const { return options_.name; }

private:
    void run_job(Store& store, const ClaimedJob& job, StopSignal& stop);
    /// Idle: waits for news of work where the store can tell (else for the
    /// poll interval), waking at once on stop or poke.
    void wait_for_work(std::unique_ptr<Store>& store, StopSignal& stop);

    WorkerOptions options_;
    JobRunner runner_;
    std::atomic<double> last_alive_{0};
};

/// N workers on threads of this process; stops and joins them on destruction.
class WorkerPool {
public:
    WorkerPool(const WorkerOptions& options, int count, const JobRunner& runner);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    /// A job was queued: claim now rather than at the next poll.
    void wake();
    /// Asks every worker to stop and joins them; running jobs go back to the queue.
    void stop();
    int size() const { return static_cast<int>(workers_.size()); }
    /// Workers whose loop turned within `within_s` seconds (a job counts as a turn).
    int alive(double within_s) const;

private:
    std::vector<std::unique_ptr<Worker>> workers_;
    std::vector<std::unique_ptr<StopSignal>> signals_;
    std::vector<std::thread> threads_;
};

}  // namespace snowdem::service
