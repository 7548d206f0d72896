# The service suite: real SQLite files in temp dirs, a real server on a loopback
# port, real `snowdem worker` processes, the real solver on a tiny scenario.
# The test client is httplib too; its imported target is local to service/, so find it here.
if(NOT TARGET PkgConfig::HTTPLIB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
add_executable(service_tests
  test_support.cpp
  store_test.cpp
  job_queue_test.cpp
  api_submit_test.cpp
  api_renders_test.cpp
  api_query_test.cpp
  api_guard_test.cpp
  process_test.cpp
  cli_test.cpp
  disk_full_test.cpp
  route_match_test.cpp
  study_looks_test.cpp
  web_routes_test.cpp
  openapi_answers_test.cpp
  study_events_test.cpp
)
target_link_libraries(service_tests PRIVATE snowdem_service_app PkgConfig::HTTPLIB GTest::gtest_main)
target_compile_definitions(service_tests PRIVATE
  SNOWDEM_BINARY="$<TARGET_FILE:snowdem>"
  SNOWDEM_TEST_BED_CACHE="${CMAKE_CURRENT_BINARY_DIR}/bed-cache"
  SNOWDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(service_tests snowdem)
gtest_discover_tests(service_tests
  PROPERTIES LABELS service TIMEOUT 120
  DISCOVERY_TIMEOUT 30)
