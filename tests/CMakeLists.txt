find_package(GTest REQUIRED)
include(GoogleTest)

foreach(suite solver schema render service paper bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
