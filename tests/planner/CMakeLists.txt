add_executable(swima_planner_tests
  dubins_words_test.cpp
  pond_snapshot_test.cpp
  free_radius_test.cpp
  allocation_test.cpp
  coverage_test.cpp
  transit_planner_test.cpp
  survey_planner_test.cpp
  plan_budget_test.cpp
  guidance_test.cpp
)
target_link_libraries(swima_planner_tests PRIVATE swima_planner swima_warnings GTest::gtest_main Threads::Threads)
gtest_discover_tests(swima_planner_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner)
