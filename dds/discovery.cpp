#include "dds/discovery.h"

#include <dds/dds.h>

#include <array>
#include <string_view>
#include <thread>
#include <tuple>

#include "dds/error.h"

namespace swima::dds {
namespace {

constexpr std::size_t kBatch = 64;
constexpr std::string_view kBuiltinTypePrefix = "org::eclipse::cyclonedds::builtin::";

dds_entity_t CreateBuiltinReader(const Participant& participant, dds_entity_t builtin_topic) {
  return Check(dds_create_reader(participant.handle(), builtin_topic, nullptr, nullptr),
               "dds_create_reader(builtin topic)");
}

// Takes every pending sample of a built-in reader with loans and hands each to `apply`
// (valid data: alive; else: the key is gone).
template <typename Sample, typename Apply>
void Drain(dds_entity_t reader, Apply apply) {
  while (true) {
    std::array<void*, kBatch> buffers{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const int32_t n = Check(dds_take(reader, buffers.data(), infos.data(), kBatch, kBatch),
                            "dds_take(builtin topic)");
    for (int32_t i = 0; i < n; ++i) {
      const auto& info = infos[static_cast<std::size_t>(i)];
      const bool alive = info.valid_data && info.instance_state == DDS_IST_ALIVE;
      apply(*static_cast<const Sample*>(buffers[static_cast<std::size_t>(i)]), alive);
    }
    if (n > 0) (void)dds_return_loan(reader, buffers.data(), n);
    if (n < static_cast<int32_t>(kBatch)) return;
  }
}

template <typename Key, typename Value>
std::vector<Value> Values(const std::map<Key, Value>& map) {
  std::vector<Value> values;
  values.reserve(map.size());
  for (const auto& [key, value] : map) values.push_back(value);
  return values;
}

void ApplyEndpoint(std::map<Guid, DiscoveredEndpoint>& map, const dds_builtintopic_endpoint_t& e,
                   bool alive) {
  const Guid guid = ToGuid(e.key);
  // Cyclone lists this process's built-in topic readers (ours included); they are not on the
  // wire and not of interest.
  if (e.type_name != nullptr && std::string_view(e.type_name).starts_with(kBuiltinTypePrefix)) {
    return;
  }
  if (!alive) {
    map.erase(guid);
    return;
  }
  map[guid] = DiscoveredEndpoint{guid, ToGuid(e.participant_key),
                                 e.topic_name != nullptr ? e.topic_name : "",
                                 e.type_name != nullptr ? e.type_name : ""};
}

}  // namespace

DiscoveryMonitor::DiscoveryMonitor(const Participant& participant)
    : participants_reader_(CreateBuiltinReader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT)),
      publications_reader_(CreateBuiltinReader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION)),
      subscriptions_reader_(CreateBuiltinReader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION)) {}

DiscoverySnapshot DiscoveryMonitor::Update() {
  Drain<dds_builtintopic_participant_t>(
      participants_reader_.handle(), [this](const dds_builtintopic_participant_t& p, bool alive) {
        const Guid guid = ToGuid(p.key);
        if (!alive) {
          participants_.erase(guid);
          return;
        }
        DiscoveredParticipant& entry = participants_[guid];
        entry.guid = guid;
        char* name = nullptr;
        if (p.qos != nullptr && dds_qget_entity_name(p.qos, &name) && name != nullptr) {
          entry.name = name;
          dds_free(name);
        }
      });
  Drain<dds_builtintopic_endpoint_t>(publications_reader_.handle(),
                                     [this](const dds_builtintopic_endpoint_t& e, bool alive) {
                                       ApplyEndpoint(publications_, e, alive);
                                     });
  Drain<dds_builtintopic_endpoint_t>(subscriptions_reader_.handle(),
                                     [this](const dds_builtintopic_endpoint_t& e, bool alive) {
                                       ApplyEndpoint(subscriptions_, e, alive);
                                     });
  return DiscoverySnapshot{Values(participants_), Values(publications_), Values(subscriptions_)};
}

DiscoverySnapshot Discover(const Participant& participant, std::chrono::milliseconds settle_time) {
  DiscoveryMonitor monitor(participant);
  std::this_thread::sleep_for(settle_time);
  return monitor.Update();
}

std::vector<TopicSummary> SummarizeTopics(const DiscoverySnapshot& snapshot) {
  std::map<std::tuple<std::string, std::string>, TopicSummary> rows;
  auto row = [&rows](const DiscoveredEndpoint& e) -> TopicSummary& {
    TopicSummary& r = rows[{e.topic_name, e.type_name}];
    r.topic_name = e.topic_name;
    r.type_name = e.type_name;
    return r;
  };
  for (const auto& e : snapshot.publications) ++row(e).writers;
  for (const auto& e : snapshot.subscriptions) ++row(e).readers;
  return Values(rows);
}

}  // namespace swima::dds
