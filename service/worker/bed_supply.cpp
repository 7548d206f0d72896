#include "service/worker/bed_supply.h"

#include "service/common/log.h"
#include "service/worker/bed_file_lock.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace snowdem::service {
namespace {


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
    return supply_local(options, snow, bed, seed, key, path, keep_waiting, observer);
}

}  // namespace snowdem::service
