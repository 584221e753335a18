# libFuzzer targets (clang only: SWIMA_FUZZ, see cmake/swima_sanitize.cmake), one per family of
# handlers that take bytes from outside: the mission file, the web UI's HTTP requests, and the
# DDS samples the pond and the firmware act on. Each is registered in ctest as a bounded run
# (SWIMA_FUZZ_SECONDS each) over its seed corpus in corpus/<target>/, failing on any crash,
# sanitizer report or broken contract (fuzz_support.h). New inputs go to the build tree, never
# to the source corpus; longer campaigns: scripts/fuzz.sh TARGET SECONDS.
if(NOT SWIMA_FUZZ)
  return()
endif()

set(SWIMA_FUZZ_SECONDS 10 CACHE STRING "Seconds of fuzzing per target in ctest")

# the sanitizer runtime options and suppressions every fuzz run uses
set(swima_fuzz_env
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/ubsan.supp"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")

# fuzz target NAME from NAME.cpp, linked to LIBS; DICT: an optional libFuzzer dictionary
function(swima_fuzz_target name)
  cmake_parse_arguments(arg "" "DICT" "LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${arg_INCLUDES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} swima_warnings)

  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
  set(fuzz_args -max_total_time=${SWIMA_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                -print_final_stats=1 -artifact_prefix=${work}/artifacts/)
  if(arg_DICT)
    list(APPEND fuzz_args -dict=${CMAKE_CURRENT_SOURCE_DIR}/${arg_DICT})
  endif()
  # the first corpus directory is where libFuzzer writes what it finds: the build tree's
  add_test(NAME fuzz.${name} COMMAND ${name} ${fuzz_args} ${work}/corpus ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300
                                               ENVIRONMENT "${swima_fuzz_env}")
endfunction()

swima_fuzz_target(fuzz_mission_loader LIBS swima_mission DICT mission.dict)
swima_fuzz_target(fuzz_sim_controls LIBS swima_sim)
swima_fuzz_target(fuzz_heading_commands LIBS swima_sim swima_firmware)
if(TARGET swima_web)
  # static_files.h is internal to swima_web
  swima_fuzz_target(fuzz_ui_command LIBS swima_web
                    INCLUDES ${PROJECT_SOURCE_DIR}/mission_server/web/src)
  swima_fuzz_target(fuzz_http_server LIBS swima_web nlohmann_json::nlohmann_json DICT http.dict)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/mission_server/inputs.h AND TARGET swima_server)
  swima_fuzz_target(fuzz_mission_server_inputs LIBS swima_server)
endif()
swima_fuzz_target(fuzz_mcap_reader LIBS swima_mcap)
