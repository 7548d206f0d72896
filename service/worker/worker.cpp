#include "service/worker/worker.h"

#include "service/common/clock.h"
#include "service/common/log.h"
#include "service/store/sqlite.h"
#include "service/worker/lease_keeper.h"
#include "solver/errors.h"
#include "service/store/open_store.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>

namespace snowdem::service {

void StopSignal::stop() {
    {
        std::lock_guard lock(mutex_);
        stopped_ = true;
    }
    cv_.notify_all();
}

void StopSignal::poke() {
    {
        std::lock_guard lock(mutex_);
        poked_ = true;
    }
    cv_.notify_all();
}

void StopSignal::wait_for(double seconds) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stopped_.load() || poked_; });
    poked_ = false;
}

Worker::Worker(WorkerOptions options, JobRunner runner)
    : options_(std::move(options)), runner_(std::move(runner)) {}

void Worker::run(StopSignal& stop) {
    const double started = unix_now_s();
    double last_heartbeat = 0;
    std::unique_ptr<Store> store;
    int failures = 0;  // store errors in a row
    while (!stop.stopped()) {
        last_alive_ = unix_now_s();
        try {
            if (!store) store = open_store(options_.db_path, options_.busy_timeout_ms);
            if (unix_now_s() - last_heartbeat > 2.0) {
                store->heartbeat(options_.name, static_cast<long>(getpid()), started);
                last_heartbeat = unix_now_s();
            }
            if (const int n = store->reap_expired())
                log_line(options_.name, std::to_string(n) + " job(s) with an expired lease put back or ended");
            if (auto job = store->claim(options_.name, options_.lease_s)) {
                failures = 0;
                run_job(*store, *job, stop);
                continue;  // look for the next job at once
            }
            failures = 0;
        } catch (const std::exception& e) {
            // back off while the store is away (a restarting server): the poll
            // interval doubled at each error in a row, up to kMaxBackoff times it
            constexpr int kMaxBackoff = 8;
            const double wait_s = options_.poll_interval_s * std::min(kMaxBackoff, 1 << std::min(failures, 3));
            ++failures;
            log_line(options_.name, std::string("store error, retrying in ") + std::to_string(wait_s) + " s: " + e.what());
            store.reset();
            stop.wait_for(wait_s);
            continue;
        }
        wait_for_work(store, stop);
    }
}

void Worker::wait_for_work(std::unique_ptr<Store>& store, StopSignal& stop) {
    // short slices of a LISTEN wait keep stop() prompt; the poll interval
    // still bounds the wait, so expired leases are reaped in time
    constexpr double kSlice_s = 0.05;
    const double until = unix_now_s() + options_.poll_interval_s;
    try {
        while (store && !stop.stopped() && unix_now_s() < until) {
            const auto news = store->await_work(std::min(kSlice_s, until - unix_now_s()));
            if (!news) break;  // this store cannot wait: poll
            if (*news) return;
        }
        if (store && !stop.stopped() && unix_now_s() >= until) return;
    } catch (const std::exception& e) {
        log_line(options_.name, std::string("store error while idle, reconnecting: ") + e.what());
        store.reset();
    }
    stop.wait_for(options_.poll_interval_s);
}

void Worker::run_job(Store& store, const ClaimedJob& job, StopSignal& stop) {
    const std::string id = "run " + std::to_string(job.run_id) + " (" + job.board_name + ", bed " +
                           std::to_string(job.bed_index + 1) + ", attempt " + std::to_string(job.attempt) + ")";
    log_line(options_.name, "claimed " + id);
    LeaseKeeper keeper(options_.db_path, options_.busy_timeout_ms, job, options_.name, options_.lease_s,
                       options_.renew_interval_s, last_alive_);
    JobControl control;
    control.progress = [&](double fraction, const std::string& phase) {
        keeper.report(fraction, phase);
        return !(stop.stopped() || keeper.cancel_requested() || keeper.lease_lost());
    };
    try {
        RunResults results = runner_(job, control);
        if (keeper.lease_lost()) {
            log_line(options_.name, id + ": lease lost while running; results dropped (another worker re-runs it)");
        } else if (store.succeed(job, options_.name, results)) {
            log_line(options_.name, id + " succeeded");
        } else {
            log_line(options_.name, id + ": lease lost before results were written; dropped");
        }
        return;
    } catch (const solver::Cancelled&) {
        if (keeper.lease_lost()) {
            log_line(options_.name, id + ": stopped, the lease was lost");
        } else if (stop.stopped() && !keeper.cancel_requested()) {
            store.release(job, options_.name);
            log_line(options_.name, id + ": shutting down, put back in the queue");
        } else {
            store.cancel(job, options_.name);
            log_line(options_.name, id + " cancelled");
        }
        return;
    } catch (const solver::NumericalFailure& e) {
        store.fail(job, options_.name, std::string("numerical failure: ") + e.what());
    } catch (const solver::InvalidScenario& e) {
        store.fail(job, options_.name, std::string("invalid scenario: ") + e.what());
    } catch (const SqliteError& e) {
        // Writing the results failed (disk full, read-only): leave the job running
        // so its lease expires and it is re-run; nothing is marked complete.
        log_line(options_.name, id + ": store error, the job will be re-run: " + e.what());
        throw;
    } catch (const StoreUnavailable& e) {
        log_line(options_.name, id + ": store unavailable, the job will be re-run: " + e.what());
        throw;
    } catch (const std::exception& e) {
        store.fail(job, options_.name, std::string("error: ") + e.what());
    } catch (...) {
        store.fail(job, options_.name, "unknown error");
    }
    log_line(options_.name, id + " failed");
}

WorkerPool::WorkerPool(const WorkerOptions& options, int count, const JobRunner& runner) {
    for (int i = 0; i < count; ++i) {
        WorkerOptions o = options;
        if (count > 1) o.name += "-" + std::to_string(i + 1);
        workers_.push_back(std::make_unique<Worker>(o, runner));
        signals_.push_back(std::make_unique<StopSignal>());
    }
    for (int i = 0; i < count; ++i)
        threads_.emplace_back([this, i] { workers_[static_cast<std::size_t>(i)]->run(*signals_[static_cast<std::size_t>(i)]); });
}

WorkerPool::~WorkerPool() { stop(); }

void WorkerPool::wake() {
    for (auto& s : signals_) s->poke();
}

void WorkerPool::stop() {
    for (auto& s : signals_) s->stop();
    for (auto& t : threads_)
        if (t.joinable()) t.join();
}

int WorkerPool::alive(double within_s) const {
    const double now = unix_now_s();
    int n = 0;
    for (std::size_t i = 0; i < workers_.size(); ++i)
        if (!signals_[i]->stopped() && now - workers_[i]->last_alive() < within_s) ++n;
    return n;
}

}  // namespace snowdem::service
