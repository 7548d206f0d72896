# Benchmarks and validation programs: executables, not tests.
add_executable(active_region_validation active_region_validation.cpp)
target_link_libraries(active_region_validation PRIVATE snowdem_solver snowdem_schema)
