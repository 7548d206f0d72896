find_package(GTest REQUIRED)
include(GoogleTest)

foreach(suite solver stats schema render service web openapi paper bench hardening)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
# libFuzzer targets live in fuzz/; built only with -DSNOWDEM_FUZZ=ON and clang.
if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
endif()
