#include "dds/detail/untyped.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "dds/error.h"
#include "dds/raw_reader.h"
#include "dds/sample.h"
#include "dds/type_hash.h"
#include "dds/writer.h"

namespace swima::dds {
namespace detail {

dds_entity_t CreateTopic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                         const char* topic_name, const Qos& qos) {
  return Check(dds_create_topic(participant, descriptor, topic_name, qos.get(), nullptr),
               "dds_create_topic");
}

namespace {

// `qos` with the topic type's "typehash=RIHS01_...;" after what USER_DATA already holds, as
// rmw_cyclonedds writes it for each of its readers and writers.
Qos WithTypeHash(dds_entity_t topic, const Qos& qos) {
  char type_name[256];
  Check(dds_get_type_name(topic, type_name, sizeof type_name), "dds_get_type_name");
  const std::string hash = TypeHashUserData(type_name);
  if (hash.empty()) return qos;
  Qos with = qos;
  with.UserData(qos.UserDataText() + hash);
  return with;
}

}  // namespace

dds_entity_t CreateWriter(dds_entity_t participant, dds_entity_t topic, const Qos& qos) {
  return Check(dds_create_writer(participant, topic, WithTypeHash(topic, qos).get(), nullptr),
               "dds_create_writer");
}

dds_entity_t CreateReader(dds_entity_t participant, dds_entity_t topic, const Qos& qos) {
  return Check(dds_create_reader(participant, topic, WithTypeHash(topic, qos).get(), nullptr),
               "dds_create_reader");
}

void Write(dds_entity_t writer, const void* sample) {
  Check(dds_write(writer, sample), "dds_write");
}

void Flush(dds_entity_t writer) {
  dds_write_flush(writer);
}

namespace {

InstanceState ToInstanceState(dds_instance_state_t state) {
  switch (state) {
    case DDS_IST_NOT_ALIVE_DISPOSED:
      return InstanceState::kDisposed;
    case DDS_IST_NOT_ALIVE_NO_WRITERS:
      return InstanceState::kNoWriters;
    case DDS_IST_ALIVE:
      break;
  }
  return InstanceState::kAlive;
}

SampleInfo ToSampleInfo(const dds_sample_info_t& in) {
  SampleInfo out;
  out.valid_data = in.valid_data;
  out.first_read = in.sample_state == DDS_SST_NOT_READ;
  out.instance_state = ToInstanceState(in.instance_state);
  out.source_timestamp_ns = in.source_timestamp;
  out.instance_handle = in.instance_handle;
  out.publication_handle = in.publication_handle;
  return out;
}

}  // namespace

std::size_t TakeInto(dds_entity_t reader, bool take, void** buffers, SampleInfo* infos,
                     std::size_t count) {
  if (count == 0) return 0;
  std::vector<dds_sample_info_t> raw(count);
  const int32_t n =
      take ? Check(dds_take(reader, buffers, raw.data(), count, static_cast<uint32_t>(count)),
                   "dds_take")
           : Check(dds_read(reader, buffers, raw.data(), count, static_cast<uint32_t>(count)),
                   "dds_read");
  for (int32_t i = 0; i < n; ++i) infos[i] = ToSampleInfo(raw[static_cast<std::size_t>(i)]);
  return static_cast<std::size_t>(n);
}

// dds_takecdr hands out references to Cyclone's serialized samples (ddsi_serdata); the bytes
// of each, from its CDR encapsulation header on, are copied out and the reference dropped.
std::size_t TakeCdr(dds_entity_t reader, std::size_t max_samples, std::vector<RawSample>& out) {
  if (max_samples == 0) return 0;
  std::vector<ddsi_serdata*> data(max_samples, nullptr);
  std::vector<dds_sample_info_t> raw(max_samples);
  const int32_t n = Check(dds_takecdr(reader, data.data(), static_cast<uint32_t>(max_samples),
                                      raw.data(), DDS_ANY_STATE),
                          "dds_takecdr");
  for (int32_t i = 0; i < n; ++i) {
    ddsi_serdata* d = data[static_cast<std::size_t>(i)];
    const dds_sample_info_t& info = raw[static_cast<std::size_t>(i)];
    if (info.valid_data && d != nullptr) {
      RawSample& s = out.emplace_back();
      s.cdr.resize(ddsi_serdata_size(d));
      ddsi_serdata_to_ser(d, 0, s.cdr.size(), s.cdr.data());
      s.info = ToSampleInfo(info);
    }
    if (d != nullptr) ddsi_serdata_unref(d);
  }
  return static_cast<std::size_t>(n);
}

void FreeContents(void* sample, const dds_topic_descriptor_t* descriptor) noexcept {
  // Fixed-size types hold no pointers: nothing to free.
  if ((descriptor->m_flagset & DDS_TOPIC_FIXED_SIZE) != 0) return;
  dds_sample_free(sample, descriptor, DDS_FREE_CONTENTS);
}

uint32_t MatchedSubscriptions(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  Check(dds_get_publication_matched_status(writer, &status), "dds_get_publication_matched_status");
  return status.current_count;
}

bool MatchedSubscriptionNamed(dds_entity_t writer, const char* name) {
  std::vector<dds_instance_handle_t> handles(16);
  dds_return_t n = dds_get_matched_subscriptions(writer, handles.data(), handles.size());
  if (n > static_cast<dds_return_t>(handles.size())) {  // more readers than room: ask again
    handles.resize(static_cast<size_t>(n));
    n = dds_get_matched_subscriptions(writer, handles.data(), handles.size());
  }
  Check(n, "dds_get_matched_subscriptions");
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(handles.size()); ++i) {
    dds_builtintopic_endpoint_t* ep =
        dds_get_matched_subscription_data(writer, handles[static_cast<size_t>(i)]);
    if (!ep) continue;  // unmatched meanwhile
    char* entity = nullptr;
    const bool same = ep->qos && dds_qget_entity_name(ep->qos, &entity) && entity &&
                      std::strcmp(entity, name) == 0;
    dds_free(entity);
    dds_builtintopic_free_endpoint(ep);
    if (same) return true;
  }
  return false;
}

uint32_t MatchedPublications(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  Check(dds_get_subscription_matched_status(reader, &status),
        "dds_get_subscription_matched_status");
  return status.current_count;
}

bool WaitForCount(uint32_t (*count_fn)(dds_entity_t), dds_entity_t entity, uint32_t count,
                  std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (count_fn(entity) < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

bool WaitForData(dds_entity_t reader, std::chrono::milliseconds timeout) {
  Entity waitset(Check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "dds_create_waitset"));
  Entity condition(
      Check(dds_create_readcondition(
                reader, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE),
            "dds_create_readcondition"));
  Check(dds_waitset_attach(waitset.handle(), condition.handle(), 0), "dds_waitset_attach");
  const int32_t triggered =
      Check(dds_waitset_wait(waitset.handle(), nullptr, 0, DDS_MSECS(timeout.count())),
            "dds_waitset_wait");
  return triggered > 0;
}

}  // namespace detail

void SetWriteBatching(bool enabled) noexcept {
  dds_write_set_batch(enabled);
}

}  // namespace swima::dds
