# OSMesa off-screen frames, the board's STL and PNG charts of a run.
# Only libOSMesa provides GL here: never add libGL / OpenGL::GL / GLU (the gl*
# calls would resolve to libGL and every image come out black, with no error).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# libsnowdem_gl.so: every source that includes gl.h, and the only target that
# links OSMesa (which maps libLLVM, ~43 MiB resident). The first FrameRenderer
# dlopen()s it (gl_module.cpp), so processes that render nothing never map
# either. Its one export is declared in gl_backend.h. service/CMakeLists.txt
# puts it beside the snowdem binary, where the loader looks first.
add_library(snowdem_gl MODULE
  gl_context.cpp
  gl_resources.cpp
  shaders.cpp
  osmesa_backend.cpp
)
target_link_libraries(snowdem_gl PRIVATE PkgConfig::OSMESA Eigen3::Eigen)
set_target_properties(snowdem_gl PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
set(SNOWDEM_GL_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/snowdem)
install(TARGETS snowdem_gl LIBRARY DESTINATION ${SNOWDEM_GL_INSTALL_DIR})

add_library(snowdem_render STATIC
  gl_module.cpp
  image.cpp
  png_encoder.cpp
  colormap.cpp
  camera.cpp
  board_mesh.cpp
  board_stl.cpp
  overlay.cpp
  frame_renderer.cpp
  frame_writer.cpp
  process.cpp
  animation.cpp
  charts.cpp
)
target_include_directories(snowdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snowdem_render
  PUBLIC snowdem_solver Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE PkgConfig::STB ZLIB::ZLIB)
# Where gl_module.cpp looks for the module after $SNOWDEM_GL_MODULE and the
# binary's own dir: the installed layout relative to the binary, this build
# tree, the install prefix.
file(RELATIVE_PATH SNOWDEM_GL_FROM_BINDIR
  ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${SNOWDEM_GL_INSTALL_DIR})
set_property(SOURCE gl_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  SNOWDEM_GL_MODULE_FROM_BINDIR="${SNOWDEM_GL_FROM_BINDIR}"
  SNOWDEM_GL_MODULE_BUILD_PATH="$<TARGET_FILE:snowdem_gl>"
  SNOWDEM_GL_MODULE_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${SNOWDEM_GL_INSTALL_DIR}")
# Whatever links the renderer can render: build the module with it.
add_dependencies(snowdem_render snowdem_gl)
