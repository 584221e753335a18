# Scaling benchmark (bench/scale/README.md). Not part of `all`: run it on purpose with
#   cmake --build build --target bench_scale          (10, 100, 1000 agents, ~15 min)
#   cmake --build build --target bench_scale_full     (10 ... 10000 agents, about an hour)
# Results go to bench/results/ (scale.json, scale.md, scale.png when matplotlib is there).
foreach(kind quick full)
  if(kind STREQUAL "quick")
    set(name bench_scale)
    set(extra --quick)
  else()
    set(name bench_scale_full)
    set(extra)
  endif()
  add_custom_target(${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_scale.sh --swarm $<TARGET_FILE:swarm> ${extra}
            --out ${PROJECT_SOURCE_DIR}/bench/results
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "Scaling benchmark (${kind}): bench/results/scale.md")
  add_dependencies(${name} swarm)
endforeach()
