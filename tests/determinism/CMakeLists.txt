# The outputs of seeds 1-3 of the default mission and of fault_drill (lockstep) against the
# hashes stored from the commit before the restructure (issue #13). Figures of the gcc release
# build, hence no_sanitize. Since issue #17 item 9 the clang release build reproduces them too;
# determinism.cross_compiler below checks the first 60 s in the sanitizer build.
add_test(NAME determinism.outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.sh check $<TARGET_FILE:swarm>
                 ${PROJECT_SOURCE_DIR}/missions ${CMAKE_CURRENT_SOURCE_DIR}/reference_outputs.sha256)
set_tests_properties(determinism.outputs PROPERTIES LABELS "no_sanitize" TIMEOUT 300)

# gcc against clang (issue #17, item 9; docs/determinism.md): in a clang build (scripts/test.sh's
# sanitizer stage), the default mission's first 60 s must match the release (gcc) build's.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(SWIMA_OTHER_SWARM ${PROJECT_SOURCE_DIR}/build/bin/swarm
      CACHE FILEPATH "swarm of the gcc release build, for determinism.cross_compiler")
  add_test(NAME determinism.cross_compiler
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross_compiler.sh ${SWIMA_OTHER_SWARM}
                   $<TARGET_FILE:swarm> ${PROJECT_SOURCE_DIR}/missions)
  set_tests_properties(determinism.cross_compiler PROPERTIES TIMEOUT 300)
endif()
