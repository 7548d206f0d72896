#pragma once
// Every route of the API, by resource. The OpenAPI document lists the same.
#include "service/api/api_types.h"
#include "service/api/service_context.h"

#include <vector>

namespace snowdem::service {

std::vector<Route> run_routes(ServiceContext& ctx);     ///< /v1/runs...
std::vector<Route> study_routes(ServiceContext& ctx);   ///< /v1/studies...
std::vector<Route> board_routes(ServiceContext& ctx);   ///< /v1/boards...: saved boards
std::vector<Route> ops_routes(ServiceContext& ctx);     ///< /healthz, /readyz, /metrics, /openapi.json
std::vector<Route> web_routes();                        ///< /, /web/{file}: the designers' page
/// All of the above.
std::vector<Route> all_routes(ServiceContext& ctx);

}  // namespace snowdem::service
