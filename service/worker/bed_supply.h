#pragma once
// Where a run's settled bed comes from: this host's bed file (--bed-cache)
// when it has one; else, on a store that shares beds (PostgreSQL), the
// store's copy, built once store-wide while the other workers wait on the
// key's advisory lock, then load it; else built once per key on this host
// while its other workers wait on the key's lock file, then load the file.
// A builder that stops (SIGSTOP, hung) holds its lock: after `lock_stale_s`
// without its sign of life a waiter builds the bed itself.
#include "solver/observer.h"
#include "solver/snow_bed.h"

#include <cstdint>
#include <functional>
#include <string>

namespace snowdem::service {

struct BedSupplyOptions {
    std::string cache_dir;     ///< this host's bed files
    double lock_stale_s = 60;  ///< a bed's builder silent this long is given up on (s)
    std::string store_spec;    ///< the store (--db); "" or one that shares no beds: this host's files only
};

/// The bed of (snow, bed, seed). `keep_waiting` is asked while waiting for
/// another builder (false: solver::Cancelled); `observer` sees a build.
solver::SnowBed supply_bed(const BedSupplyOptions& options, const solver::SnowParams& snow,
                           const solver::BedParams& bed, std::uint64_t seed,
                           const std::function<bool()>& keep_waiting, const solver::Observer& observer);

/// Builds the bed and saves it at `path` through a name of this thread's own,
/// so builders that gave up on a lock never write the same temporary file.
solver::SnowBed build_bed_privately(const solver::SnowParams& snow, const solver::BedParams& bed, std::uint64_t seed,
                                    const std::string& path, const solver::Observer& observer);

}  // namespace snowdem::service
