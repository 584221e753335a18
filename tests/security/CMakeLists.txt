# DDS Security: a real `swarm run --secure` (credentials from scripts/make_security.sh) and
# outside participants with and without credentials. See run_security_test.sh.
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE swima_dds swima_warnings)

set(security_cmd bash ${CMAKE_CURRENT_SOURCE_DIR}/run_security_test.sh
    --swarm $<TARGET_FILE:swarm> --probe $<TARGET_FILE:security_probe>
    --config ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/cyclonedds.xml
    --mission ${CMAKE_CURRENT_SOURCE_DIR}/../../missions/pond_survey.yaml)
# swarm run --secure: outsiders without credentials see nothing and command nothing
add_test(NAME security_secure_run COMMAND ${security_cmd} --mode secure)
# the same run without --secure: the documented open behaviour
add_test(NAME security_open_run COMMAND ${security_cmd} --mode open)
# --secure with a directory that lacks a file: a clear message, no process started
add_test(NAME security_missing_file COMMAND ${security_cmd} --mode files)
set_tests_properties(security_secure_run security_open_run security_missing_file PROPERTIES
  LABELS "security" TIMEOUT 150 RUN_SERIAL TRUE)
