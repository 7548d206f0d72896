cmake_minimum_required(VERSION 3.25)
project(snowdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SNOWDEM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SNOWDEM_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)

add_compile_options(-Wall -Wextra)
if(SNOWDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SNOWDEM_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 2.1 CONFIG REQUIRED)  # the command line of `snowdem` (header-only)
find_package(PkgConfig REQUIRED)
include(GNUInstallDirs)  # install(): bin/snowdem, lib/snowdem/libsnowdem_gl.so

enable_testing()

add_subdirectory(solver)
add_subdirectory(schema)
add_subdirectory(render)
add_subdirectory(service)
add_subdirectory(tests)
