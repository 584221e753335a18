add_executable(swarm swarm_main.cpp experiment_command.cpp)
target_link_libraries(swarm PRIVATE swima_experiments CLI11::CLI11 swima_warnings)
