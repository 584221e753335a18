# sim/: the pond process (swarm sim): world + agents, each agent its own DDS participant.
# swima_coupling: the agent-world coupling without DDS (the swarm and the experiments run it).
add_library(swima_coupling agent_coupling.cpp)
target_include_directories(swima_coupling PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_coupling PUBLIC swima_agent swima_world PRIVATE swima_warnings)

add_library(swima_sim sim_host.cpp sim_setup.cpp sim_faults.cpp sim_resume.cpp sim_report.cpp
                      agent_node.cpp command_router.cpp parallel_for.cpp mission_setup.cpp
                      command_replay.cpp sim_controls.cpp stall_meter.cpp)
target_include_directories(swima_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_sim PUBLIC swima_coupling swima_agent swima_world swima_mission swima_dds swima_mission_log
                                       nlohmann_json::nlohmann_json
                      PRIVATE swima_warnings)
