# Tests of mission_server/web/ (swima_web): routes, limits and hostile bytes against a real
# UiServer on 127.0.0.1, and the page itself in headless Chromium against a dev host.
if(NOT TARGET swima_web)
  return()
endif()

add_executable(swima_web_tests
  latest_frame_test.cpp
  static_files_test.cpp
  ui_command_test.cpp
  ui_server_hostile_test.cpp
  ui_server_routes_test.cpp
  ui_server_stream_test.cpp
)
# latest_frame_test and static_files_test reach the library's internal headers
target_include_directories(swima_web_tests PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/../../../mission_server/web/src)
target_link_libraries(swima_web_tests PRIVATE swima_web PkgConfig::SWIMA_HTTPLIB
                                              GTest::gtest_main Threads::Threads swima_warnings)
gtest_discover_tests(swima_web_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# A UiServer with a fake, moving mission, for developing the page and for the browser test.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIMA_WEB_TURBOJPEG IMPORTED_TARGET libturbojpeg)
if(NOT SWIMA_WEB_TURBOJPEG_FOUND)
  message(WARNING "tests/mission_server/web: libturbojpeg not found (Debian: libturbojpeg0-dev); "
                  "no ui_dev_host and no browser test")
  return()
endif()
add_executable(swima_ui_dev_host ui_dev_host.cpp)
target_link_libraries(swima_ui_dev_host PRIVATE swima_web PkgConfig::SWIMA_WEB_TURBOJPEG
                                                CLI11::CLI11 Threads::Threads swima_warnings)

# The browser test (Node 20, playwright-core from web_ui_static/node_modules, Debian's
# chromium) against the dev host on a free port. ui_browser_test.mjs itself only needs a URL.
find_program(SWIMA_NODE node)
find_program(SWIMA_CHROMIUM NAMES chromium chromium-browser)
if(SWIMA_NODE AND SWIMA_CHROMIUM)
  add_test(NAME swima_web_ui_browser_dev_host
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_ui_browser_test.sh
                   --agents 6 --node ${SWIMA_NODE} --chromium ${SWIMA_CHROMIUM}
                   --script ${CMAKE_CURRENT_SOURCE_DIR}/ui_browser_test.mjs
                   --modules ${SWIMA_WEB_UI_STATIC_DIR}/node_modules
                   -- $<TARGET_FILE:swima_ui_dev_host> --agents 6
                      --static-dir ${SWIMA_WEB_UI_STATIC_DIR})
  set_tests_properties(swima_web_ui_browser_dev_host PROPERTIES TIMEOUT 180 LABELS "browser")
else()
  message(STATUS "tests/mission_server/web: node or chromium missing; no browser test")
endif()

# The same browser test against the UI of a real running mission (swarm run --serve).
if(TARGET swarm AND SWIMA_NODE AND SWIMA_CHROMIUM AND EXISTS ${SWIMA_CHROMIUM})
  add_test(NAME swima_web_ui_browser_mission
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_ui_browser_test.sh
                   --agents 8 --node ${SWIMA_NODE} --chromium ${SWIMA_CHROMIUM}
                   --script ${CMAKE_CURRENT_SOURCE_DIR}/ui_browser_test.mjs
                   --modules ${SWIMA_WEB_UI_STATIC_DIR}/node_modules
                   -- $<TARGET_FILE:swarm> run ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml
                      --realtime 4 --duration 600 --quiet --domain 37
                      --out ${CMAKE_CURRENT_BINARY_DIR}/ui_mission_run)
  set_tests_properties(swima_web_ui_browser_mission PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
endif()
