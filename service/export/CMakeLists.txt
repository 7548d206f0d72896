# What a CLI run writes: a study's folder (summary.json, CSVs), VTK frames, LAMMPS data.
add_library(snowdem_service_export STATIC study_files.cpp vtk_writer.cpp lammps_export.cpp)
target_include_directories(snowdem_service_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snowdem_service_export PUBLIC snowdem_solver snowdem_schema nlohmann_json::nlohmann_json)
