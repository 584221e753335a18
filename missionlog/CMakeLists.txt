# missionlog/: the mission log (OUT/mission.log), written by the mission server and read by both
# it (--resume) and the pond (command replay); just above idl/ and dds/, below sim/ and the server.
add_library(swima_mission_log mission_log.cpp log_compaction.cpp)
target_include_directories(swima_mission_log PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_mission_log PUBLIC swima_dds nlohmann_json::nlohmann_json
                                        PRIVATE swima_warnings)
