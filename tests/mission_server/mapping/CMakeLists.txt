add_executable(swima_mapping_tests
  field_mapper_test.cpp
  grid_test.cpp
  lag_compensator_test.cpp
  metrics_test.cpp
  sample_bins_test.cpp
  sources_test.cpp
  targets_test.cpp
)
target_link_libraries(swima_mapping_tests PRIVATE swima_mapping GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_mapping_tests DISCOVERY_TIMEOUT 60)
