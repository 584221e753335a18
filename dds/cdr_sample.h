// A sample from its serialized bytes (the 4-byte CDR encapsulation header, then XCDR1 data, as
// RawReader takes them and an MCAP recording holds them), checked by Cyclone's own
// dds_stream_normalize_data against the type's descriptor and read with dds_stream_read.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "dds/topic_traits.h"

namespace swima::dds {

namespace detail {
// Throws std::invalid_argument naming what is wrong if `cdr` is not a well-formed XCDR1 sample
// of `descriptor`'s type.
void CheckCdr(const dds_topic_descriptor_t* descriptor, std::span<const uint8_t> cdr);
// CheckCdr, then the fields into `sample` (zeroed by the caller; strings and sequences are
// allocated with dds_alloc, for dds_sample_free).
void ReadCdr(const dds_topic_descriptor_t* descriptor, std::span<const uint8_t> cdr, void* sample);
}  // namespace detail

// The sample `cdr` holds, for the types without strings or sequences (a plain value); throws
// std::invalid_argument if the bytes are not one, or std::logic_error for a type with pointers.
template <TopicType T>
T FromCdr(std::span<const uint8_t> cdr) {
  const dds_topic_descriptor_t* d = TopicTraits<T>::Descriptor();
  if ((d->m_flagset & DDS_TOPIC_FIXED_SIZE) == 0)
    throw std::logic_error(std::string("FromCdr: ") + d->m_typename + " holds pointers");
  T sample{};
  detail::ReadCdr(d, cdr, &sample);
  return sample;
}

}  // namespace swima::dds
