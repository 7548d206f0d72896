#pragma once
// The JobRunner that runs the real solver: the bed from the shared bed cache
// (built once per key, even across worker processes), then the board on it.
#include "service/worker/worker.h"

#include <string>

namespace snowdem::service {

/// `bed_cache_dir` is created when missing. `threads` > 0 sets the OpenMP threads of
/// each job (per worker thread); 0 leaves the OpenMP default.
/// frame_interval_s: simulated seconds between rendered frames (0: no frames, STL or animation).
JobRunner make_solver_runner(const std::string& bed_cache_dir, int threads = 0, double frame_interval_s = 0.05);

}  // namespace snowdem::service
