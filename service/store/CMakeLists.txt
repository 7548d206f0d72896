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
file(GLOB SNOWDEM_PG_MIGRATIONS CONFIGURE_DEPENDS ${SNOWDEM_SQL_DIR}/postgresql/*.sql)
set(SNOWDEM_PG_MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/pg_migrations_sql.cpp)
add_custom_command(
  OUTPUT ${SNOWDEM_PG_MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSQL_DIR=${SNOWDEM_SQL_DIR}/postgresql -DOUTPUT=${SNOWDEM_PG_MIGRATIONS_CPP}
          -DFUNCTION=embedded_pg_migrations -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sql.cmake
  DEPENDS ${SNOWDEM_PG_MIGRATIONS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sql.cmake
  COMMENT "Embedding schema/sql/postgresql migrations")
find_package(PkgConfig REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)

add_library(snowdem_service_store STATIC
  sqlite.cpp
  migrations.cpp
  ${SNOWDEM_MIGRATIONS_CPP}
  row_readers.cpp
  sqlite_store.cpp
  sqlite_queue.cpp
  sqlite_study_admin.cpp
  sqlite_boards.cpp
  run_result_rows.cpp
  study_looks.cpp
  store_pool.cpp
  open_store.cpp
  ${SNOWDEM_PG_MIGRATIONS_CPP}
  pg_params.cpp
  pg_store.cpp
  pg_rows.cpp
  pg_queue.cpp
  pg_results.cpp
  pg_study_admin.cpp
  pg_boards.cpp
  pg_beds.cpp
)
target_include_directories(snowdem_service_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snowdem_service_store PUBLIC snowdem_service_common snowdem_solver snowdem_schema SQLite::SQLite3 PkgConfig::PQXX)
