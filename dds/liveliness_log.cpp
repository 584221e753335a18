#include "dds/liveliness_log.h"

#include <utility>

#include "dds/error.h"

namespace swima::dds {

WriterLivelinessLog::WriterLivelinessLog(dds_entity_t reader) : reader_(reader) {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_liveliness_changed(listener, &WriterLivelinessLog::OnChanged);
  const dds_return_t rc = dds_set_listener(reader_, listener);
  dds_delete_listener(listener);
  Check(rc, "dds_set_listener");
}

// dds_set_listener waits for a callback in progress, so none runs once this returns.
WriterLivelinessLog::~WriterLivelinessLog() {
  (void)dds_set_listener(reader_, nullptr);
}

std::vector<LivelinessEvent> WriterLivelinessLog::Take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(events_, {});
}

// Cyclone calls this once per change, with the change counts of that one change (a listener
// resets them), and names the writer that changed.
void WriterLivelinessLog::OnChanged(dds_entity_t, dds_liveliness_changed_status_t status,
                                    void* self) {
  auto* log = static_cast<WriterLivelinessLog*>(self);
  std::lock_guard<std::mutex> lock(log->mutex_);
  if (status.not_alive_count_change > 0)
    log->events_.push_back({status.last_publication_handle, false});
  else if (status.alive_count_change > 0)
    log->events_.push_back({status.last_publication_handle, true});
}

}  // namespace swima::dds
