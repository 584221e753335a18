#include "dds/cdr_sample.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace swima::dds::detail {
namespace {

// The RTPS encapsulation identifiers of XCDR1 (DDS-RTPS 2.5, 10.5 "SerializedPayloadHeader"),
// big-endian in the first two bytes; the next two are options.
constexpr uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001;
constexpr std::size_t kEncapsulationBytes = 4;
constexpr uint32_t kXcdr1 = 1;  // CDR_ENC_VERSION_1 in Cyclone's q_protocol.h

constexpr bool kHostLittleEndian = std::endian::native == std::endian::little;

// The sample's bytes after the encapsulation header, checked and in host byte order, in an
// 8-aligned buffer (normalize_data swaps in place and reads 8-byte fields as such).
struct Normalized {
  std::vector<uint64_t> buffer;
  uint32_t size = 0;
  char* data() { return reinterpret_cast<char*>(buffer.data()); }
};

Normalized Normalize(const dds_topic_descriptor_t* descriptor, std::span<const uint8_t> cdr) {
  if (cdr.size() < kEncapsulationBytes)
    throw std::invalid_argument("serialized sample of " + std::to_string(cdr.size()) +
                                " bytes is shorter than its CDR encapsulation header");
  const uint16_t encapsulation = static_cast<uint16_t>(cdr[0] << 8 | cdr[1]);
  if (encapsulation != kCdrBe && encapsulation != kCdrLe) {
    char id[8];
    std::snprintf(id, sizeof id, "%04x", encapsulation);
    throw std::invalid_argument("CDR encapsulation 0x" + std::string(id) +
                                " is not XCDR1 (CDR_BE 0x0000 or CDR_LE 0x0001)");
  }
  const std::size_t size = cdr.size() - kEncapsulationBytes;
  if (size > std::numeric_limits<uint32_t>::max() / 2)
    throw std::invalid_argument("serialized sample too large");
  const bool bswap = (encapsulation == kCdrLe) != kHostLittleEndian;
  Normalized n;
  n.buffer.resize(size / 8 + 1);  // never empty: normalize_data takes no null pointer
  n.size = static_cast<uint32_t>(size);
  if (size > 0) std::memcpy(n.data(), cdr.data() + kEncapsulationBytes, size);
  uint32_t off = 0;
  if (dds_stream_normalize_data(n.data(), &off, n.size, bswap, kXcdr1, descriptor->m_ops) ==
      nullptr)
    throw std::invalid_argument(std::string("serialized sample is not a valid ") +
                                descriptor->m_typename + " (" + std::to_string(size) +
                                " bytes of XCDR1)");
  return n;
}

}  // namespace

void CheckCdr(const dds_topic_descriptor_t* descriptor, std::span<const uint8_t> cdr) {
  (void)Normalize(descriptor, cdr);
}

void ReadCdr(const dds_topic_descriptor_t* descriptor, std::span<const uint8_t> cdr, void* sample) {
  Normalized n = Normalize(descriptor, cdr);
  dds_istream_t is;
  dds_istream_init(&is, n.size, n.data(), kXcdr1);
  dds_stream_read(&is, static_cast<char*>(sample), descriptor->m_ops);
  dds_istream_fini(&is);
}

}  // namespace swima::dds::detail
