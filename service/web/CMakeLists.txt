# The designers' web page: static files under static/ and the scenario schema,
# embedded at build time; editing or adding one re-runs the generator.
file(GLOB SNOWDEM_WEB_STATIC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*)
list(SORT SNOWDEM_WEB_STATIC)
set(SNOWDEM_WEB_FILES ${SNOWDEM_WEB_STATIC} ${PROJECT_SOURCE_DIR}/schema/scenario.schema.json)
# the generator takes the list as one argument, '|'-separated (a ';' would split the command)
string(REPLACE ";" "|" SNOWDEM_WEB_FILE_ARG "${SNOWDEM_WEB_FILES}")
set(SNOWDEM_WEB_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_files.cpp)
add_custom_command(
  OUTPUT ${SNOWDEM_WEB_CPP}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${SNOWDEM_WEB_FILE_ARG}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/static
          -DOUTPUT=${SNOWDEM_WEB_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${SNOWDEM_WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the web page"
  VERBATIM)

add_library(snowdem_service_web STATIC ${SNOWDEM_WEB_CPP})
target_include_directories(snowdem_service_web PUBLIC ${PROJECT_SOURCE_DIR})
