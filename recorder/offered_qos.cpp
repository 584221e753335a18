#include "recorder/offered_qos.h"

#include <cstdint>

namespace swima::recorder {
namespace {

// rmw/types.h: rmw_qos_history_policy_e, rmw_qos_reliability_policy_e,
// rmw_qos_durability_policy_e, rmw_qos_liveliness_policy_e.
constexpr int kHistoryKeepLast = 1, kHistoryKeepAll = 2;
constexpr int kReliable = 1, kBestEffort = 2;
constexpr int kTransientLocal = 1, kVolatile = 2;
constexpr int kLivelinessAutomatic = 1, kLivelinessManualByTopic = 3;

// rosbag2's "infinite" duration: {sec: INT32_MAX, nsec: UINT32_MAX}.
std::string Duration(const char* name, int64_t ns) {
  const std::string sec = ns < 0 ? "2147483647" : std::to_string(ns / 1'000'000'000);
  const std::string nsec = ns < 0 ? "4294967295" : std::to_string(ns % 1'000'000'000);
  return "  " + std::string(name) + ":\n    sec: " + sec + "\n    nsec: " + nsec + "\n";
}

}  // namespace

std::string OfferedQosProfilesYaml(const dds::QosPolicies& q) {
  std::string y;
  y += "- history: " + std::to_string(q.keep_all ? kHistoryKeepAll : kHistoryKeepLast) + "\n";
  y += "  depth: " + std::to_string(q.keep_all ? 0 : q.depth) + "\n";
  y += "  reliability: " + std::to_string(q.reliable ? kReliable : kBestEffort) + "\n";
  y += "  durability: " + std::to_string(q.transient_local ? kTransientLocal : kVolatile) + "\n";
  y += Duration("deadline", -1);
  y += Duration("lifespan", -1);
  y += "  liveliness: " +
       std::to_string(q.manual_by_topic_liveliness ? kLivelinessManualByTopic
                                                   : kLivelinessAutomatic) +
       "\n";
  y += Duration("liveliness_lease_duration", q.liveliness_lease_ns);
  y += "  avoid_ros_namespace_conventions: false";
  return y;
}

}  // namespace swima::recorder
