add_executable(swima_planner_bench planner_bench.cpp)
target_link_libraries(swima_planner_bench PRIVATE swima_planner swima_warnings)
add_executable(swima_planner_scale_bench scale_plan_bench.cpp)
target_link_libraries(swima_planner_scale_bench PRIVATE swima_server swima_planner swima_mission
                                                        swima_warnings)
