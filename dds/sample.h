// Sample<T>: one received sample with its SampleInfo; owns what Cyclone allocated inside it.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <type_traits>

#include "dds/detail/untyped.h"
#include "dds/topic_traits.h"

namespace swima::dds {

enum class InstanceState : uint8_t {
  kAlive,      // a writer is writing this key
  kDisposed,   // a writer disposed it (e.g. an agent removed)
  kNoWriters,  // every writer of it is gone (e.g. the agent's process died)
};

// A writer (publication) as this participant knows it, 0 for none: Cyclone's
// dds_instance_handle_t under a name of this project, so code outside dds/ never spells it.
using PublicationHandle = uint64_t;
static_assert(std::is_same_v<PublicationHandle, dds_instance_handle_t>);

struct SampleInfo {
  // False for a state-change notice (disposed / no writers): then only the key fields of the
  // sample are set, and the swarm's types have none (idl/TOPICS.md, "Keys").
  bool valid_data = false;
  // True the first time this reader returns the sample (Read() can return it again).
  bool first_read = true;
  InstanceState instance_state = InstanceState::kAlive;
  int64_t source_timestamp_ns = 0;            // the writer's clock at write()
  dds_instance_handle_t instance_handle = 0;  // the key, within this reader
  PublicationHandle publication_handle = 0;   // the writer that wrote it
};

template <TopicType T>
class Reader;

// Move-only. The destructor frees the strings and sequences Cyclone allocated in data(); keep
// the Sample alive while you use pointers into it (std::string(s.data().phase) copies out).
template <TopicType T>
class Sample {
 public:
  Sample() noexcept : data_{} {}
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  Sample(Sample&& other) noexcept : data_(other.data_), info_(other.info_) { other.data_ = T{}; }
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      detail::FreeContents(&data_, TopicTraits<T>::Descriptor());
      data_ = other.data_;
      info_ = other.info_;
      other.data_ = T{};
    }
    return *this;
  }
  ~Sample() { detail::FreeContents(&data_, TopicTraits<T>::Descriptor()); }

  const T& data() const noexcept { return data_; }
  const SampleInfo& info() const noexcept { return info_; }
  bool valid() const noexcept { return info_.valid_data; }

 private:
  friend class Reader<T>;
  T data_;
  SampleInfo info_;
};

}  // namespace swima::dds
