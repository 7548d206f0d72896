# Benchmarks and validation programs: executables, not tests.
add_executable(active_region_validation active_region_validation.cpp run_metrics.cpp mode_comparison.cpp mode_series_csv.cpp)
target_link_libraries(active_region_validation PRIVATE snowdem_solver snowdem_schema snowdem_option_help)

# The active region against full stepping on the quick study (30 mm, 3 layers;
# ten members a mode, about 7 minutes on 2 quiet cores). One run against one
# compares two draws of a chaotic bed (docs/validation.md), and on this coarse
# bed ten members cannot resolve 2 % of the angles (their se is 1.1-17 % of them):
# the check fails only on a difference the members resolve beyond tolerance
# (--judge-resolved; it fails, for one, with the margin 0 and no waking).
# Registered only with -DSNOWDEM_VALIDATION_TESTS=ON, so the normal runs
# (ctest, ctest -LE paper) leave it out; then `ctest -L validation`.
option(SNOWDEM_VALIDATION_TESTS "Register the validation programs as ctests (label validation)" OFF)
if(SNOWDEM_VALIDATION_TESTS)
  add_test(NAME active_region_validation_quick
           COMMAND active_region_validation ${PROJECT_SOURCE_DIR}/schema/examples/quick_study.json
                   ${CMAKE_BINARY_DIR}/bed-cache --ensemble 10 --judge-resolved)
  set_tests_properties(active_region_validation_quick PROPERTIES
    LABELS validation TIMEOUT 1800 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()

# The default board's beam modes against the measured board's, and its step.
add_executable(flex_modes flex_modes.cpp)
target_link_libraries(flex_modes PRIVATE snowdem_solver snowdem_option_help)

# The leaning rider at height against the point-mass rider on a small bed:
# edge angle held, lean, final Y and a run's cost (docs/notes/rider/).
add_executable(rider_lean rider_lean.cpp)
target_link_libraries(rider_lean PRIVATE snowdem_solver snowdem_option_help)
target_include_directories(rider_lean PRIVATE ${PROJECT_SOURCE_DIR})

# How often a study run until resolved misses a true difference of a given
# effect size, by simulation through the study's own statistics.
add_executable(verdict_power verdict_power.cpp)
target_link_libraries(verdict_power PRIVATE snowdem_stats snowdem_option_help)

# The penetration test (Mossner et al.) on small flat beds: HV of each snow
# preset, its fit and the contact overlaps (docs/validation.md, penetration).
add_executable(penetration_validation penetration_validation.cpp penetration_probe.cpp penetration_lammps.cpp)
target_link_libraries(penetration_validation PRIVATE snowdem_solver snowdem_option_help snowdem_service_export)
# The study's default board on a small bed of each snow: sink, groove, bonds
# broken, cost (docs/validation.md, a board on bonded snow).
add_executable(groove_validation groove_validation.cpp)
target_link_libraries(groove_validation PRIVATE snowdem_solver snowdem_option_help)
# powder against soft groomed on a 0.3 m bed of 6 layers (under a minute)
add_test(NAME penetration_validation_small COMMAND penetration_validation --check)
set_tests_properties(penetration_validation_small PROPERTIES
  LABELS validation TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# The penetration test on powder in LAMMPS beside snowdem's, three beds: each
# member's two runs agree bin by bin over the first 5 mm (until the bed's
# chaos parts them; one to two minutes). Skipped without Debian's lammps.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME penetration_lammps_early
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/penetration_lammps.py --build ${CMAKE_BINARY_DIR}
                   --seeds 1-3 --early 5)
  set_tests_properties(penetration_lammps_early PROPERTIES
    LABELS validation TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()

# Each program's command line: --help lists every option with its default,
# an unknown option exits 2 with the usage line (cli_check.sh).
set(cli_check ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.sh)
add_test(NAME bench_cli.active_region_validation
         COMMAND ${cli_check} $<TARGET_FILE:active_region_validation> STUDY BED_CACHE_DIR DURATION_S --boards --csv
                 --ensemble --first-member --compare --margin --wake-speed --start-margin -- --active-only --judge-resolved)
add_test(NAME bench_cli.penetration_validation
         COMMAND ${cli_check} $<TARGET_FILE:penetration_validation> --preset --margin --layers --side --speed --seed
                 --strength --radius-ratio --bond-stiffness --lammps-data --bins-csv -- --check --small --withdraw --shear
                 --fresh-springs)
add_test(NAME bench_cli.groove_validation
         COMMAND ${cli_check} $<TARGET_FILE:groove_validation> --preset --duration --length --width --layers --seed
                 --bed-cache --profile-csv)
add_test(NAME bench_cli.flex_modes COMMAND ${cli_check} $<TARGET_FILE:flex_modes> ELEMENTS)
add_test(NAME bench_cli.rider_lean COMMAND ${cli_check} $<TARGET_FILE:rider_lean> --duration --target-deg --damping -- --settled --series)
add_test(NAME bench_cli.verdict_power COMMAND ${cli_check} $<TARGET_FILE:verdict_power> --min --max --step --effect --draws)
set(bench_cli_tests bench_cli.active_region_validation bench_cli.penetration_validation bench_cli.groove_validation
    bench_cli.flex_modes bench_cli.rider_lean bench_cli.verdict_power)
if(TARGET render_bench)
  add_test(NAME bench_cli.render_bench
           COMMAND ${cli_check} $<TARGET_FILE:render_bench> --threads --frames --solver-rate --dt)
  list(APPEND bench_cli_tests bench_cli.render_bench)
endif()
set_tests_properties(${bench_cli_tests} PROPERTIES LABELS bench TIMEOUT 60)
# The stored bytes of a run's frames under each lossless PNG encoding
# (docs/notes/frame-storage.md).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
find_package(ZLIB REQUIRED)
add_executable(frame_storage frame_storage.cpp)
target_link_libraries(frame_storage PRIVATE snowdem_render snowdem_schema PkgConfig::STB PkgConfig::WEBP ZLIB::ZLIB)
target_compile_definitions(frame_storage PRIVATE SNOWDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A 16-run study on PostgreSQL with 1, 2 and 4 worker processes, and the
# store's claim + commit cost a run (docs/notes/cluster-bench.md).
add_executable(cluster_bench cluster_bench.cpp)
target_link_libraries(cluster_bench PRIVATE service_test_support)
add_dependencies(cluster_bench snowdem)
