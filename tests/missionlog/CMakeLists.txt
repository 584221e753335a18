# The mission log (missionlog/mission_log.h).
add_executable(mission_log_test mission_log_test.cpp)
target_link_libraries(mission_log_test PRIVATE swima_mission_log GTest::gtest_main swima_warnings)
gtest_discover_tests(mission_log_test)
# The checkpoint file and the compaction (missionlog/log_compaction.cpp).
add_executable(log_compaction_test log_compaction_test.cpp)
target_link_libraries(log_compaction_test PRIVATE swima_mission_log GTest::gtest_main swima_warnings)
gtest_discover_tests(log_compaction_test)
