# Tests of geom/: one file per header.
add_executable(geom_tests
  angle_test.cpp
  clip_test.cpp
  convex_test.cpp
  grid_spec_test.cpp
  interval_test.cpp
  line_intervals_test.cpp
  polygon_test.cpp
  segment_test.cpp
  shapes_test.cpp
)
target_link_libraries(geom_tests PRIVATE swima_geom swima_warnings GTest::gtest_main)
gtest_discover_tests(geom_tests DISCOVERY_TIMEOUT 60)
