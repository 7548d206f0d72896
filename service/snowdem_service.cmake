set(SNOWDEM_SERVICE_DIR ${CMAKE_CURRENT_LIST_DIR})
get_filename_component(SNOWDEM_SQL_DIR ${SNOWDEM_SERVICE_DIR}/../schema/sql ABSOLUTE)
# The batch service (issue 3): SQLite store, job queue, workers, HTTP API.
# schema/sql/*.sql are embedded at build time; editing or adding one re-runs the generator.
file(GLOB SNOWDEM_MIGRATIONS CONFIGURE_DEPENDS ${SNOWDEM_SQL_DIR}/*.sql)
set(SNOWDEM_MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/migrations_sql.cpp)
add_custom_command(
  OUTPUT ${SNOWDEM_MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSQL_DIR=${SNOWDEM_SQL_DIR} -DOUTPUT=${SNOWDEM_MIGRATIONS_CPP}
          -P ${SNOWDEM_SERVICE_DIR}/embed_sql.cmake
  DEPENDS ${SNOWDEM_MIGRATIONS} ${SNOWDEM_SERVICE_DIR}/embed_sql.cmake
  COMMENT "Embedding schema/sql migrations")

find_package(Threads REQUIRED)
if(NOT TARGET PkgConfig::HTTPLIB)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
add_library(snowdem_service STATIC
  ${SNOWDEM_SERVICE_DIR}/sqlite.cpp
  ${SNOWDEM_SERVICE_DIR}/migrations.cpp
  ${SNOWDEM_MIGRATIONS_CPP}
  ${SNOWDEM_SERVICE_DIR}/clock.cpp
  ${SNOWDEM_SERVICE_DIR}/log.cpp
  ${SNOWDEM_SERVICE_DIR}/store_rows.cpp
  ${SNOWDEM_SERVICE_DIR}/store.cpp
  ${SNOWDEM_SERVICE_DIR}/run_results.cpp
  ${SNOWDEM_SERVICE_DIR}/job_queue.cpp
  ${SNOWDEM_SERVICE_DIR}/lease_keeper.cpp
  ${SNOWDEM_SERVICE_DIR}/worker.cpp
  ${SNOWDEM_SERVICE_DIR}/solver_runner.cpp
  ${SNOWDEM_SERVICE_DIR}/submission.cpp
  ${SNOWDEM_SERVICE_DIR}/page_token.cpp
  ${SNOWDEM_SERVICE_DIR}/problem.cpp
  ${SNOWDEM_SERVICE_DIR}/api_types.cpp
  ${SNOWDEM_SERVICE_DIR}/api_common.cpp
  ${SNOWDEM_SERVICE_DIR}/api_views.cpp
  ${SNOWDEM_SERVICE_DIR}/api_runs.cpp
  ${SNOWDEM_SERVICE_DIR}/api_studies.cpp
  ${SNOWDEM_SERVICE_DIR}/api_ops.cpp
  ${SNOWDEM_SERVICE_DIR}/openapi.cpp
  ${SNOWDEM_SERVICE_DIR}/metrics.cpp
  ${SNOWDEM_SERVICE_DIR}/auth.cpp
  ${SNOWDEM_SERVICE_DIR}/http_server.cpp
  ${SNOWDEM_SERVICE_DIR}/service_app.cpp
  ${SNOWDEM_SERVICE_DIR}/signals.cpp
  ${SNOWDEM_SERVICE_DIR}/cli_service.cpp
)
target_include_directories(snowdem_service PUBLIC ${SNOWDEM_SERVICE_DIR}/..)
target_link_libraries(snowdem_service PUBLIC
  snowdem_render
  snowdem_solver snowdem_schema nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::HTTPLIB Threads::Threads)
