# The store interface and its backends: RAII handles, migrations, studies, runs and their results.
# schema/sql/*.sql are embedded at build time; editing or adding one re-runs the generator.
set(SNOWDEM_SQL_DIR ${PROJECT_SOURCE_DIR}/schema/sql)
file(GLOB SNOWDEM_MIGRATIONS CONFIGURE_DEPENDS ${SNOWDEM_SQL_DIR}/*.sql)
set(SNOWDEM_MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/migrations_sql.cpp)
add_custom_command(
  OUTPUT ${SNOWDEM_MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSQL_DIR=${SNOWDEM_SQL_DIR} -DOUTPUT=${SNOWDEM_MIGRATIONS_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sql.cmake
  DEPENDS ${SNOWDEM_MIGRATIONS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sql.cmake
  COMMENT "Embedding schema/sql migrations")
add_library(snowdem_service_store STATIC
  sqlite.cpp
  migrations.cpp
  ${SNOWDEM_MIGRATIONS_CPP}
  row_readers.cpp
  sqlite_store.cpp
  sqlite_queue.cpp
  sqlite_study_admin.cpp
  run_result_rows.cpp
  study_looks.cpp
  store_pool.cpp
  open_store.cpp
)
target_include_directories(snowdem_service_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snowdem_service_store PUBLIC snowdem_service_common snowdem_solver snowdem_schema SQLite::SQLite3)
