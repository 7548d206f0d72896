#pragma once
// Prometheus text exposition (format 0.0.4): request counters kept in this
// process, job figures read from the store (so they count every worker process).
#include "service/store/store.h"

#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace snowdem::service {

class Metrics {
public:
    /// One answered request; `route` is the path template ("/v1/runs/{id}").
    void count_request(const std::string& method, const std::string& route, int status, double seconds);

    struct Workers {
        int in_process = 0, in_process_alive = 0;
    };
    /// The whole exposition text.
    std::string render(Store& store, const Workers& workers) const;

private:
    struct Counter {
        long count = 0;
        double seconds = 0;
    };
    mutable std::mutex mutex_;
    std::map<std::tuple<std::string, std::string, int>, Counter> requests_;
};

}  // namespace snowdem::service
