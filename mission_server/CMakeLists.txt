# mission_server/: the mission server (swarm server) and its renderer.
add_library(swima_server server.cpp server_setup.cpp server_render.cpp server_ui.cpp
                         server_resume.cpp server_checkpoint.cpp server_report.cpp inputs.cpp sample_store.cpp sample_locator.cpp guidance.cpp
                         survey.cpp energy_estimator.cpp energy_recall.cpp mapping_output.cpp frame_builder.cpp foxglove_bridge.cpp foxglove_scene.cpp)
target_sources(swima_server PRIVATE survey_setup.cpp)
target_sources(swima_server PRIVATE server_recorded.cpp ui_state.cpp)
target_sources(swima_server PRIVATE server_status.cpp survey_phase.cpp)
target_include_directories(swima_server PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_server PUBLIC swima_mission swima_dds swima_planner swima_mapping
                                          swima_render swima_web swima_foxglove swima_mission_log swima_recorder
                                          nlohmann_json::nlohmann_json
                                   PRIVATE swima_warnings)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt AND NOT "mission_server/render" IN_LIST SWIMA_EXCLUDE)
  add_subdirectory(render)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mapping/CMakeLists.txt AND NOT "mission_server/mapping" IN_LIST SWIMA_EXCLUDE)
  add_subdirectory(mapping)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/CMakeLists.txt AND NOT "mission_server/foxglove" IN_LIST SWIMA_EXCLUDE)
  add_subdirectory(foxglove)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/web/CMakeLists.txt AND NOT "mission_server/web" IN_LIST SWIMA_EXCLUDE)
  add_subdirectory(web)
endif()
