// RawReader: receives a topic's samples as the bytes Cyclone holds for them, the serialized
// form on the wire (the 4-byte CDR encapsulation header, then XCDR1 data), for a recorder that
// keeps exactly what was sent. dds_takecdr and ddsi_serdata stay inside dds/.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dds/detail/untyped.h"
#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/sample.h"
#include "dds/topic.h"

namespace swima::dds {

struct RawSample {
  std::vector<uint8_t> cdr;  // encapsulation header + payload, as serialized
  SampleInfo info;
};

namespace detail {
// Takes up to `max_samples` from `reader` with dds_takecdr and appends the ones with data to
// `out`; returns how many it took (state-change notices included).
std::size_t TakeCdr(dds_entity_t reader, std::size_t max_samples, std::vector<RawSample>& out);
}  // namespace detail

// Move-only; like Reader<T> it creates its own topic and reader and deletes both.
class RawReader {
 public:
  // The topic gets its profile (a participant's topic has one QoS for all its readers and
  // writers); the reader `reader_qos`, e.g. the profile with KeepAll() for a recorder.
  template <TopicType T>
  static RawReader For(const Participant& participant, const Qos& reader_qos) {
    Topic<T> topic(participant);
    Entity reader(detail::CreateReader(participant.handle(), topic.handle(), reader_qos));
    return RawReader(std::move(topic), std::move(reader), TopicTraits<T>::kTopicName);
  }

  // Removes up to `max_samples` samples and appends those with data to `out` (state-change
  // notices are dropped); returns the number removed, so fewer than `max_samples` means empty.
  std::size_t Take(std::vector<RawSample>& out, std::size_t max_samples = 256) {
    return detail::TakeCdr(reader_.handle(), max_samples, out);
  }
  // Waits until a sample not yet taken is there; false on timeout.
  bool WaitForData(std::chrono::milliseconds timeout) const {
    return detail::WaitForData(reader_.handle(), timeout);
  }
  uint32_t MatchedPublications() const { return detail::MatchedPublications(reader_.handle()); }
  const char* topic_name() const noexcept { return topic_name_; }

 private:
  RawReader(Entity topic, Entity reader, const char* topic_name)
      : topic_(std::move(topic)), reader_(std::move(reader)), topic_name_(topic_name) {}

  Entity topic_;  // declared first: destroyed after the reader
  Entity reader_;
  const char* topic_name_;
};

}  // namespace swima::dds
