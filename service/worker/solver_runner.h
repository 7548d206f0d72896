#pragma once
// The JobRunner that runs the real solver: the bed from the bed supply
// (built once per key, even across worker processes), then the board on it.
#include "service/worker/bed_supply.h"
#include "service/worker/worker.h"

#include <string>

namespace snowdem::service {

/// `beds.cache_dir` is created when missing. `threads` > 0 sets the OpenMP threads of
/// each job (per worker thread); 0 leaves the OpenMP default.
/// frame_interval_s: simulated seconds between rendered frames (0: no frames, STL or animation).
JobRunner make_solver_runner(const BedSupplyOptions& beds, int threads = 0, double frame_interval_s = 0.05);
/// The runner on the bed files of `bed_cache_dir`, with BedSupplyOptions' defaults.
JobRunner make_solver_runner(const std::string& bed_cache_dir, int threads = 0, double frame_interval_s = 0.05);

}  // namespace snowdem::service
