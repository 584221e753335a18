# The mission log (mission_server/mission_log.h) and the server's input handlers (inputs.h).
add_executable(mission_log_test mission_log_test.cpp inputs_test.cpp sample_store_test.cpp
                                sample_locator_test.cpp)
target_link_libraries(mission_log_test PRIVATE swima_server swima_mission_log GTest::gtest_main
                                               swima_warnings)
gtest_discover_tests(mission_log_test)
