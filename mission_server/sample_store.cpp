#include "sample_store.h"

namespace swima::server {

SampleStore::Entry* SampleStore::Slot(uint32_t agent_id, uint32_t seq) {
  Agent& a = agents_[agent_id];
  if (seq < a.dense.size()) return &a.dense[seq];
  const auto sparse = a.sparse.find(seq);
  return sparse == a.sparse.end() ? nullptr : &sparse->second;
}

const SampleStore::Entry* SampleStore::Find(uint32_t agent_id, uint32_t seq) const {
  if (agent_id >= agents_.size()) return nullptr;
  const Entry* e = const_cast<SampleStore*>(this)->Slot(agent_id, seq);
  return e && e->present() ? e : nullptr;
}

InputVerdict SampleStore::Add(const dds::PollutionSample& s) {
  if (s.agent_id >= agents_.size() || !std::isfinite(s.reading) || !std::isfinite(s.time_s))
    return InputVerdict::kRejected;
  if (Entry* kept = Slot(s.agent_id, s.seq); kept && kept->present()) {
    ++duplicates_;
    if (kept->reading != s.reading || kept->time_s != s.time_s) ++mismatches_;
    return InputVerdict::kDuplicate;
  }
  Agent& a = agents_[s.agent_id];
  Entry fresh;
  fresh.time_s = s.time_s;
  fresh.reading = s.reading;
  if (s.seq < a.dense.size()) {
    a.dense[s.seq] = fresh;
  } else if (s.seq - a.dense.size() < kMaxDenseGap) {
    a.dense.resize(size_t{s.seq} + 1);
    a.dense[s.seq] = fresh;
    // the sparse seqs the dense range now covers move into it
    while (!a.sparse.empty() && a.sparse.begin()->first < a.dense.size()) {
      a.dense[a.sparse.begin()->first] = a.sparse.begin()->second;
      a.sparse.erase(a.sparse.begin());
    }
  } else {
    a.sparse.emplace(s.seq, fresh);
  }
  ++size_;
  return InputVerdict::kApplied;
}

bool SampleStore::SetPosition(uint32_t agent_id, uint32_t seq, double x_m, double y_m) {
  if (agent_id >= agents_.size()) return false;
  Entry* e = Slot(agent_id, seq);
  if (!e || !e->present()) return false;
  e->x_m = x_m;
  e->y_m = y_m;
  return true;
}

}  // namespace swima::server
