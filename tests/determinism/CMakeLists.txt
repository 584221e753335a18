# The outputs of seeds 1-3 of the default mission and of fault_drill (lockstep) against the
# hashes stored from the commit before the restructure (issue #13). Figures of the gcc release
# build: clang's trajectory leaves gcc's at t = 45 s (issue #17), hence no_sanitize.
add_test(NAME determinism.outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.sh check $<TARGET_FILE:swarm>
                 ${PROJECT_SOURCE_DIR}/missions ${CMAKE_CURRENT_SOURCE_DIR}/reference_outputs.sha256)
set_tests_properties(determinism.outputs PROPERTIES LABELS "no_sanitize" TIMEOUT 300)
