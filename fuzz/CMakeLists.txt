# libFuzzer targets (issue 6): the study / run-request JSON codec and the HTTP
# request handling (route dispatch, body parsing, page tokens) without sockets.
# Configure with clang, both options on, in a build dir of its own:
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSNOWDEM_FUZZ=ON -DSNOWDEM_SANITIZE=ON
# fuzz/run_smoke.sh does that and runs each target for a bounded time.
option(SNOWDEM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(NOT SNOWDEM_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SNOWDEM_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
endif()
if(NOT SNOWDEM_SANITIZE)
  message(FATAL_ERROR "SNOWDEM_FUZZ needs SNOWDEM_SANITIZE=ON (ASan + UBSan on every library)")
endif()
# Coverage feedback from the code under test, not only from the fuzz drivers.
foreach(lib snowdem_solver snowdem_schema snowdem_service)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
if(NOT TARGET PkgConfig::HTTPLIB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()

function(snowdem_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

snowdem_fuzz_target(fuzz_study_codec study_codec_fuzz.cpp)
target_link_libraries(fuzz_study_codec PRIVATE snowdem_schema)
snowdem_fuzz_target(fuzz_run_request run_request_fuzz.cpp)
target_link_libraries(fuzz_run_request PRIVATE snowdem_schema)
snowdem_fuzz_target(fuzz_http_dispatch http_dispatch_fuzz.cpp)
target_link_libraries(fuzz_http_dispatch PRIVATE snowdem_service)
