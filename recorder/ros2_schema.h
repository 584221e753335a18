// ros2msg schemas (MCAP's well-known schema encoding for ROS 2): a type's .msg text, then for
// each swarm_msgs type it uses, directly or not, a line of 80 '=', "MSG: swarm_msgs/msg/X" and
// that type's .msg text.
#pragma once

#include <string>
#include <string_view>

namespace swima::recorder {

inline constexpr const char* kRosPackage = "swarm_msgs";

// "swarm_msgs/msg/AgentTelemetry" for "swarm_msgs::msg::dds_::AgentTelemetry_" (the DDS type
// name rmw_cyclonedds uses); throws std::invalid_argument for another form.
std::string RosTypeName(std::string_view dds_type_name);

// "/swarm/clock" for "rt/swarm/clock": the ROS 2 name of a topic rmw_cyclonedds prefixes with
// "rt"; a name without the prefix gets a leading '/'.
std::string RosTopicName(const std::string& dds_topic);

// The ros2msg schema of "swarm_msgs/msg/X"; throws std::invalid_argument if swarm_msgs has no
// such message.
std::string Ros2MsgSchema(const std::string& ros_type_name);

}  // namespace swima::recorder
