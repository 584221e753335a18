// WaitSet: blocks until one of several readers has data or a guard condition fires.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/reader.h"

namespace swima::dds {

// A flag another thread raises to wake a WaitSet (e.g. for shutdown).
class GuardCondition : public Entity {
 public:
  explicit GuardCondition(const Participant& participant);
  void Trigger();
  void Reset();
};

// Move-only. Attach readers (through read conditions it owns) and guard conditions, each with
// a token; Wait() returns the tokens of those that fired.
class WaitSet : public Entity {
 public:
  // A waitset that may hold entities of any participant in the process.
  WaitSet();
  // A waitset for entities of one participant.
  explicit WaitSet(const Participant& participant);

  // Fires while `reader` holds samples it has not returned yet.
  template <TopicType T>
  void AttachData(const Reader<T>& reader, intptr_t token) {
    AttachDataOf(reader.handle(), token);
  }
  void Attach(const GuardCondition& guard, intptr_t token);

  // Tokens of the conditions that fired; empty when `timeout` passed first.
  std::vector<intptr_t> Wait(std::chrono::nanoseconds timeout);

 private:
  void AttachDataOf(dds_entity_t reader, intptr_t token);

  std::vector<Entity> conditions_;  // read conditions; Cyclone deletes them with their reader
  std::size_t attached_ = 0;
};

}  // namespace swima::dds
