# Tests of mcap/: CRCs, the writer and reader round trip, and damaged files.
add_executable(swima_mcap_tests crc32_test.cpp round_trip_test.cpp damaged_file_test.cpp
                                mcap_test_files.cpp)
target_link_libraries(swima_mcap_tests PRIVATE swima_mcap GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_mcap_tests TEST_PREFIX "mcap." DISCOVERY_TIMEOUT 60)
