# Generates a C++ file holding schema/sql/*.sql as Migration records.
# Inputs: SQL_DIR, OUTPUT, FUNCTION (default embedded_migrations).
if(NOT FUNCTION)
  set(FUNCTION embedded_migrations)
endif()
file(GLOB files "${SQL_DIR}/*.sql")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  get_filename_component(name "${f}" NAME)
  if(NOT name MATCHES "^([0-9]+)_[A-Za-z0-9_]+\\.sql$")
    message(FATAL_ERROR "migration file name must be NNN_name.sql: ${name}")
  endif()
  math(EXPR version "${CMAKE_MATCH_1}")
  file(READ "${f}" sql)
  string(APPEND body "        {${version}, \"${name}\", R\"snowdem_sql(${sql})snowdem_sql\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from schema/sql by service/embed_sql.cmake. Do not edit.
#include \"service/store/migrations.h\"

namespace snowdem::service {

const std::vector<Migration>& ${FUNCTION}() {
    static const std::vector<Migration> migrations = {
${body}    };
    return migrations;
}

}  // namespace snowdem::service
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
