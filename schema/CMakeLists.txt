# The contracts: JSON Schemas, example studies, and the codec that turns JSON
# into validated solver types (and results back into JSON/CSV).
add_library(snowdem_schema STATIC
  field_rules.cpp
  error_list.cpp
  json_text.cpp
  value_checks.cpp
  profile_codec.cpp
  sweep_fields.cpp
  study_decoder.cpp
  study_checks.cpp
  scenario_decode.cpp
  scenario_encode.cpp
  results_codec.cpp
)
target_include_directories(snowdem_schema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_schema PUBLIC snowdem_solver nlohmann_json::nlohmann_json)
# Where scenario.schema.json and examples/ live, for tests and for serving the schema.
target_compile_definitions(snowdem_schema PUBLIC SNOWDEM_SCHEMA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
