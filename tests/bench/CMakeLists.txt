# The benchmark scripts keep working (their figures are in bench/results/, never checked here).
add_test(NAME bench.soak_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_smoke_test.sh
                                       $<TARGET_FILE:swarm>)
set_tests_properties(bench.soak_smoke PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
