// RosNode: a participant announced as one ROS 2 node on ros_discovery_info, the way each
// rmw_cyclonedds context does (rmw_dds_common::GraphCache), so `ros2 node list` names it and
// `ros2 node info` lists its readers and writers.
#pragma once

#include <optional>
#include <string>

#include "dds/participant.h"
#include "dds/topic_traits.h"
#include "dds/writer.h"

namespace swima::dds {

// Move-only. Publishes, in its constructor, a ParticipantEntitiesInfo with the participant's
// GUID and one node (namespace "/", `node_name`, a ROS 2 name: [A-Za-z_][A-Za-z0-9_]*) holding
// every reader and writer the participant has then, built-in and ros_discovery_info's own
// left out; Publish() again after making more. Transient-local: a ROS 2 tool started later
// gets it too. Throws Error when Cyclone refuses, std::invalid_argument for a bad name.
class RosNode {
 public:
  RosNode(const Participant& participant, std::string node_name);

  void Publish();

  const std::string& node_name() const noexcept { return node_name_; }

 private:
  dds_entity_t participant_;  // the handle: it stays valid when the Participant object moves
  Guid participant_guid_;
  std::string node_name_;
  Writer<ParticipantEntitiesInfo> writer_;
};

// A RosNode, or none when DDS Security refuses the participant the ros_discovery_info writer
// (credentials made before scripts/make_security.sh granted it): the ROS graph is only
// informative, so the run goes on, saying so on stderr once.
std::optional<RosNode> MakeRosNodeIfAllowed(const Participant& participant, std::string node_name);

}  // namespace swima::dds
