# The `snowdem` binary and the batch service, one static library per part:
#   common  clock and log lines                  (no other part)
#   store   SQLite, migrations, rows of runs     (common)
#   worker  job queue, leases, the solver runner (store)
#   web     the designers' page, embedded        (no other part)
#   api     HTTP handlers, routes, problem+json  (store, web)
#   app     `snowdem serve` as an object         (api, worker)
#   export  files a CLI run writes               (solver, schema)
#   cli     the subcommands                      (app, export)
# Every part includes from the repository root: "service/store/store.h".
find_package(Threads REQUIRED)
# cpp-httplib 0.11 ships a compiled library with pkg-config data but no CMake config.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_subdirectory(common)
add_subdirectory(store)
add_subdirectory(worker)
add_subdirectory(web)
add_subdirectory(api)
add_subdirectory(app)
add_subdirectory(export)
add_subdirectory(cli)

add_executable(snowdem cli/main.cpp)
target_link_libraries(snowdem PRIVATE snowdem_service_cli)
# `snowdem --version` prints the project's version.
target_compile_definitions(snowdem PRIVATE SNOWDEM_VERSION="${PROJECT_VERSION}")
# The GL module (render/CMakeLists.txt) is not linked but dlopen()ed on the
# first frame; the loader looks beside the binary first, so build it here.
set_target_properties(snowdem_gl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(snowdem snowdem_gl)
install(TARGETS snowdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
