# ROS 2 package of the swima-swarm messages. Not part of the swima-swarm build (there is no
# ROS here); build it in a colcon workspace. Fields must match ../*.idl: the swima-swarm test
# IdlMsgConsistency checks this file list and every field.
cmake_minimum_required(VERSION 3.8)
project(swarm_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/AgentTelemetry.msg"
  "msg/TrackerPose.msg"
  "msg/HeadingCommand.msg"
  "msg/PollutionSample.msg"
  "msg/MissionStatus.msg"
  "msg/Frame.msg"
  "msg/Clock.msg"
  "msg/StepAck.msg"
  "msg/SimControl.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
