# The served OpenAPI document linted by Spectral (spectral:oas: 0 errors, 0 warnings).
# Spectral is pinned in package.json here; `npm ci --prefix tests/openapi` installs
# it, and it then runs offline. Without it configure skips the test and says so.
find_program(SNOWDEM_SPECTRAL spectral PATHS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin NO_DEFAULT_PATH)
find_program(SNOWDEM_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SNOWDEM_SPECTRAL AND SNOWDEM_SYSTEM_PYTHON)
  add_test(NAME openapi.spectral_oas_clean
           COMMAND ${SNOWDEM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lint_openapi.py
                   --snowdem $<TARGET_FILE:snowdem> --spectral ${SNOWDEM_SPECTRAL}
                   --ruleset ${CMAKE_CURRENT_SOURCE_DIR}/.spectral.yaml --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(openapi.spectral_oas_clean PROPERTIES LABELS service TIMEOUT 120)
else()
  message(STATUS "OpenAPI lint skipped: run `npm ci --prefix tests/openapi` for Spectral")
endif()
