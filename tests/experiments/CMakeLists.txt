# Tests of experiments/: the Section III experiments, kept short (the paper bands over seeds
# are in tests/paper).
add_executable(swima_experiment_tests experiment_test.cpp)
target_link_libraries(swima_experiment_tests PRIVATE swima_experiments GTest::gtest_main
                                                     swima_warnings)
gtest_discover_tests(swima_experiment_tests TEST_PREFIX "experiment." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
