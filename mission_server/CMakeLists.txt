# mission_server/: the mission server (swarm server) and its renderer.
add_library(swima_server server.cpp guidance.cpp)
target_include_directories(swima_server PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_server PUBLIC swima_mission swima_dds nlohmann_json::nlohmann_json
                                   PRIVATE swima_warnings)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt AND NOT "mission_server/render" IN_LIST SWIMA_EXCLUDE)
  add_subdirectory(render)
endif()
