// Discovery: the participants, writers and readers a participant has discovered (the DDS
// built-in topics DCPSParticipant, DCPSPublication, DCPSSubscription), for `swarm topics`.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dds/entity.h"
#include "dds/participant.h"

namespace swima::dds {

struct DiscoveredParticipant {
  Guid guid;
  std::string name;  // the entity name it announced; empty if none
};

struct DiscoveredEndpoint {
  Guid guid;
  Guid participant_guid;
  std::string topic_name;
  std::string type_name;
};

struct DiscoverySnapshot {
  std::vector<DiscoveredParticipant> participants;  // sorted by guid, this process's included
  std::vector<DiscoveredEndpoint> publications;     // writers
  std::vector<DiscoveredEndpoint> subscriptions;    // readers
};

struct TopicSummary {
  std::string topic_name;
  std::string type_name;
  uint32_t writers = 0;
  uint32_t readers = 0;
};

// Watches the built-in topics from construction on; Update() applies what changed since.
class DiscoveryMonitor {
 public:
  explicit DiscoveryMonitor(const Participant& participant);

  // Everything alive now.
  DiscoverySnapshot Update();

 private:
  Entity participants_reader_;
  Entity publications_reader_;
  Entity subscriptions_reader_;
  std::map<Guid, DiscoveredParticipant> participants_;
  std::map<Guid, DiscoveredEndpoint> publications_;
  std::map<Guid, DiscoveredEndpoint> subscriptions_;
};

// Watches for `settle_time` and returns what was found (discovery takes a second or two).
DiscoverySnapshot Discover(const Participant& participant, std::chrono::milliseconds settle_time);

// One row per (topic, type), sorted by topic name: how many writers and readers use it.
std::vector<TopicSummary> SummarizeTopics(const DiscoverySnapshot& snapshot);

}  // namespace swima::dds
