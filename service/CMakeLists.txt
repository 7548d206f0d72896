# HTTP API, SQLite store, job queue, workers, and the `snowdem` CLI.
# cpp-httplib 0.11 is a compiled library without CMake config (DESIGN.md §11).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(snowdem_cli STATIC
  cli_args.cpp
  cli_run.cpp
  cli_bench.cpp
  lammps_export.cpp
  progress_printer.cpp
  run_outputs.cpp
  vtk_writer.cpp
)
target_include_directories(snowdem_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_cli PUBLIC snowdem_solver snowdem_schema snowdem_render)

add_executable(snowdem main.cpp)
target_link_libraries(snowdem PRIVATE snowdem_cli)
# The GL module (render/CMakeLists.txt) is not linked but dlopen()ed on the
# first frame; the loader looks beside the binary first, so build it here.
set_target_properties(snowdem_gl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(snowdem snowdem_gl)
install(TARGETS snowdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})


# The batch service (issue 3): its own file so the library can be built alone.
include(${CMAKE_CURRENT_SOURCE_DIR}/snowdem_service.cmake)
target_link_libraries(snowdem PRIVATE snowdem_service)
