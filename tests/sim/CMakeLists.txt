# Tests of sim/: the command router and the SimControl decisions, the host's step over real DDS
# on a test domain (tests/dds/test_domain.h), and the stored determinism hash.
add_executable(sim_tests command_replay_test.cpp command_router_test.cpp sim_controls_test.cpp
                         sim_host_test.cpp stall_meter_test.cpp)
target_link_libraries(sim_tests PRIVATE swima_sim GTest::gtest_main swima_warnings)
target_compile_definitions(sim_tests PRIVATE SWIMA_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
gtest_discover_tests(sim_tests TEST_PREFIX sim. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS dds)

# No DDS. Label no_sanitize: clang's libm may give other last bits than the stored hash's.
add_executable(sim_determinism_hash_test determinism_hash_test.cpp)
target_link_libraries(sim_determinism_hash_test PRIVATE swima_coupling swima_sim GTest::gtest_main
                                                        swima_warnings)
target_compile_definitions(sim_determinism_hash_test
                           PRIVATE SWIMA_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
gtest_discover_tests(sim_determinism_hash_test TEST_PREFIX sim. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS no_sanitize)
