// The `offered_qos_profiles` metadata of a ros2-profile MCAP channel: the writers' QoS as the
// YAML list rosbag2 (Humble) writes, with rmw's enum values.
#pragma once

#include <string>

#include "dds/qos.h"

namespace swima::recorder {

std::string OfferedQosProfilesYaml(const dds::QosPolicies& qos);

}  // namespace swima::recorder
