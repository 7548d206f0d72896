# The `snowdem` subcommands (run, bench, serve, worker); main.cpp is built in service/.
add_library(snowdem_service_cli STATIC
  cli_args.cpp
  progress_printer.cpp
  signals.cpp
  run_command.cpp
  bench_command.cpp
  service_commands.cpp
)
target_link_libraries(snowdem_service_cli PUBLIC
  snowdem_service_app snowdem_service_api snowdem_service_worker snowdem_service_store snowdem_service_export
  snowdem_service_common
  snowdem_render snowdem_solver snowdem_schema)
