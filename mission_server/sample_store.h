// The pollution samples the server has taken, each kept once per (agent_id, seq), with where
// the agent was when it took it (SampleLocator fills that in). The store holds a whole
// mission's samples, so it is compact: per agent a dense array indexed by seq (32 B a sample;
// the pond numbers each agent's samples 1, 2, 3, ...) and, for a seq far beyond the dense
// range or one that would leave it less than half full (only hostile or corrupt input), a
// sparse map: the dense range never holds more than twice its samples plus kMaxDenseGap.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <vector>

#include "dds/topic_traits.h"

namespace swima::server {

enum class InputVerdict : uint8_t {
  kApplied,    // taken into the view
  kStale,      // valid but older than what the view has: counted, the view kept
  kDuplicate,  // the same sample again (a resumed server asked the pond to re-publish)
  kRejected,   // unknown agent or non-finite values
};

class SampleStore {
 public:
  struct Entry {
    double time_s = std::numeric_limits<double>::quiet_NaN();  // NaN: no sample with this seq
    double reading = 0;
    double x_m = std::numeric_limits<double>::quiet_NaN();  // NaN: not located (yet)
    double y_m = std::numeric_limits<double>::quiet_NaN();
    bool present() const { return !std::isnan(time_s); }
    bool located() const { return !std::isnan(x_m); }
  };
  // a seq less than this far past an agent's dense range extends it; a farther one goes sparse
  static constexpr uint32_t kMaxDenseGap = 64;

  explicit SampleStore(size_t agents) : agents_(agents) {}

  // kApplied: new; kDuplicate: this (agent_id, seq) is already here (a reading that differs
  // from the kept one is also counted in mismatches()); kRejected: unknown agent or non-finite.
  InputVerdict Add(const dds::PollutionSample& s);
  // Where the agent was for a kept sample; false if there is no such sample.
  bool SetPosition(uint32_t agent_id, uint32_t seq, double x_m, double y_m);
  const Entry* Find(uint32_t agent_id, uint32_t seq) const;

  // Every kept sample in (agent_id, seq) order: f(agent_id, seq, const Entry&).
  template <class F>
  void ForEach(F&& f) const {
    for (size_t a = 0; a < agents_.size(); ++a) {
      const Agent& ag = agents_[a];
      for (size_t seq = 0; seq < ag.dense.size(); ++seq) {
        if (ag.dense[seq].present())
          f(static_cast<uint32_t>(a), static_cast<uint32_t>(seq), ag.dense[seq]);
      }
      for (const auto& [seq, e] : ag.sparse) f(static_cast<uint32_t>(a), seq, e);
    }
  }

  size_t size() const { return size_; }
  size_t dense_slots() const;  // slots the dense arrays hold, samples or not (memory check)
  uint64_t duplicates() const { return duplicates_; }
  uint64_t mismatches() const { return mismatches_; }

  // The server's checkpoint (server_checkpoint.cpp): every field a step changes, both ways.
  template <class Ar>
  void Io(Ar& ar);

 private:
  struct Agent {
    std::deque<Entry> dense;           // seq -> entry for seq < dense.size()
    std::map<uint32_t, Entry> sparse;  // seqs the dense range did not take when they came
    size_t in_dense = 0;               // present entries in `dense`
  };
  Entry* Slot(uint32_t agent_id, uint32_t seq);

  std::vector<Agent> agents_;
  size_t size_ = 0;
  uint64_t duplicates_ = 0, mismatches_ = 0;
};

}  // namespace swima::server
