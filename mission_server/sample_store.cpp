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
  const size_t want = size_t{s.seq} + 1;
  if (s.seq < a.dense.size()) {
    a.dense[s.seq] = fresh;
    ++a.in_dense;
  } else if (want - a.dense.size() <= kMaxDenseGap && want <= 2 * (a.in_dense + 1) + kMaxDenseGap) {
    a.dense.resize(want);
    a.dense[s.seq] = fresh;
    ++a.in_dense;
    // the sparse seqs the dense range now covers move into it
    while (!a.sparse.empty() && a.sparse.begin()->first < a.dense.size()) {
      a.dense[a.sparse.begin()->first] = a.sparse.begin()->second;
      a.sparse.erase(a.sparse.begin());
      ++a.in_dense;
    }
  } else {
    a.sparse.emplace(s.seq, fresh);
  }
  ++size_;
  return InputVerdict::kApplied;
}

size_t SampleStore::dense_slots() const {
  size_t n = 0;
  for (const Agent& a : agents_) n += a.dense.size();
  return n;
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
