# Tests of recorder/: the ros2msg schemas and QoS metadata (unit), and a recorded run read back
# by the npm packages Foxglove uses (@mcap/core, @foxglove/rosmsg2-serialization; package.json
# here, installed at build time like web_ui_static's).
add_executable(swima_recorder_tests ros2_schema_test.cpp offered_qos_test.cpp
                                    ros2msg_syntax_test.cpp)
target_link_libraries(swima_recorder_tests PRIVATE swima_recorder GTest::gtest_main swima_warnings)
target_compile_definitions(swima_recorder_tests PRIVATE SWIMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(swima_recorder_tests TEST_PREFIX "recorder." DISCOVERY_TIMEOUT 60)

include(${CMAKE_SOURCE_DIR}/cmake/swima_npm.cmake)
swima_node_shell_tests(
  swima_recorder_test_npm "npm install in tests/recorder/ (@mcap/core, @foxglove/rosmsg2-serialization)"
  TESTS recorder.mcap_read_by_foxglove_packages record_mcap_test.sh)

# `swarm replay`: a recorded lockstep run replayed to `swarm echo` (and the Fast DDS subscriber
# when it is built), and damaged copies of a recording refused with exit 2 (corrupt_mcap.cpp).
add_executable(corrupt_mcap corrupt_mcap.cpp)
target_link_libraries(corrupt_mcap PRIVATE swima_mcap swima_warnings)
set(replay_fastdds "")
if(TARGET fastdds_subscriber)
  set(replay_fastdds $<TARGET_FILE:fastdds_subscriber>)
endif()
add_test(NAME recorder.replay_to_echo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh $<TARGET_FILE:swarm>
                 ${CMAKE_SOURCE_DIR}/missions $<TARGET_FILE:corrupt_mcap> ${replay_fastdds})
set_tests_properties(recorder.replay_to_echo PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
