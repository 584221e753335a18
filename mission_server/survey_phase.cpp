// The survey's phase for rt/swarm/mission_status (idl/TOPICS.md has the vocabulary): the
// earliest stage any agent that is still out is in.
#include "survey.h"

namespace swima::server {

const char* Survey::Phase() const {
  bool adaptive = false, homing = false;
  for (size_t i = 0; i < lost_.size(); ++i) {
    if (lost_[i] || home_[i] || plan_index_[i] < 0) continue;  // lost, parked, or never planned
    if (recalled_[i]) {
      homing = true;
    } else if (!finished_[i]) {
      return kPhaseSurveying;  // still on its planned lanes
    } else {
      adaptive = true;  // lanes done, going to unsampled water
    }
  }
  if (adaptive) return kPhaseAdaptive;
  return homing ? kPhaseHoming : kPhaseParked;
}

}  // namespace swima::server
