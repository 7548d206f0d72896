# The service suite: real SQLite files in temp dirs, a real server on a loopback
# port, real `snowdem worker` processes, the real solver on a tiny scenario.
# The test client is httplib too; its imported target is local to service/, so find it here.
if(NOT TARGET PkgConfig::HTTPLIB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
add_library(service_test_support STATIC test_support.cpp store/pg_test_schema.cpp)
target_link_libraries(service_test_support PUBLIC snowdem_service_app GTest::gtest)
target_compile_definitions(service_test_support PUBLIC
  SNOWDEM_BINARY="$<TARGET_FILE:snowdem>"
  SNOWDEM_TEST_BED_CACHE="${CMAKE_CURRENT_BINARY_DIR}/bed-cache"
  SNOWDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The store and its queue, once per backend (store/store_backend.h).
add_executable(store_tests
  store/store_backend.cpp
  store/store_test.cpp
  store/job_queue_test.cpp
  store/study_looks_test.cpp
  store/study_admin_test.cpp
  store/board_store_test.cpp
  store/shared_bed_test.cpp
  store/flex_results_test.cpp
)
target_link_libraries(store_tests PRIVATE service_test_support GTest::gtest_main)
gtest_discover_tests(store_tests
  PROPERTIES LABELS "service;store" TIMEOUT 120
  DISCOVERY_TIMEOUT 30)

# The same store tests on a real PostgreSQL 15 server: a fixture starts it in
# its own data directory (unix socket only, an unprivileged user) and stops it
# after. In CI (CI=true) a server that cannot start fails the run.
string(MD5 pg_dir_hash "${CMAKE_CURRENT_BINARY_DIR}")
string(SUBSTRING "${pg_dir_hash}" 0 8 pg_dir_hash)
set(SNOWDEM_TEST_PG_DIR "/tmp/snowdem-pg-${pg_dir_hash}")
set(pg_server ${CMAKE_CURRENT_SOURCE_DIR}/store/pg_test_server.sh)
add_test(NAME postgresql_server_start COMMAND bash ${pg_server} start ${SNOWDEM_TEST_PG_DIR})
add_test(NAME postgresql_server_stop COMMAND bash ${pg_server} stop ${SNOWDEM_TEST_PG_DIR})
add_test(NAME store_tests_postgresql COMMAND store_tests --gtest_filter=*/postgresql)
set_tests_properties(postgresql_server_start PROPERTIES FIXTURES_SETUP postgresql SKIP_RETURN_CODE 77
                     LABELS "service;store" TIMEOUT 120)
set_tests_properties(postgresql_server_stop PROPERTIES FIXTURES_CLEANUP postgresql LABELS "service;store" TIMEOUT 120)
set_tests_properties(store_tests_postgresql PROPERTIES FIXTURES_REQUIRED postgresql LABELS "service;store" TIMEOUT 300
                     ENVIRONMENT "SNOWDEM_TEST_BACKENDS=postgresql;SNOWDEM_TEST_POSTGRESQL_URL_FILE=${SNOWDEM_TEST_PG_DIR}/url"
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# serve and `snowdem worker` processes on the PostgreSQL test server, with faults.
add_executable(cluster_tests cluster/cluster_test.cpp)
target_link_libraries(cluster_tests PRIVATE service_test_support PkgConfig::HTTPLIB GTest::gtest_main)
add_dependencies(cluster_tests snowdem)
add_test(NAME cluster_tests_postgresql COMMAND cluster_tests)
set_tests_properties(cluster_tests_postgresql PROPERTIES FIXTURES_REQUIRED postgresql LABELS "service;cluster" TIMEOUT 600
                     ENVIRONMENT "SNOWDEM_TEST_POSTGRESQL_URL_FILE=${SNOWDEM_TEST_PG_DIR}/url"
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

add_executable(service_tests
  api_submit_test.cpp
  api_study_admin_test.cpp
  api_boards_test.cpp
  retention_test.cpp
  api_renders_test.cpp
  api_flex_outputs_test.cpp
  vtk_writer_test.cpp
  api_query_test.cpp
  api_guard_test.cpp
  process_test.cpp
  cli_test.cpp
  disk_full_test.cpp
  route_match_test.cpp
  web_routes_test.cpp
  openapi_answers_test.cpp
  study_events_test.cpp
  worker/bed_supply_test.cpp
)
target_link_libraries(service_tests PRIVATE service_test_support snowdem_service_export PkgConfig::HTTPLIB GTest::gtest_main)
add_dependencies(service_tests snowdem)
gtest_discover_tests(service_tests
  PROPERTIES LABELS service TIMEOUT 120
  DISCOVERY_TIMEOUT 30)

# The same service suite with every server on the PostgreSQL test server (a
# schema each, tests/service/server_fixture.h): the HTTP behaviour on both backends.
# DiskFullTest fills a SQLite file's tmpfs, so it stays on SQLite alone; the suites
# without a store (the bed lock, the CLI, routing, page tokens, VTK frames) run once.
add_test(NAME service_tests_postgresql COMMAND service_tests
         --gtest_filter=-DiskFullTest.*:BedFileLock.*:BedSupply.*:Cli.*:RouteMatch.*:PageToken.*:VtkWriter.*)
set_tests_properties(service_tests_postgresql PROPERTIES FIXTURES_REQUIRED postgresql LABELS "service;store" TIMEOUT 900
                     ENVIRONMENT "SNOWDEM_TEST_SERVICE_BACKEND=postgresql;SNOWDEM_TEST_POSTGRESQL_URL_FILE=${SNOWDEM_TEST_PG_DIR}/url"
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
