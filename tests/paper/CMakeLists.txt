add_executable(paper_bands_test paper_bands_test.cpp)
target_link_libraries(paper_bands_test PRIVATE swima_experiments GTest::gtest_main swima_warnings)
gtest_discover_tests(paper_bands_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(battery_prediction_test battery_prediction_test.cpp)
target_link_libraries(battery_prediction_test PRIVATE swima_experiments GTest::gtest_main
                                                      swima_warnings)
gtest_discover_tests(battery_prediction_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
