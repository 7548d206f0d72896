# Clock and structured log lines, shared by every other part.
add_library(snowdem_service_common STATIC clock.cpp log.cpp)
target_include_directories(snowdem_service_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snowdem_service_common PUBLIC Threads::Threads)
