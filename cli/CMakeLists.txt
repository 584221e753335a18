add_executable(swarm swarm_main.cpp experiment_command.cpp mission_args.cpp mission_commands.cpp
                     echo_command.cpp report_html.cpp report_html_data.cpp report_html_svg.cpp
                     map_png.cpp server_watch.cpp sweep_command.cpp sweep_file.cpp sweep_expand.cpp
                     sweep_yaml.cpp sweep_domain.cpp sweep_process.cpp sweep_runner.cpp
                     sweep_slurm.cpp sweep_collect.cpp sweep_html.cpp survey_pass.cpp
                     agent_final_state.cpp replay_command.cpp
                     recorded_steps.cpp mission_metadata.cpp stop_signal.cpp
                     replay_view.cpp replay_serve.cpp)
target_link_libraries(swarm PRIVATE swima_experiments swima_sim swima_server CLI11::CLI11 yaml-cpp
                                    swima_warnings)
target_compile_definitions(swarm PRIVATE SWIMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                         SWIMA_VERSION="${PROJECT_VERSION}")
