# The physics: pure C++ over Eigen + OpenMP. No I/O but its own checkpoint.
add_subdirectory(stats)
add_library(snowdem_solver STATIC
  scenario.cpp
  particles.cpp
  contact_law.cpp
  time_step.cpp
  neighbor_list.cpp
  board_shape.cpp
  ellipse_distance.cpp
  rigid_body.cpp
  edge_control.cpp
  rider_leg.cpp
  pair_forces.cpp
  pair_filter_vector.cpp
  dem_world.cpp
  board_contacts.cpp
  streamed_step.cpp
  particle_integrator.cpp
  predict_vector.cpp
  active_region.cpp
  stepped_rows.cpp
  block_claims.cpp
  bonds/bond_law.cpp
  bonds/bond_set.cpp
  snow_presets.cpp
  snow_bed.cpp
  bed_checkpoint.cpp
  board_run.cpp
  recorder.cpp
  study.cpp
  study_comparison.cpp
  study_metrics.cpp
  sweep_response.cpp
  run_sweep.cpp
  bench_bed.cpp
  flex/profile_table.cpp
  flex/beam_properties.cpp
  flex/beam_system.cpp
  flex/beam_static.cpp
  flex/beam_stability.cpp
  flex/rigid_modes.cpp
  flex/beam_damping.cpp
  flex/beam_stepper.cpp
  flex/beam_modes.cpp
  flex/board_beam.cpp
  flex/bent_board.cpp
  flex/flex_body.cpp
)
target_include_directories(snowdem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_solver PUBLIC snowdem_stats Eigen3::Eigen OpenMP::OpenMP_CXX)
# sqrt without errno: the same IEEE results, but the pair loop's sqrt and
# division can vectorise (errno made each sqrt a branch and a call)
target_compile_options(snowdem_solver PRIVATE -fno-math-errno)
# unrolled loops: the pair pass's flat loops and the predict run fewer
# instructions for the same operations in the same order, so the same bits
# (the bench's checksums), and a few percent faster (docs/notes/performance-log.md)
target_compile_options(snowdem_solver PRIVATE -funroll-loops)
# the batched contact law computes both sides of its branches and selects: no
# FP traps assumed, so GCC may do that (values are unchanged: no reassociation);
# no FMA contraction (GCC contracts by default in C++), so its AVX2 / AVX-512
# clones give the SSE2 build's results; tests/solver/pair_forces_test.cpp
# checks bit equality with the reference
set_source_files_properties(pair_forces.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
# the vector predict and pair filter must give the scalar loops' bits: no FMA
# contraction of their intrinsics' multiplies and adds (AVX-512 implies FMA);
# GCC 12's _mm512_permutexvar_pd passes an undefined vector as its unused
# merge source, and _mm512_insertf64x4 reads the undefined upper half that
# _mm512_castpd256_pd512 leaves (the filter's transpose overwrites it), which
# -Wmaybe-uninitialized reports in every caller
set_source_files_properties(predict_vector.cpp pair_filter_vector.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-maybe-uninitialized")
# and the scalar predict it must equal, which runs the rows left over: with
# -DSNOWDEM_NATIVE=ON on an FMA machine GCC would contract it, and a
# particle's bits would depend on whether its row fell in a block of eight
# (the default x86-64 build has no FMA: no bit changes there)
set_source_files_properties(particle_integrator.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
