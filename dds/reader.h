// Reader<T>: receives T on its topic in one participant.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "dds/detail/untyped.h"
#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/sample.h"
#include "dds/topic.h"

namespace swima::dds {

// Move-only; creates its own topic and reader in the constructor, deletes both (reader first)
// in the destructor. Throws Error when Cyclone refuses.
template <TopicType T>
class Reader {
 public:
  explicit Reader(const Participant& participant, const Qos& qos = TopicTraits<T>::DefaultQos())
      : topic_(participant, qos),
        reader_(detail::CreateReader(participant.handle(), topic_.handle(), qos)) {}
  Reader(Reader&&) noexcept = default;
  // Deletes the old reader before its topic, as the destructor does.
  Reader& operator=(Reader&& other) noexcept {
    if (this != &other) {
      reader_ = std::move(other.reader_);
      topic_ = std::move(other.topic_);
    }
    return *this;
  }

  // Removes and returns up to `max_samples` samples (oldest first per instance).
  std::vector<Sample<T>> Take(std::size_t max_samples = kDefaultMaxSamples) {
    return Collect(true, max_samples);
  }
  // Returns up to `max_samples` samples and leaves them in the reader (marked read).
  std::vector<Sample<T>> Read(std::size_t max_samples = kDefaultMaxSamples) {
    return Collect(false, max_samples);
  }
  // Waits until a sample not yet read or taken is there; false on timeout. For tools and
  // tests; loops that serve several readers use a WaitSet.
  bool WaitForData(std::chrono::milliseconds timeout) const {
    return detail::WaitForData(reader_.handle(), timeout);
  }

  // Writers currently matched with this reader.
  uint32_t MatchedPublications() const { return detail::MatchedPublications(reader_.handle()); }
  // Waits until at least `count` writers match; false on timeout.
  bool WaitForPublications(uint32_t count, std::chrono::milliseconds timeout) const {
    return detail::WaitForCount(&detail::MatchedPublications, reader_.handle(), count, timeout);
  }

  dds_entity_t handle() const noexcept { return reader_.handle(); }
  dds_instance_handle_t InstanceHandle() const { return reader_.InstanceHandle(); }
  static constexpr const char* topic_name() noexcept { return TopicTraits<T>::kTopicName; }

  static constexpr std::size_t kDefaultMaxSamples = 256;

 private:
  std::vector<Sample<T>> Collect(bool take, std::size_t max_samples) {
    std::vector<Sample<T>> samples(max_samples);
    std::vector<void*> buffers(max_samples);
    std::vector<SampleInfo> infos(max_samples);
    for (std::size_t i = 0; i < max_samples; ++i) buffers[i] = &samples[i].data_;
    const std::size_t count =
        detail::TakeInto(reader_.handle(), take, buffers.data(), infos.data(), max_samples);
    for (std::size_t i = 0; i < count; ++i) samples[i].info_ = infos[i];
    samples.resize(count);
    return samples;
  }

  Topic<T> topic_;  // declared first: destroyed after the reader
  Entity reader_;
};

}  // namespace swima::dds
