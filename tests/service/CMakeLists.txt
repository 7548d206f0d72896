# The service suite: real SQLite files in temp dirs, a real server on a loopback
# port, real `snowdem worker` processes, the real solver on a tiny scenario.
# The test client is httplib too; its imported target is local to service/, so find it here.
if(NOT TARGET PkgConfig::HTTPLIB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
add_library(service_test_support STATIC test_support.cpp)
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
)
target_link_libraries(store_tests PRIVATE service_test_support GTest::gtest_main)
gtest_discover_tests(store_tests
  PROPERTIES LABELS "service;store" TIMEOUT 120
  DISCOVERY_TIMEOUT 30)

add_executable(service_tests
  api_submit_test.cpp
  api_study_admin_test.cpp
  api_renders_test.cpp
  api_query_test.cpp
  api_guard_test.cpp
  process_test.cpp
  cli_test.cpp
  disk_full_test.cpp
  route_match_test.cpp
)
target_link_libraries(service_tests PRIVATE service_test_support PkgConfig::HTTPLIB GTest::gtest_main)
add_dependencies(service_tests snowdem)
gtest_discover_tests(service_tests
  PROPERTIES LABELS service TIMEOUT 120
  DISCOVERY_TIMEOUT 30)
