# libFuzzer targets: the study / run-request JSON codec and the HTTP
# request handling (route dispatch, body parsing, page tokens) without sockets.
# Configure with clang, both options on, in a build dir of its own:
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSNOWDEM_FUZZ=ON -DSNOWDEM_SANITIZE=ON
# fuzz/run_smoke.sh does that and runs each target for a bounded time;
# scripts/test-sanitize.sh builds them in build-asan, where each is also a
# ctest test (label `fuzz`, SNOWDEM_FUZZ_SMOKE_S seconds each) of CI's
# sanitizer stage.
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
# Coverage feedback from the code under test, not only from the fuzz drivers:
# the codec and the service. Not the solver: no target steps it, and the
# sanitizer stage runs the solver's tests in this same build tree.
foreach(lib snowdem_schema snowdem_service_common snowdem_service_store snowdem_service_api)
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
target_link_libraries(fuzz_http_dispatch PRIVATE snowdem_service_api)

# The smoke as tests: each target for a bounded time on a copy of its seeds.
set(SNOWDEM_FUZZ_SMOKE_S 45 CACHE STRING "Seconds each fuzz target runs as a ctest test (label fuzz)")
foreach(target study_codec run_request http_dispatch)
  add_test(NAME fuzz_smoke_${target}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke_one.sh $<TARGET_FILE:fuzz_${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${SNOWDEM_FUZZ_SMOKE_S})
  set_tests_properties(fuzz_smoke_${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
