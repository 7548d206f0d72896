# The study statistics on synthetic data with known answers, and on resamples
# of real members (tests/stats/data).
add_executable(stats_tests
  student_t_test.cpp
  interval_test.cpp
  paired_comparison_test.cpp
  sequential_plan_test.cpp
  linear_fit_test.cpp
  member_pool.cpp
)
target_link_libraries(stats_tests PRIVATE snowdem_stats GTest::gtest_main)
target_compile_definitions(stats_tests PRIVATE SNOWDEM_STATS_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(stats_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS stats)
