#pragma once
// A study's progress as server-sent events (GET /v1/studies/{id}/events).
#include "service/api/api_types.h"
#include "service/api/service_context.h"

namespace snowdem::service {

/// 404 for no such study, 503 over ctx.limits.max_event_streams; else a stream
/// of progress, status and done events that ends when no run is left to wait for.
ApiResponse study_events(ServiceContext& ctx, const ApiRequest& req);

}  // namespace snowdem::service
