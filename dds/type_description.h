// A ROS 2 message type as REP-2011 describes it (type_description_interfaces/msg/*): the fields
// of its .msg file, each with its rosidl field type, and every type it references. What
// dds/type_hash.h hashes; no project types here.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace swima::dds {

// type_description_interfaces/msg/FieldType
struct RosFieldType {
  uint8_t type_id = 0;           // FieldType.msg's FIELD_TYPE_* (3 uint8, 51 uint8[N], ...)
  uint64_t capacity = 0;         // N of T[N] and T[<=N]
  uint64_t string_capacity = 0;  // N of string<=N
  std::string nested_type_name;  // "pkg/msg/Name" for a message-typed field
  friend bool operator==(const RosFieldType&, const RosFieldType&) = default;
};

// type_description_interfaces/msg/Field (its default_value is not hashed, so not kept)
struct RosField {
  std::string name;
  RosFieldType type;
  friend bool operator==(const RosField&, const RosField&) = default;
};

// type_description_interfaces/msg/IndividualTypeDescription
struct RosIndividualType {
  std::string type_name;  // "swarm_msgs/msg/AgentTelemetry"
  std::vector<RosField> fields;
};

// type_description_interfaces/msg/TypeDescription
struct RosTypeDescription {
  RosIndividualType type_description;
  std::vector<RosIndividualType> referenced_type_descriptions;  // sorted by type_name
};

// The fields of `msg_text`, the .msg file of `type_name` ("pkg/msg/Name"), read as
// rosidl_adapter reads it (constants and comments dropped; a message without fields gets
// rosidl's uint8 structure_needs_at_least_one_member). Throws std::invalid_argument on a line
// it cannot read.
RosIndividualType ParseMsgFields(std::string_view type_name, std::string_view msg_text);

// The .msg text of a type by name ("pkg/msg/Name"); throws std::invalid_argument if unknown.
using MsgTextLookup = std::function<std::string_view(const std::string& type_name)>;

// `type_name` and every type its fields reference, directly or not, as
// rosidl_generator_type_description assembles them.
RosTypeDescription DescribeRosType(const std::string& type_name, const MsgTextLookup& lookup);

}  // namespace swima::dds
