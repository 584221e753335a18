add_executable(swima_render_tests
  bitmap_font_test.cpp
  colour_test.cpp
  frame_geometry_test.cpp
  jpeg_codec_test.cpp
  png_codec_test.cpp
  renderer_test.cpp
  triangulate_test.cpp
  view_test.cpp
)
# frame_geometry_test reaches the library's internal header
target_include_directories(swima_render_tests PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/../../../mission_server/render/src)
target_link_libraries(swima_render_tests PRIVATE swima_render GTest::gtest_main Threads::Threads
                                                 swima_warnings)
gtest_discover_tests(swima_render_tests DISCOVERY_TIMEOUT 60)

# The same renderer in a program that loads glvnd's libGL before libOSMesa: the test calls
# one libGL function directly, so the linker keeps libGL, listed first.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIMA_RENDER_TEST_GL IMPORTED_TARGET gl)
if(SWIMA_RENDER_TEST_GL_FOUND)
  add_executable(swima_render_libgl_first_test libgl_first_test.cpp)
  target_link_libraries(swima_render_libgl_first_test PRIVATE PkgConfig::SWIMA_RENDER_TEST_GL
                        swima_render GTest::gtest_main swima_warnings)
  gtest_discover_tests(swima_render_libgl_first_test DISCOVERY_TIMEOUT 60)
endif()
