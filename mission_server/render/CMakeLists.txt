# swima_render: the mission server's offscreen renderer (OpenGL through OSMesa, PNG, JPEG).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libOSMesa exports GL itself
pkg_check_modules(TURBOJPEG IMPORTED_TARGET libturbojpeg)   # optional: EncodeJpeg
find_package(PNG REQUIRED)

add_library(swima_render
  src/bitmap_font.cpp
  src/colour.cpp
  src/frame_geometry.cpp
  src/gl_api.cpp
  src/image.cpp
  src/jpeg_codec.cpp
  src/png_codec.cpp
  src/renderer.cpp
  src/triangulate.cpp
  src/view.cpp
)
target_include_directories(swima_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Only OSMesa, not libGL: every GL entry point is taken from OSMesaGetProcAddress (gl_api.h).
target_link_libraries(swima_render PUBLIC swima_util swima_geom PRIVATE PkgConfig::OSMESA PNG::PNG swima_warnings)
if(TURBOJPEG_FOUND)
  target_link_libraries(swima_render PRIVATE PkgConfig::TURBOJPEG)
  target_compile_definitions(swima_render PRIVATE SWIMA_RENDER_HAVE_TURBOJPEG=1)
else()
  message(WARNING "swima_render: libturbojpeg not found (Debian: libturbojpeg0-dev); "
                  "EncodeJpeg will throw")
  target_compile_definitions(swima_render PRIVATE SWIMA_RENDER_HAVE_TURBOJPEG=0)
endif()
set_target_properties(swima_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
