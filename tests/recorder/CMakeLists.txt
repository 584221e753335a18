# Tests of recorder/: the ros2msg schemas and QoS metadata (unit), and a recorded run read back
# by the npm packages Foxglove uses (@mcap/core, @foxglove/rosmsg2-serialization; package.json
# here, installed at build time like web_ui_static's).
add_executable(swima_recorder_tests ros2_schema_test.cpp offered_qos_test.cpp)
target_link_libraries(swima_recorder_tests PRIVATE swima_recorder GTest::gtest_main swima_warnings)
target_compile_definitions(swima_recorder_tests PRIVATE SWIMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(swima_recorder_tests TEST_PREFIX "recorder." DISCOVERY_TIMEOUT 60)

