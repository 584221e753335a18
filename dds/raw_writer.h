// RawWriter: publishes a topic's samples given as their serialized bytes (the 4-byte CDR
// encapsulation header, then XCDR1 data), the counterpart of RawReader for a player that sends
// again exactly what was recorded. Cyclone 0.10.2 exports no way to get a topic's sertype (so
// no dds_writecdr from plain bytes): the bytes are checked and byte-swapped by Cyclone's own
// dds_stream_normalize_data, read into a sample by dds_stream_read with the topic descriptor's
// ops (dds/cdr_sample.h), and written with dds_write, which serializes them again into the
// same bytes.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <utility>

#include "dds/cdr_sample.h"
#include "dds/detail/untyped.h"
#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/topic.h"

namespace swima::dds {

namespace detail {
// Deserializes `cdr` as a sample of `descriptor` and writes it; throws std::invalid_argument
// naming what is wrong if `cdr` is not a well-formed XCDR1 sample of that type.
void WriteCdr(dds_entity_t writer, const dds_topic_descriptor_t* descriptor,
              std::span<const uint8_t> cdr);
// dds_wait_for_acks: true when every matched reliable reader has acknowledged everything.
bool WaitForAcks(dds_entity_t writer, std::chrono::milliseconds timeout);
}  // namespace detail

// Move-only; like Writer<T> it creates its own topic and writer and deletes both.
class RawWriter {
 public:
  template <TopicType T>
  static RawWriter For(const Participant& participant,
                       const Qos& qos = TopicTraits<T>::DefaultQos()) {
    Topic<T> topic(participant, qos);
    Entity writer(detail::CreateWriter(participant.handle(), topic.handle(), qos));
    return RawWriter(std::move(topic), std::move(writer), TopicTraits<T>::Descriptor(),
                     TopicTraits<T>::kTopicName);
  }

  // Publishes one sample; throws std::invalid_argument if `cdr` does not parse as one.
  void Write(std::span<const uint8_t> cdr) { detail::WriteCdr(writer_.handle(), descriptor_, cdr); }
  // Throws as Write() would, and writes nothing.
  void Check(std::span<const uint8_t> cdr) const { detail::CheckCdr(descriptor_, cdr); }
  uint32_t MatchedSubscriptions() const { return detail::MatchedSubscriptions(writer_.handle()); }
  bool WaitForAcks(std::chrono::milliseconds timeout) const {
    return detail::WaitForAcks(writer_.handle(), timeout);
  }
  const char* topic_name() const noexcept { return topic_name_; }

 private:
  RawWriter(Entity topic, Entity writer, const dds_topic_descriptor_t* descriptor,
            const char* topic_name)
      : topic_(std::move(topic)),
        writer_(std::move(writer)),
        descriptor_(descriptor),
        topic_name_(topic_name) {}

  Entity topic_;  // declared first: destroyed after the writer
  Entity writer_;
  const dds_topic_descriptor_t* descriptor_;
  const char* topic_name_;
};

}  // namespace swima::dds
