# swima_recorder: every DDS topic of a run into an MCAP file (ros2 profile) as the CDR bytes on
# the wire; used by the mission server (`swarm run --record FILE.mcap`).
file(GLOB swima_msg_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/idl/swarm_msgs/msg/*.msg)
list(SORT swima_msg_files)
set(msg_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/msg_definitions.cpp)
add_custom_command(
  OUTPUT ${msg_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${msg_cpp} "-DMSGS=${swima_msg_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_msgs.cmake
  DEPENDS ${swima_msg_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_msgs.cmake
  COMMENT "embed idl/swarm_msgs/msg/*.msg" VERBATIM)
add_library(swima_recorder
  offered_qos.cpp
  player.cpp
  recorder.cpp
  ros2_schema.cpp
  ros2msg_syntax.cpp
  ${msg_cpp})
target_include_directories(swima_recorder PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_recorder PUBLIC swima_dds swima_mcap PRIVATE swima_warnings)
set_target_properties(swima_recorder PROPERTIES POSITION_INDEPENDENT_CODE ON)
