# The physics: pure C++ over Eigen + OpenMP. No I/O but its own checkpoint.
add_library(snowdem_solver STATIC
  scenario.cpp
  particles.cpp
  contact_law.cpp
  time_step.cpp
  neighbor_list.cpp
  board_shape.cpp
  rigid_body.cpp
  dem_world.cpp
  active_region.cpp
  snow_bed.cpp
  bed_checkpoint.cpp
  board_run.cpp
  recorder.cpp
  study.cpp
  bench_bed.cpp
)
target_include_directories(snowdem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
