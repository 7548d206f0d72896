# Statistics of a study: intervals, paired comparisons and their verdicts,
# sequential looks, line fits. Pure C++, no dependencies.
add_library(snowdem_stats STATIC
  interval.cpp
  linear_fit.cpp
  paired_comparison.cpp
  sequential_plan.cpp
  student_t.cpp
)
target_include_directories(snowdem_stats PUBLIC ${PROJECT_SOURCE_DIR})
