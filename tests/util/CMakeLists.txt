# Tests of util/: the shared vocabulary's names, base64 and the random-number generator.
add_executable(swima_util_tests agent_health_test.cpp base64_test.cpp rng_test.cpp)
target_link_libraries(swima_util_tests PRIVATE swima_util GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_util_tests TEST_PREFIX "util." DISCOVERY_TIMEOUT 60)
