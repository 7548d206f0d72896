#include "service/worker/bed_supply.h"

#include "service/common/log.h"
#include "service/store/open_store.h"
#include "service/worker/bed_file_lock.h"
#include "solver/errors.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace snowdem::service {
namespace {

using Clock = std::chrono::steady_clock;

void log_giving_up(const std::string& key, double stale_s) {
    char line[160];
    std::snprintf(line, sizeof line, "the builder of bed %.12s has been silent for %g s: building it here", key.c_str(),
                  stale_s);
    log_line("bed", line);
}

/// A name beside `path` that no other thread or process writes.
std::string own_name(const std::string& path) {
    return path + ".private." + std::to_string(::getpid()) + "." +
           std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Puts a checkpoint read from the store in this host's cache and loads it.
solver::SnowBed keep_locally(const std::string& checkpoint, const std::string& path) {
    const std::string own = own_name(path);
    {
        std::ofstream out(own, std::ios::binary | std::ios::trunc);
        out.write(checkpoint.data(), static_cast<std::streamsize>(checkpoint.size()));
        if (!out.flush()) throw std::runtime_error("cannot write bed checkpoint " + own + " (disk full?)");
    }
    std::filesystem::rename(own, path);
    return solver::load_bed(path);  // checks the format and the key
}

/// The store-wide build lock of a key, released on destruction.
class StoreBedLock {
public:
    StoreBedLock(Store& store, std::string key) : store_(store), key_(std::move(key)) {}
    ~StoreBedLock() {
        try {
            store_.unlock_bed(key_);
        } catch (...) {
            // the connection is gone, and its session's lock with it
        }
    }
    StoreBedLock(const StoreBedLock&) = delete;
    StoreBedLock& operator=(const StoreBedLock&) = delete;

private:
    Store& store_;
    std::string key_;
};

solver::SnowBed supply_shared(Store& store, const BedSupplyOptions& options, const solver::SnowParams& snow,
                              const solver::BedParams& bed, std::uint64_t seed, const std::string& key,
                              const std::string& path, const std::function<bool()>& keep_waiting,
                              const solver::Observer& observer) {
    char host[256] = "host";
    ::gethostname(host, sizeof host - 1);
    const std::string builder = std::string(host) + ":" + std::to_string(::getpid());
    const auto t0 = Clock::now();
    for (;;) {
        if (store.try_lock_bed(key)) {
            const StoreBedLock lock(store, key);
            if (auto checkpoint = store.read_bed(key)) return keep_locally(*checkpoint, path);
            store.touch_bed_build(key, builder);
            auto touched = Clock::now();
            solver::Observer touching = observer;
            touching.on_progress = [&](const solver::Progress& p) {
                if (Clock::now() - touched > std::chrono::seconds(1)) {
                    store.touch_bed_build(key, builder);
                    touched = Clock::now();
                }
                return observer.on_progress ? observer.on_progress(p) : true;
            };
            solver::SnowBed built = build_bed_privately(snow, bed, seed, path, touching);
            store.write_bed(key, read_file(path), builder);
            return built;
        }
        // no mark yet: the builder has just taken the lock, or stopped before its first touch
        const double waited_s = std::chrono::duration<double>(Clock::now() - t0).count();
        if (store.bed_builder_silent_s(key).value_or(waited_s) > options.lock_stale_s) {
            log_giving_up(key, options.lock_stale_s);
            solver::SnowBed built = build_bed_privately(snow, bed, seed, path, observer);
            store.write_bed(key, read_file(path), builder);  // the first stored copy stays
            return built;
        }
        if (!keep_waiting()) throw solver::Cancelled();
        std::this_thread::sleep_for(std::chrono::duration<double>(BedFileLock::kPoll_s));
    }
}

solver::SnowBed supply_local(const BedSupplyOptions& options, const solver::SnowParams& snow,
                             const solver::BedParams& bed, std::uint64_t seed, const std::string& key,
                             const std::string& path, const std::function<bool()>& keep_waiting,
                             const solver::Observer& observer) {
    BedFileLock lock(path + ".lock", options.lock_stale_s, keep_waiting);
    solver::Observer touching = observer;
    touching.on_progress = [&](const solver::Progress& p) {
        lock.touch();
        return observer.on_progress ? observer.on_progress(p) : true;
    };
    if (lock.held()) return solver::BedCache(options.cache_dir).get(snow, bed, seed, touching);
    log_giving_up(key, options.lock_stale_s);
    return build_bed_privately(snow, bed, seed, path, touching);
}

}  // namespace

solver::SnowBed build_bed_privately(const solver::SnowParams& snow, const solver::BedParams& bed, std::uint64_t seed,
                                    const std::string& path, const solver::Observer& observer) {
    solver::SnowBed built = solver::build_bed(snow, bed, seed, observer);
    const std::string own = own_name(path);
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    solver::save_bed(built, own);
    std::filesystem::rename(own, path);  // atomic: a reader sees no file or the whole one
    return built;
}

solver::SnowBed supply_bed(const BedSupplyOptions& options, const solver::SnowParams& snow,
                           const solver::BedParams& bed, std::uint64_t seed,
                           const std::function<bool()>& keep_waiting, const solver::Observer& observer) {
    const std::string key = solver::bed_key(snow, bed, seed);
    const std::string path = solver::BedCache(options.cache_dir).path_for(key);
    std::filesystem::create_directories(options.cache_dir);
    if (std::filesystem::exists(path)) {
        try {
            return solver::load_bed(path);  // only ever there whole (written, then renamed)
        } catch (const std::exception&) {
            // a foreign or damaged file: supplied again below
        }
    }
    if (!options.store_spec.empty()) {
        const auto store = open_store(options.store_spec, 5000, /*migrate_schema=*/false);
        if (store->shares_beds())
            return supply_shared(*store, options, snow, bed, seed, key, path, keep_waiting, observer);
    }
    return supply_local(options, snow, bed, seed, key, path, keep_waiting, observer);
}

}  // namespace snowdem::service
