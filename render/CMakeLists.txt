# OSMesa off-screen frames, the board's STL and PNG charts of a run (issue 4).
# Only libOSMesa provides GL here: never add libGL / OpenGL::GL / GLU (DESIGN.md §11).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

add_library(snowdem_render STATIC
  gl_context.cpp
  gl_resources.cpp
  image.cpp
  colormap.cpp
  camera.cpp
  board_mesh.cpp
  board_stl.cpp
  shaders.cpp
  overlay.cpp
  frame_renderer.cpp
  frame_writer.cpp
  process.cpp
  animation.cpp
  charts.cpp
)
target_include_directories(snowdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_render
  PUBLIC snowdem_solver Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::STB)
