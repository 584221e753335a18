# swima_recorder: every DDS topic of a run into an MCAP file (ros2 profile) as the CDR bytes on
# the wire; used by the mission server (`swarm run --record FILE.mcap`).
add_library(swima_recorder
  offered_qos.cpp
  player.cpp
  recorder.cpp
  ros2_schema.cpp
  ros2msg_syntax.cpp)
target_include_directories(swima_recorder PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_recorder PUBLIC swima_dds swima_mcap PRIVATE swima_warnings)
set_target_properties(swima_recorder PROPERTIES POSITION_INDEPENDENT_CODE ON)
