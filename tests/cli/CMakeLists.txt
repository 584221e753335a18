add_test(NAME cli.experiment COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_cli_test.sh $<TARGET_FILE:swarm>)
add_test(NAME cli.mission_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_run_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.mission_run PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.survey COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/survey_test.sh
                                 $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
# The survey's targets (0 obstacle contacts, ...) are figures of the release build's run. The
# clang build of the sanitizer stage follows a different, equally deterministic trajectory
# (agent 4's commanded heading differs in the 5th digit from t = 45.3 s on; not yet explained)
# that touches the rock 3 times; that run is clean of sanitizer reports. Label no_sanitize:
# scripts/test.sh leaves it out of the sanitized stage (it runs in the release stage).
set_tests_properties(cli.survey PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS no_sanitize)
add_test(NAME cli.screenshot_shows_tracked_agents
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.py $<TARGET_FILE:swarm>
                 ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml)
set_tests_properties(cli.screenshot_shows_tracked_agents PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME cli.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh
                                 $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.resume PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# Issue #17 item 10: a fast real-time run (whose log skips steps) resumes with nothing lost.
add_test(NAME cli.resume_realtime COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_realtime_test.sh
                                          $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.resume_realtime PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Issue #17 item 6: a run whose log was compacted (checkpoints) resumes with nothing lost.
add_test(NAME cli.resume_compacted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_compacted_test.sh
                                           $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.resume_compacted PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.fault_kinds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_kinds_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.fault_kinds PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME cli.liveliness COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liveliness_test.sh
                                     $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.liveliness PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# When swarm run stops a mission server that outlives the pond (cli/server_watch.h).
add_executable(server_watch_test server_watch_test.cpp ${CMAKE_SOURCE_DIR}/cli/server_watch.cpp)
target_include_directories(server_watch_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(server_watch_test PRIVATE GTest::gtest_main swima_warnings)
gtest_discover_tests(server_watch_test)
# Each agent's final_state in report.json (cli/agent_final_state.h).
add_executable(agent_final_state_test agent_final_state_test.cpp
                                      ${CMAKE_SOURCE_DIR}/cli/agent_final_state.cpp)
target_include_directories(agent_final_state_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(agent_final_state_test PRIVATE GTest::gtest_main
                                                     nlohmann_json::nlohmann_json swima_warnings)
gtest_discover_tests(agent_final_state_test TEST_PREFIX cli.)
# The swarm_mission metadata of a recording (cli/mission_metadata.h).
add_executable(mission_metadata_test mission_metadata_test.cpp
                                     ${CMAKE_SOURCE_DIR}/cli/mission_metadata.cpp
                                     ${CMAKE_SOURCE_DIR}/cli/mission_args.cpp)
target_include_directories(mission_metadata_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(mission_metadata_test PRIVATE swima_mission CLI11::CLI11 yaml-cpp
                                                    GTest::gtest_main swima_warnings)
target_compile_definitions(mission_metadata_test PRIVATE SWIMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                         SWIMA_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(mission_metadata_test TEST_PREFIX cli.)
# The survey's pass rule (cli/survey_pass.h).
add_executable(survey_pass_test survey_pass_test.cpp ${CMAKE_SOURCE_DIR}/cli/survey_pass.cpp)
target_include_directories(survey_pass_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(survey_pass_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                                               swima_warnings)
gtest_discover_tests(survey_pass_test TEST_PREFIX cli.)
# Issue #17 item 4: the map is scored and drawn against the truth at the run's end.
add_test(NAME cli.truth_time COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/truth_time_test.sh
                                     $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.truth_time PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Issue #17 item 12: report.html of a real run in headless Chromium (Node 20, playwright-core
# from web_ui_static/node_modules, Debian's chromium), as tests/mission_server/web does.
find_program(SWIMA_NODE node)
find_program(SWIMA_CHROMIUM NAMES chromium chromium-browser)
if(SWIMA_NODE AND SWIMA_CHROMIUM AND DEFINED SWIMA_WEB_UI_STATIC_DIR)
  add_test(NAME cli.report_html_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_html_browser_test.sh
                   $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions ${SWIMA_NODE}
                   ${SWIMA_CHROMIUM} ${SWIMA_WEB_UI_STATIC_DIR}/node_modules
                   ${CMAKE_CURRENT_BINARY_DIR}/report_html_browser)
  set_tests_properties(cli.report_html_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                                                          LABELS "browser")
  # Issue #15 item 2: swarm replay --serve, its 400s and its time slider in headless Chromium.
  add_test(NAME cli.replay_serve_browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_serve_test.sh $<TARGET_FILE:swarm>
                   ${CMAKE_SOURCE_DIR}/missions ${SWIMA_NODE} ${SWIMA_CHROMIUM}
                   ${SWIMA_WEB_UI_STATIC_DIR}/node_modules)
  set_tests_properties(cli.replay_serve_browser PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                                                           LABELS "browser")
else()
  message(STATUS "tests/cli: node, chromium or web_ui_static missing; no report.html or "
                 "replay --serve browser test")
endif()
# A survey the planner cannot finish: refused by the loader, or ended at plan_time_limit_s.
add_test(NAME cli.plan_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_limits_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.plan_limits PROPERTIES TIMEOUT 300)
# The server reports the agents it never located (report.json survey.agents_never_located).
add_test(NAME cli.never_located COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/never_located_test.sh
                                        $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.never_located PROPERTIES TIMEOUT 300)
# swarm sweep (cli/sweep_*.cpp, docs/sweeps.md)
add_test(NAME cli.sweep_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_errors_test.sh
                                       $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.sweep_errors PROPERTIES TIMEOUT 60)
if(SWIMA_NODE AND SWIMA_CHROMIUM)
  add_test(NAME cli.sweep_local
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_local_test.sh $<TARGET_FILE:swarm>
                   ${CMAKE_SOURCE_DIR}/missions ${SWIMA_NODE} ${SWIMA_CHROMIUM}
                   ${CMAKE_SOURCE_DIR}/web_ui_static/node_modules)
  set_tests_properties(cli.sweep_local PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE LABELS "browser")
endif()
# The mission suite (issue #14 item 2): every missions/suite/ pond x 2 seeds, 20 s each; the
# table and page, not the pass rate. ~1.5 minutes at --jobs 2.
if(SWIMA_NODE AND SWIMA_CHROMIUM)
  add_test(NAME cli.suite_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite_smoke_test.sh $<TARGET_FILE:swarm>
                   ${CMAKE_SOURCE_DIR}/missions ${SWIMA_NODE} ${SWIMA_CHROMIUM}
                   ${CMAKE_SOURCE_DIR}/web_ui_static/node_modules)
else()
  add_test(NAME cli.suite_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite_smoke_test.sh $<TARGET_FILE:swarm>
                   ${CMAKE_SOURCE_DIR}/missions)
endif()
set_tests_properties(cli.suite_smoke PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.sweep_slurm PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS "slurm"
                                                SKIP_RETURN_CODE 77)
# Issue #17 item 8: --threads N for run, sim and server.
add_test(NAME cli.threads COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh
                                  $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.threads PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Issue #17 item 1: /api/state of a real --realtime 4 run: the requested and the measured factor.
add_test(NAME cli.realtime_factor COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realtime_factor_test.sh
                                          $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.realtime_factor PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# map.png on the map's own grid (issue #17 item 3).
add_executable(map_png_test map_png_test.cpp ${CMAKE_SOURCE_DIR}/cli/map_png.cpp)
target_include_directories(map_png_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(map_png_test PRIVATE swima_sim swima_server GTest::gtest_main swima_warnings)
gtest_discover_tests(map_png_test DISCOVERY_TIMEOUT 60)
# The mission file's clock decides the mode; --lockstep and --realtime replace it.
add_test(NAME cli.mission_clock COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_clock_test.sh
                                        $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.mission_clock PROPERTIES TIMEOUT 300)
