#pragma once
// Large settled beds for benchmarks: one settled patch, tiled.
#include "snow_bed.h"

namespace snowdem::solver {

/// A settled bed of about `mobile_particles` loose spheres (5 layers),
/// made by tiling copies of one settled patch (from the cache) side by side
/// with a gap of a fifth of a diameter between tiles, so no tiles overlap.
SnowBed make_bench_bed(const SnowParams& snow, long mobile_particles, const BedCache& cache,
                       const Observer& observer = {});

}  // namespace snowdem::solver
