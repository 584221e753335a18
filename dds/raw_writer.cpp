#include "dds/raw_writer.h"

#include <cstring>
#include <memory>

#include "dds/cdr_sample.h"
#include "dds/error.h"

namespace swima::dds::detail {
namespace {

struct SampleDeleter {
  const dds_topic_descriptor_t* descriptor;
  void operator()(void* sample) const noexcept {
    dds_sample_free(sample, descriptor, DDS_FREE_ALL);
  }
};

}  // namespace

void WriteCdr(dds_entity_t writer, const dds_topic_descriptor_t* descriptor,
              std::span<const uint8_t> cdr) {
  std::unique_ptr<void, SampleDeleter> sample(dds_alloc(descriptor->m_size),
                                              SampleDeleter{descriptor});
  std::memset(sample.get(), 0, descriptor->m_size);
  ReadCdr(descriptor, cdr, sample.get());
  Check(dds_write(writer, sample.get()), "dds_write");
}

bool WaitForAcks(dds_entity_t writer, std::chrono::milliseconds timeout) {
  const dds_return_t rc = dds_wait_for_acks(writer, DDS_MSECS(timeout.count()));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  Check(rc, "dds_wait_for_acks");
  return true;
}

}  // namespace swima::dds::detail
