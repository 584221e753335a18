# swima_web: the mission server's HTTP side - the web UI's static files, the state JSON,
# the latest frame (JPEG and an MJPEG stream) and the control commands from the page.
find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib 0.11 is a compiled library: its Cflags carry the OPENSSL/ZLIB/BROTLI
# defines that fix the classes' layout, so every user of <httplib.h> must take them (GLOBAL:
# the tests use the imported target too).
pkg_check_modules(SWIMA_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

set(SWIMA_WEB_UI_STATIC_DIR ${CMAKE_SOURCE_DIR}/web_ui_static CACHE PATH
    "The web UI's files (index.html, app.js, ...); UiServerOptions' default static_dir")

add_library(swima_web
  src/http_server.cpp
  src/latest_frame.cpp
  src/limited_socket_stream.cpp
  src/mjpeg.cpp
  src/static_files.cpp
  src/ui_command.cpp
  src/ui_server.cpp
)
target_include_directories(swima_web PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(swima_web PUBLIC nlohmann_json::nlohmann_json swima_clock_limits
                                       swima_serve_address
                                PRIVATE PkgConfig::SWIMA_HTTPLIB Threads::Threads swima_warnings)
target_compile_definitions(swima_web PRIVATE
                           SWIMA_WEB_DEFAULT_STATIC_DIR="${SWIMA_WEB_UI_STATIC_DIR}")
set_target_properties(swima_web PROPERTIES POSITION_INDEPENDENT_CODE ON)

# npm packages of web_ui_static/ (uPlot for the page's plots, playwright-core for the browser
# test), installed into web_ui_static/node_modules when it is missing or package.json changed.
# The server serves uPlot straight from node_modules/uplot/dist; nothing is copied by hand.
option(SWIMA_WEB_NPM_INSTALL "Run npm install in web_ui_static/ at build time" ON)
if(SWIMA_WEB_NPM_INSTALL)
  include(${CMAKE_SOURCE_DIR}/cmake/swima_npm.cmake)
  swima_npm_install(swima_web_ui_npm ${SWIMA_WEB_UI_STATIC_DIR}
                    "npm install in web_ui_static/ (uplot, playwright-core)")
  if(TARGET swima_web_ui_npm)
    add_dependencies(swima_web swima_web_ui_npm)
  else()
    message(WARNING "swima_web: npm not found; the web UI will have no plots (uPlot) and the "
                    "browser test no playwright-core. Install Node.js 20 with npm, or set "
                    "SWIMA_WEB_NPM_INSTALL=OFF and run `npm install` in web_ui_static/ yourself.")
  endif()
endif()
