// The server's checkpoint (OUT/mission.ckpt, missionlog/mission_log.h): the state after a live
// step, so that a resumed server restores it and replays only the log after it. It holds what
// the replay of steps 1..K would rebuild (the agents' views, the sample store and locator, the
// survey's guidance and plan, the counters), not what a run sets up (DDS, the plan's planner,
// the UI) nor the wall clock.
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "checkpoint_io.h"
#include "mission_server.h"

namespace swima::server {
namespace checkpoint {

template <class Ar>
void Io(Ar& ar, planner::LaneSegment& l) {
  IoAll(ar, l.id, l.line, l.agent_id, l.offset_m, l.a, l.b);
}

template <class Ar>
void Io(Ar& ar, planner::AgentPlan& p) {
  IoAll(ar, p.agent_id, p.status, p.path, p.lane_ids, p.skipped_lane_ids, p.lane_count,
        p.turn_count, p.detour_count, p.path_length_m, p.lane_length_m);
}

template <class Ar>
void Io(Ar& ar, planner::Allocation& a) {
  IoAll(ar, a.sweep_angle_rad, a.along, a.across, a.total_area_m2, a.bands);
}

template <class Ar>
void Io(Ar& ar, planner::SurveyPlan& p) {
  IoAll(ar, p.allocation, p.lanes, p.agents, p.status);
}

template <class Ar>
void Io(Ar& ar, AgentDisplay& d) {
  IoAll(ar, d.seen, d.x_m, d.y_m, d.psi_rad, d.soc, d.firmware_state, d.trail);
}

}  // namespace checkpoint

template <class Ar>
void Survey::Io(Ar& ar) {
  checkpoint::IoAll(ar, replans_, guidance_, plan_index_, lost_, recalled_, finished_, home_,
                    recall_retry_s_, all_home_since_s_, energy_recalls_, recall_paths_,
                    adaptive_paths_, adaptive_done_, unreachable_, adaptive_legs_, done_lanes_,
                    current_lane_, planning_wall_ms_, covered_, covered_cells_, energy_, swimming_,
                    home_length_m_, home_check_s_);
  // the plan only once re-planned: the constructor makes the first one again, the same (the
  // planner is deterministic, which the replay of a log relies on too), and it is the bulk of
  // the state (dense paths: 150 MB for 150 agents on scale_pond)
  if (replans_ > 0) checkpoint::Io(ar, plan_);
}

template <class Ar>
void SampleStore::Io(Ar& ar) {
  const uint64_t n = checkpoint::IoSize(ar, agents_.size());
  if (n != agents_.size()) throw std::runtime_error("server checkpoint: another agent count");
  for (Agent& a : agents_) checkpoint::IoAll(ar, a.dense, a.sparse, a.in_dense);
  checkpoint::IoAll(ar, size_, duplicates_, mismatches_);
}

template <class Ar>
void SampleLocator::Io(Ar& ar) {
  const uint64_t n = checkpoint::IoSize(ar, agents_.size());
  if (n != agents_.size()) throw std::runtime_error("server checkpoint: another agent count");
  for (Agent& a : agents_) checkpoint::IoAll(ar, a.track, a.pruned, a.waiting);
  checkpoint::IoAll(ar, unlocatable_);
}

namespace {

// ServerState's fields that the replay of a step changes (server_resume.cpp), in one list.
template <class Ar>
void IoState(Ar& ar, ServerState& st, Survey& survey) {
  checkpoint::IoAll(ar, st.agents, st.display, st.summary, st.last_commands, st.last_end_run,
                    st.counters, st.next_shot_s, st.screenshots);
  st.samples.Io(ar);
  st.locator.Io(ar);
  survey.Io(ar);
}

}  // namespace

// After a live step: the state to mission.ckpt, then the log compacted through the step. A
// failure is reported and the run goes on with the log as it is (it still resumes, from
// further back).
void MissionServer::Checkpoint(uint64_t step, double t_s) {
  if (!st_.log || cfg_.m.outputs.log_checkpoint_every_s <= 0 || t_s + 1e-9 < st_.next_checkpoint_s)
    return;
  const double every_s = cfg_.m.outputs.log_checkpoint_every_s;
  st_.next_checkpoint_s = (std::floor((t_s + 1e-9) / every_s) + 1) * every_s;
  try {
    checkpoint::Writer w;
    IoState(w, st_, survey_);
    missionlog::WriteCheckpoint(cfg_.checkpoint_path, {step, t_s, std::move(w.bytes())});
    st_.log->Compact(step);
    ++st_.checkpoints;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm server: checkpoint at step %" PRIu64 " failed: %s\n", step,
                 e.what());
  }
}

void MissionServer::RestoreCheckpoint(const missionlog::Checkpoint& c) {
  checkpoint::Reader r(c.state.data(), c.state.size());
  IoState(r, st_, survey_);
  if (!r.done()) throw std::runtime_error(cfg_.checkpoint_path + ": bytes left after the state");
  st_.resume.checkpoint_step = c.step;
}

}  // namespace swima::server
