# The paper's study (label `paper`): four boards on the same three beds.
add_executable(paper_study_test paper_study_test.cpp)
target_link_libraries(paper_study_test PRIVATE snowdem_solver snowdem_schema GTest::gtest_main)
target_compile_definitions(paper_study_test PRIVATE
  SNOWDEM_PAPER_STUDY="${CMAKE_CURRENT_SOURCE_DIR}/paper_validation.json"
  SNOWDEM_PAPER_BED_CACHE="${CMAKE_BINARY_DIR}/bed-cache")
add_test(NAME paper_study COMMAND paper_study_test)
# passive OpenMP waits cost little at this size and keep a busy machine usable
set_tests_properties(paper_study PROPERTIES LABELS paper TIMEOUT 2400 ENVIRONMENT "OMP_WAIT_POLICY=passive")
