// The untyped Cyclone calls behind the Topic/Writer/Reader templates. Internal to dds/.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>
#include <cstdint>

#include "dds/qos.h"

namespace swima::dds {

struct SampleInfo;

namespace detail {

dds_entity_t CreateTopic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                         const char* topic_name, const Qos& qos);
dds_entity_t CreateWriter(dds_entity_t participant, dds_entity_t topic, const Qos& qos);
dds_entity_t CreateReader(dds_entity_t participant, dds_entity_t topic, const Qos& qos);

void Write(dds_entity_t writer, const void* sample);
void Flush(dds_entity_t writer);

// Takes (or reads) up to `count` samples into `buffers`, which point at zeroed samples the
// caller owns; fills `infos`. Returns the number of samples.
std::size_t TakeInto(dds_entity_t reader, bool take, void** buffers, SampleInfo* infos,
                     std::size_t count);
// Frees what Cyclone allocated inside a sample (strings, sequences); not the sample itself.
void FreeContents(void* sample, const dds_topic_descriptor_t* descriptor) noexcept;

uint32_t MatchedSubscriptions(dds_entity_t writer);
// True if one of the readers matched with `writer` has the entity name `name` (Qos::EntityName).
bool MatchedSubscriptionNamed(dds_entity_t writer, const char* name);
uint32_t MatchedPublications(dds_entity_t reader);
// Polls `count_fn` every 10 ms until it returns at least `count` or `timeout` passes.
bool WaitForCount(uint32_t (*count_fn)(dds_entity_t), dds_entity_t entity, uint32_t count,
                  std::chrono::milliseconds timeout);
bool WaitForData(dds_entity_t reader, std::chrono::milliseconds timeout);

}  // namespace detail
}  // namespace swima::dds
