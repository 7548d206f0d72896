# The hardening suite: faults with real processes and real SQLite
# files (kill -9 of workers and servers, read-only store, file-size limit,
# SIGTERM, diverging runs) and a table of hostile HTTP requests.
# It reuses the service suite's helpers (temp dirs, tiny scenario, child processes).
if(NOT TARGET PkgConfig::HTTPLIB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
add_executable(hardening_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/../service/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../service/store/pg_test_schema.cpp
  harden_support.cpp
  kill_fault_test.cpp
  store_fault_test.cpp
  run_fault_test.cpp
  hostile_request_test.cpp
)
target_include_directories(hardening_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../service)
target_link_libraries(hardening_tests PRIVATE snowdem_service_app PkgConfig::HTTPLIB GTest::gtest_main)
target_compile_definitions(hardening_tests PRIVATE
  SNOWDEM_BINARY="$<TARGET_FILE:snowdem>"
  SNOWDEM_TEST_BED_CACHE="${CMAKE_CURRENT_BINARY_DIR}/bed-cache"
  SNOWDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hardening_tests snowdem)
gtest_discover_tests(hardening_tests
  PROPERTIES LABELS "hardening" TIMEOUT 240
  DISCOVERY_TIMEOUT 30)
