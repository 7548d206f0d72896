# `snowdem serve` as an object: the store, in-process workers and the HTTP server.
add_library(snowdem_service_app STATIC service_app.cpp retention.cpp)
target_link_libraries(snowdem_service_app PUBLIC snowdem_service_api snowdem_service_worker snowdem_service_common)
