add_executable(swima_planner_tests
  test_geometry.cpp
  test_dubins_words.cpp
  test_pond_snapshot.cpp
  test_free_radius.cpp
  test_allocation.cpp
  test_coverage.cpp
  test_transit_planner.cpp
  test_survey_planner.cpp
  test_plan_budget.cpp
  test_guidance.cpp
)
target_link_libraries(swima_planner_tests PRIVATE swima_planner swima_warnings GTest::gtest_main Threads::Threads)
gtest_discover_tests(swima_planner_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner)
