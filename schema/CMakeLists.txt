# placeholder until the schema codec lands
add_library(snowdem_schema INTERFACE)
target_link_libraries(snowdem_schema INTERFACE snowdem_solver nlohmann_json::nlohmann_json)
