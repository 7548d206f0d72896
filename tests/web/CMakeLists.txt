# The designers' page in a real headless Chromium against a real `snowdem serve`.
# Needs Debian's chromium, chromium-driver and python3-selenium (scripts/install-deps.sh);
# without them the test is not defined, and configure says so.
find_program(SNOWDEM_CHROMIUM NAMES chromium chromium-browser)
find_program(SNOWDEM_CHROMEDRIVER chromedriver)
find_program(SNOWDEM_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(selenium_found FALSE)
if(SNOWDEM_SYSTEM_PYTHON)
  execute_process(COMMAND ${SNOWDEM_SYSTEM_PYTHON} -c "import selenium" RESULT_VARIABLE selenium_rc OUTPUT_QUIET ERROR_QUIET)
  if(selenium_rc EQUAL 0)
    set(selenium_found TRUE)
  endif()
endif()
if(SNOWDEM_CHROMIUM AND SNOWDEM_CHROMEDRIVER AND selenium_found)
  add_test(NAME web.page_in_browser
           COMMAND ${SNOWDEM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/page_test.py
                   --snowdem $<TARGET_FILE:snowdem> --chromium ${SNOWDEM_CHROMIUM}
                   --chromedriver ${SNOWDEM_CHROMEDRIVER} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/screenshots
                   --bed-cache ${CMAKE_BINARY_DIR}/tests/service/bed-cache)
  set_tests_properties(web.page_in_browser PROPERTIES LABELS "browser;service" TIMEOUT 420)
else()
  message(STATUS "browser test skipped: needs chromium, chromium-driver and python3-selenium (scripts/install-deps.sh)")
endif()
