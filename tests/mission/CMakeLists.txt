# Tests of mission/: the loader on the shipped missions and on broken
# files (real files in a temporary directory), placement rules, and a seeded mutation fuzz.
add_executable(mission_tests
  load_mission_test.cpp
  mission_errors_test.cpp
  placement_test.cpp
  serve_address_test.cpp
  mission_fuzz_test.cpp
)
target_link_libraries(mission_tests PRIVATE swima_mission swima_warnings GTest::gtest_main)
target_compile_definitions(mission_tests PRIVATE SWIMA_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
gtest_discover_tests(mission_tests DISCOVERY_TIMEOUT 60)
