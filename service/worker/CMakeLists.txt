# Claiming runs from the store's queue, keeping their leases, and running the solver.
add_library(snowdem_service_worker STATIC
  lease_keeper.cpp
  worker.cpp
  solver_runner.cpp
  bed_file_lock.cpp
  bed_supply.cpp
)
target_link_libraries(snowdem_service_worker PUBLIC
  snowdem_service_store snowdem_service_common snowdem_solver snowdem_schema snowdem_render
  nlohmann_json::nlohmann_json Threads::Threads)
