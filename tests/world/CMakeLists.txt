# Tests of world/: hydrodynamics against hand values, the pond's drag-thrust balance, walls,
# obstacles, held bodies and the SI <-> Box2D unit boundary.
add_executable(swima_world_tests hydrodynamics_test.cpp pond_test.cpp)
target_link_libraries(swima_world_tests PRIVATE swima_world GTest::gtest_main swima_warnings)
gtest_discover_tests(swima_world_tests TEST_PREFIX "world." DISCOVERY_TIMEOUT 60)
