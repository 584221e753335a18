// The ROS 2 message definitions of swarm_msgs (idl/swarm_msgs/msg/*.msg), embedded at build
// time by embed_msgs.cmake.
#pragma once

#include <string_view>
#include <vector>

namespace swima::recorder {

struct MsgDefinition {
  std::string_view name;  // "AgentTelemetry"
  std::string_view text;  // the .msg file
};

const std::vector<MsgDefinition>& MsgDefinitions();

}  // namespace swima::recorder
