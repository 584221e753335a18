add_test(NAME cli.experiment COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_cli_test.sh $<TARGET_FILE:swarm>)
