add_executable(solver_tests
  test_scenes.cpp
  contact_law_test.cpp
  contact_kernel_test.cpp
  bond_law_test.cpp
  impact_test.cpp
  rigid_body_test.cpp
  neighbor_list_test.cpp
  board_shape_test.cpp
  ellipse_distance_test.cpp
  board_box_test.cpp
  board_run_test.cpp
  run_sweep_test.cpp
  snow_bed_test.cpp
  bonded_bed_test.cpp
  recorder_test.cpp
  edge_control_test.cpp
  determinism_test.cpp
  pair_forces_test.cpp
  pair_filter_vector_test.cpp
  active_region_test.cpp
  dem_steps_test.cpp
  stepped_rows_test.cpp
  block_claims_test.cpp
  predict_vector_test.cpp
  streamed_step_test.cpp
  study_comparison_test.cpp
  flex_beam_test.cpp
  flex_board_test.cpp
  flex_bent_board_test.cpp
  flex_body_test.cpp
  flex_run_test.cpp
  rider_leg_test.cpp
  rider_run_test.cpp
)
target_link_libraries(solver_tests PRIVATE snowdem_solver GTest::gtest_main)
# passive OpenMP waits: the tests must not crawl on a busy machine
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
# the plain law it checks the kernel against bit for bit: no FMA contraction
# of either (as in pair_forces.cpp), so that a -march=native build checks the same
set_source_files_properties(contact_kernel_test.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
