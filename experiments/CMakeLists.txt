# experiments/: the paper's Section III experiments (open loop, closed loop, battery), run on
# the same firmware-and-world coupling as the swarm (sim/agent_coupling.h); above world/ and
# sim's coupling, below cli/.
add_library(swima_experiments experiment.cpp)
target_link_libraries(swima_experiments PUBLIC swima_coupling swima_agent swima_world nlohmann_json::nlohmann_json
                                        PRIVATE swima_warnings)
