# Tests of mission_server/foxglove/: the protocol pieces and the server over real sockets (unit),
# and `swarm run --serve` read live by Foxglove's own npm client (@foxglove/ws-protocol over ws,
# @foxglove/rosmsg2-serialization; package.json here, installed at build time like
# tests/recorder's): the live-view test and the hostile-client test.
add_executable(swima_foxglove_tests ws_protocol_test.cpp ws_server_test.cpp)
# the protocol header is private to the library: its tests read it from src/
target_include_directories(swima_foxglove_tests PRIVATE
                           ${CMAKE_SOURCE_DIR}/mission_server/foxglove/src)
target_link_libraries(swima_foxglove_tests PRIVATE swima_foxglove nlohmann_json::nlohmann_json
                                                   GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_foxglove_tests TEST_PREFIX "foxglove." DISCOVERY_TIMEOUT 60)
add_test(NAME foxglove.port_default_gives_way_explicit_fails
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_port_test.sh $<TARGET_FILE:swarm>
                 ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(foxglove.port_default_gives_way_explicit_fails PROPERTIES TIMEOUT 300)

include(${CMAKE_SOURCE_DIR}/cmake/swima_npm.cmake)
swima_node_shell_tests(
  swima_foxglove_test_npm "npm install in tests/mission_server/foxglove/ (@foxglove/ws-protocol, ws)"
  TESTS foxglove.live_run_read_by_foxglove_client foxglove_live_test.sh
        foxglove.hostile_client_does_not_disturb_the_run foxglove_hostile_test.sh)
