# Tests of agents/: the firmware against hand-computed controller values, the physical
# models, the agent tick (the Section III experiments are in tests/experiments, the paper bands
# over seeds in tests/paper).
add_executable(swima_firmware_tests firmware/firmware_test.cpp)
target_link_libraries(swima_firmware_tests PRIVATE swima_firmware GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_firmware_tests TEST_PREFIX "firmware." DISCOVERY_TIMEOUT 60)

add_executable(swima_models_tests
  models/battery_test.cpp
  models/gyro_test.cpp
  models/power_path_test.cpp
  models/sma_tail_test.cpp
  models/concentration_sensor_test.cpp)
target_link_libraries(swima_models_tests PRIVATE swima_models GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_models_tests TEST_PREFIX "models." DISCOVERY_TIMEOUT 60)

add_executable(swima_agent_tests agent_test.cpp)
target_link_libraries(swima_agent_tests PRIVATE swima_agent GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_agent_tests TEST_PREFIX "agent." DISCOVERY_TIMEOUT 60)
