// ROS 2 type hashes (REP-2011, RIHS01), as Iron and later compute them at build time
// (rosidl_generator_type_description) and rmw_cyclonedds announces them in each reader's and
// writer's USER_DATA as "typehash=RIHS01_<64 hex>;".
#pragma once

#include <string>
#include <string_view>

#include "dds/type_description.h"

namespace swima::dds {

// The text RIHS01 hashes: `description` without default values as Python's
// json.dumps(..., separators=(', ', ': ')) writes it.
std::string TypeHashJson(const RosTypeDescription& description);

// "RIHS01_" + the SHA-256 of TypeHashJson, in lowercase hex.
std::string Rihs01TypeHash(const RosTypeDescription& description);

// "swarm_msgs/msg/AgentTelemetry" for the DDS type name "swarm_msgs::msg::dds_::AgentTelemetry_"
// (rosidl's mapping); "" for a name of another form.
std::string RosTypeNameOf(std::string_view dds_type_name);

// The RIHS01 hash of a ROS 2 type in idl/ (its .msg in idl/<package>/msg/), by DDS type name,
// computed once per type; "" for a type idl/ has no .msg of.
const std::string& TypeHashOfDdsType(std::string_view dds_type_name);

// rmw_cyclonedds' USER_DATA of a reader or writer of `dds_type_name`: "typehash=RIHS01_...;",
// or "" when TypeHashOfDdsType has none (rmw_cyclonedds then sends none either).
std::string TypeHashUserData(std::string_view dds_type_name);

}  // namespace swima::dds
