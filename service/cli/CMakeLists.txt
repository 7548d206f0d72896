# The `snowdem` subcommands (run, validate, bench, serve, worker) on CLI11;
# main.cpp is built in service/.
# option_help is its own target: the bench and validation programs
# (tests/bench) answer --help and bad options the same way.
add_library(snowdem_option_help STATIC option_help.cpp)
target_include_directories(snowdem_option_help PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snowdem_option_help PUBLIC CLI11::CLI11)

add_library(snowdem_service_cli STATIC
  shared_options.cpp
  progress_printer.cpp
  signals.cpp
  run_command.cpp
  validate_command.cpp
  bench_command.cpp
  service_commands.cpp
)
target_link_libraries(snowdem_service_cli PUBLIC
  snowdem_service_app snowdem_service_api snowdem_service_worker snowdem_service_store snowdem_service_export
  snowdem_service_common
  snowdem_render snowdem_solver snowdem_schema snowdem_option_help CLI11::CLI11)
