# Tests of the scenario and results codecs (schema/).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(schema_tests
  json_text_test.cpp
  study_decoder_test.cpp
  study_checks_test.cpp
  scenario_encode_test.cpp
  board_flex_codec_test.cpp
  scenario_examples_test.cpp
  run_request_test.cpp
  schema_agreement_test.cpp
  results_codec_test.cpp
  compare_codec_test.cpp
  sweep_codec_test.cpp
  snow_preset_codec_test.cpp
)
target_link_libraries(schema_tests PRIVATE snowdem_schema GTest::gtest_main)
# The "schema." prefix lets `ctest -R schema` pick these out.
gtest_discover_tests(schema_tests TEST_PREFIX "schema." PROPERTIES LABELS schema)
