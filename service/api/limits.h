#pragma once
// Bounds on what the service accepts (docs/operations.md): over them a request is
// refused with 413 (body), 422 naming the field, or 429 (queue full).
#include <cstddef>

namespace snowdem::service {

struct Limits {
    std::size_t max_body_bytes = 1 << 20;  ///< request body (bytes) -> 413
    long max_particles = 2'000'000;        ///< mobile + fixed particles of one bed -> 422
    double max_duration_s = 10.0;          ///< simulated time of a run (s) -> 422
    int max_boards = 16;                   ///< boards of one study -> 422
    int max_bed_count = 8;                 ///< beds of one study -> 422
    long max_queued = 1000;                ///< queued runs -> 429
    int retry_after_s = 30;                ///< Retry-After of a 429 / 503 (s)
    int max_attempts = 3;                  ///< claims of one run before it fails
    int max_page_size = 100;
    int default_page_size = 20;
    int max_event_streams = 16;            ///< open server-sent event streams (each holds an HTTP thread) -> 503
};

}  // namespace snowdem::service
