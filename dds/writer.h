// Writer<T>: publishes T on its topic from one participant.
#pragma once

#include <chrono>
#include <cstdint>
#include <utility>

#include "dds/detail/untyped.h"
#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/topic.h"

namespace swima::dds {

// Move-only; creates its own topic and writer in the constructor, deletes both (writer
// first) in the destructor. Throws Error when Cyclone refuses.
//   Writer<AgentTelemetry> writer(participant);                   // the topic's profile
//   Writer<AgentTelemetry> writer(participant, qos::Telemetry()); // or any Qos
template <TopicType T>
class Writer {
 public:
  explicit Writer(const Participant& participant, const Qos& qos = TopicTraits<T>::DefaultQos())
      : topic_(participant, qos),
        writer_(detail::CreateWriter(participant.handle(), topic_.handle(), qos)) {}
  Writer(Writer&&) noexcept = default;
  // Deletes the old writer before its topic, as the destructor does.
  Writer& operator=(Writer&& other) noexcept {
    if (this != &other) {
      writer_ = std::move(other.writer_);
      topic_ = std::move(other.topic_);
    }
    return *this;
  }

  // Publishes one sample. The sample's strings and sequences are only read, never kept.
  void Write(const T& sample) { detail::Write(writer_.handle(), &sample); }
  // Sends what batching (SetWriteBatching) has queued for this writer.
  void Flush() { detail::Flush(writer_.handle()); }

  // Readers currently matched with this writer.
  uint32_t MatchedSubscriptions() const { return detail::MatchedSubscriptions(writer_.handle()); }
  // Whether a matched reader carries this entity name (Qos::EntityName); costs a discovery
  // lookup per matched reader.
  bool MatchedSubscriptionNamed(const std::string& name) const {
    return detail::MatchedSubscriptionNamed(writer_.handle(), name.c_str());
  }
  // Waits until at least `count` readers match; false on timeout.
  bool WaitForSubscriptions(uint32_t count, std::chrono::milliseconds timeout) const {
    return detail::WaitForCount(&detail::MatchedSubscriptions, writer_.handle(), count, timeout);
  }

  dds_entity_t handle() const noexcept { return writer_.handle(); }
  dds_instance_handle_t InstanceHandle() const { return writer_.InstanceHandle(); }
  static constexpr const char* topic_name() noexcept { return TopicTraits<T>::kTopicName; }

 private:
  Topic<T> topic_;  // declared first: destroyed after the writer
  Entity writer_;
};

// Process-wide: when on, write() queues samples until Flush() (or the queue fills), which
// cuts packets when many writers publish each step. Off by default.
void SetWriteBatching(bool enabled) noexcept;

}  // namespace swima::dds
