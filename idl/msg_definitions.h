// The ROS 2 message definitions of the packages in idl/ (swarm_msgs, and the rmw_dds_common
// messages of ros_discovery_info), embedded at build time by embed_msgs.cmake.
#pragma once

#include <string_view>
#include <vector>

namespace swima::idl {

struct MsgDefinition {
  std::string_view package;  // "swarm_msgs"
  std::string_view name;     // "AgentTelemetry"
  std::string_view text;     // the .msg file
};

// Every idl/<package>/msg/<Name>.msg, sorted by path.
const std::vector<MsgDefinition>& MsgDefinitions();

}  // namespace swima::idl
