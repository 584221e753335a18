add_test(NAME cli.experiment COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_cli_test.sh $<TARGET_FILE:swarm>)
add_test(NAME cli.mission_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_run_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.mission_run PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.survey COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/survey_test.sh
                                 $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.survey PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.screenshot_shows_tracked_agents
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.py $<TARGET_FILE:swarm>
                 ${CMAKE_SOURCE_DIR}/missions/pond_survey.yaml)
set_tests_properties(cli.screenshot_shows_tracked_agents PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME cli.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh
                                 $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.resume PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME cli.fault_kinds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_kinds_test.sh
                                      $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.fault_kinds PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME cli.liveliness COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liveliness_test.sh
                                     $<TARGET_FILE:swarm> ${CMAKE_SOURCE_DIR}/missions)
set_tests_properties(cli.liveliness PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
