// WriterLivelinessLog: each change of liveliness of a reader's writers, one by one.
// Cyclone's liveliness-changed status counts lapses but names only the writer that changed
// last. On a keyed topic each agent's writer was the only writer of its instance, so its lapse
// also showed as that instance going to no-writers; the swarm's topics are keyless (idl/
// TOPICS.md, "Keys"), all agents share one instance, and two agents lapsing between two takes
// would name one. A listener sees every change as Cyclone makes it, so this log names each.
#pragma once

#include <dds/dds.h>

#include <mutex>
#include <vector>

#include "dds/sample.h"

namespace swima::dds {

struct LivelinessEvent {
  PublicationHandle writer = 0;
  bool alive = false;  // true: the writer became (or is again) alive; false: its lease lapsed
};

// Installs a liveliness-changed listener on `reader` (which must outlive it) and removes it in
// the destructor. Neither copyable nor movable: Cyclone holds its address.
class WriterLivelinessLog {
 public:
  explicit WriterLivelinessLog(dds_entity_t reader);
  WriterLivelinessLog(const WriterLivelinessLog&) = delete;
  WriterLivelinessLog& operator=(const WriterLivelinessLog&) = delete;
  ~WriterLivelinessLog();

  // The changes since the previous Take(), oldest first.
  std::vector<LivelinessEvent> Take();

 private:
  static void OnChanged(dds_entity_t reader, dds_liveliness_changed_status_t status, void* self);

  dds_entity_t reader_;
  std::mutex mutex_;
  std::vector<LivelinessEvent> events_;  // guarded by mutex_
};

}  // namespace swima::dds
