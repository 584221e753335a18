#include "dds/ros_graph.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "dds/error.h"

namespace swima::dds {
namespace {

using Gid = rmw_dds_common_msg_dds__Gid_;

// rmw's convert_guid_to_gid: the 16 GUID bytes as they are on the wire.
Gid ToGid(const Guid& guid) {
  Gid gid{};
  std::copy(guid.bytes.begin(), guid.bytes.end(), gid.data);
  return gid;
}

std::vector<dds_entity_t> Children(dds_entity_t entity) {
  std::vector<dds_entity_t> out(64);
  dds_return_t n = dds_get_children(entity, out.data(), out.size());
  if (n > static_cast<dds_return_t>(out.size())) {  // more than room: ask again
    out.resize(static_cast<std::size_t>(n));
    n = dds_get_children(entity, out.data(), out.size());
  }
  out.resize(static_cast<std::size_t>(std::max<dds_return_t>(n, 0)));
  return out;
}

// A node's endpoints: user readers and writers, neither DDS's built-in ones ("DCPS*") nor the
// ros_discovery_info writer (rmw keeps its own out of every node too).
bool IsNodeEndpoint(dds_entity_t endpoint) {
  char topic_name[256];
  const dds_entity_t topic = dds_get_topic(endpoint);
  if (topic <= 0 || dds_get_name(topic, topic_name, sizeof topic_name) < 0) return false;
  const std::string_view name(topic_name);
  return name.substr(0, 4) != "DCPS" && name != TopicTraits<ParticipantEntitiesInfo>::kTopicName;
}

struct Endpoints {
  std::vector<Gid> readers, writers;
};

// Readers and writers hang off the participant's publishers and subscribers (implicit or not).
Endpoints EndpointsOf(dds_entity_t participant) {
  Endpoints out;
  for (const dds_entity_t group : Children(participant)) {
    for (const dds_entity_t e : Children(group)) {
      if (!IsNodeEndpoint(e)) continue;
      dds_guid_t guid;
      if (dds_get_guid(e, &guid) < 0) continue;
      if (dds_get_publisher(e) > 0)
        out.writers.push_back(ToGid(ToGuid(guid)));
      else if (dds_get_subscriber(e) > 0)
        out.readers.push_back(ToGid(ToGuid(guid)));
    }
  }
  return out;
}

bool IsRosName(const std::string& name) {
  if (name.empty() || name.size() > 255 || std::isdigit(static_cast<unsigned char>(name[0])))
    return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

}  // namespace

RosNode::RosNode(const Participant& participant, std::string node_name)
    : participant_(participant.handle()),
      participant_guid_(participant.guid()),
      node_name_(std::move(node_name)),
      writer_(participant) {
  if (!IsRosName(node_name_)) throw std::invalid_argument("not a ROS 2 node name: " + node_name_);
  Publish();
}

void RosNode::Publish() {
  Endpoints endpoints = EndpointsOf(participant_);
  rmw_dds_common_msg_dds__NodeEntitiesInfo_ node{};
  std::strncpy(node.node_namespace, "/", sizeof node.node_namespace - 1);
  std::strncpy(node.node_name, node_name_.c_str(), sizeof node.node_name - 1);
  node.reader_gid_seq._length = node.reader_gid_seq._maximum =
      static_cast<uint32_t>(endpoints.readers.size());
  node.reader_gid_seq._buffer = endpoints.readers.data();
  node.writer_gid_seq._length = node.writer_gid_seq._maximum =
      static_cast<uint32_t>(endpoints.writers.size());
  node.writer_gid_seq._buffer = endpoints.writers.data();
  ParticipantEntitiesInfo info{};
  info.gid = ToGid(participant_guid_);
  info.node_entities_info_seq._length = info.node_entities_info_seq._maximum = 1;
  info.node_entities_info_seq._buffer = &node;
  writer_.Write(info);  // only read: the buffers stay ours
}

std::optional<RosNode> MakeRosNodeIfAllowed(const Participant& participant, std::string node_name) {
  try {
    return std::optional<RosNode>(std::in_place, participant, node_name);
  } catch (const Error& e) {
    if (e.code() != DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) throw;
    std::fprintf(stderr,
                 "swarm: no ros_discovery_info (ROS 2 node list) for %s: its DDS Security grant "
                 "lacks the topic; remake the credentials (scripts/make_security.sh DIR --force)\n",
                 node_name.c_str());
    return std::nullopt;
  }
}

}  // namespace swima::dds
