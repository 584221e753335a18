# Soak benchmark (bench/soak/README.md). Not part of `all`: run it on purpose with
#   cmake --build build --target bench_soak        (1000 agents, 2 simulated hours, ~90 min)
add_custom_target(bench_soak
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak_bench.py --swarm $<TARGET_FILE:swarm> --agents 1000
          --duration 7200 --every 30 --out ${PROJECT_SOURCE_DIR}/bench/results
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL
  COMMENT "Soak benchmark: bench/results/soak.md")
add_dependencies(bench_soak swarm)
