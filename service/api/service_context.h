#pragma once
// What the HTTP handlers share: the store pool, limits, the in-process
// workers' liveness, and the request metrics.
#include "service/api/limits.h"
#include "service/api/metrics.h"
#include "service/store/store_pool.h"

#include <atomic>
#include <functional>
#include <memory>

namespace snowdem::service {

struct ServiceContext {
    std::shared_ptr<StorePool> stores;
    Limits limits;
    std::shared_ptr<Metrics> metrics = std::make_shared<Metrics>();
    std::function<void()> on_enqueued = [] {};          ///< wakes in-process workers
    std::function<int()> workers_total = [] { return 0; };
    std::function<int()> workers_alive = [] { return 0; };
    bool auth_enabled = false;
    std::shared_ptr<std::atomic<int>> event_streams = std::make_shared<std::atomic<int>>(0);  ///< open now
    double event_poll_s = 0.5;  ///< how often an event stream reads the store (s)
};

}  // namespace snowdem::service
