# The HTTP API: plain-data requests and responses, the route handlers, the
# OpenAPI document, problem+json errors, auth, metrics and the httplib transport.
add_library(snowdem_service_api STATIC
  api_types.cpp
  problem.cpp
  page_token.cpp
  submission.cpp
  handler_support.cpp
  json_views.cpp
  run_routes.cpp
  study_routes.cpp
  study_events.cpp
  board_routes.cpp
  ops_routes.cpp
  web_routes.cpp
  openapi.cpp
  openapi_schemas.cpp
  metrics.cpp
  auth.cpp
  http_server.cpp
)
target_link_libraries(snowdem_service_api PUBLIC
  snowdem_service_store snowdem_service_web snowdem_service_common snowdem_solver snowdem_schema snowdem_render
  nlohmann_json::nlohmann_json PkgConfig::HTTPLIB Threads::Threads)
