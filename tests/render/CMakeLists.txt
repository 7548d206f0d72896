# Render tests: pixels of a synthetic scene, the board's STL, charts, frame
# writer, animation, the loader of the GL module. A few seconds in all. They
# reach GL through the loader like snowdem does (it finds the module in the
# build tree); snowdem_render depends on snowdem_gl, so it is built first.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_executable(render_tests
  frame_renderer_test.cpp
  board_mesh_test.cpp
  bent_board_test.cpp
  charts_test.cpp
  frame_writer_test.cpp
  run_frames_test.cpp
  gl_module_test.cpp
  png_encoder_test.cpp
)
target_link_libraries(render_tests PRIVATE snowdem_render PkgConfig::STB GTest::gtest_main)
# Frames and charts the tests make are kept here for people to look at.
target_compile_definitions(render_tests PRIVATE SNOWDEM_RENDER_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/render_test_output")
gtest_discover_tests(render_tests TEST_PREFIX "render." PROPERTIES LABELS render)

# The render benchmark (tests/bench/ has no CMakeLists of its own yet): not a test.
add_executable(render_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/render_bench.cpp)
target_include_directories(render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_bench PRIVATE snowdem_render snowdem_option_help)
