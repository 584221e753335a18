// The mission log at the server's start: created, or (--resume) read and replayed through the
// same TakePose / TakeTelemetry / TakeSample and Decide code as a live step, then appended to.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "mission_server.h"

namespace swima::server {
namespace {

// The checkpoint to restore: OUT/mission.ckpt if the log holds its step, else none (replay from
// step 1). Throws missionlog::LogError when the log was compacted past what it can restore.
std::optional<missionlog::Checkpoint> CheckpointToRestore(const std::string& path,
                                                          const missionlog::MissionLog& log) {
  std::optional<missionlog::Checkpoint> c;
  if (std::filesystem::exists(path)) c = missionlog::ReadCheckpoint(path);
  const uint64_t last = log.steps.empty() ? 0 : log.steps.back().step;
  if (c && c->step > last) c.reset();  // the log lost its tail (a machine crash)
  const uint64_t compacted = missionlog::CompactedThroughStep(log);
  if (compacted > (c ? c->step : 0))
    throw missionlog::LogError(path + ": mission.log is compacted through step " +
                               std::to_string(compacted) + " but " +
                               (c ? "the checkpoint is of step " + std::to_string(c->step)
                                  : std::string("there is no usable checkpoint")) +
                               ": the inputs before it are gone");
  return c;
}

}  // namespace

void MissionServer::OpenLog() {
  const ServerOptions& opt = cfg_.opt;
  if (opt.resume) {
    Resume();
  } else if (!opt.out_dir.empty() && opt.log_sync_every_s >= 0) {
    std::filesystem::create_directories(opt.out_dir);
    // an earlier run's checkpoint in this directory is not this run's (the names are ours)
    for (const std::string& stale :
         {cfg_.checkpoint_path, cfg_.checkpoint_path + ".tmp", cfg_.log_path + ".tmp"})
      std::filesystem::remove(stale);
    st_.log.emplace(
        missionlog::LogWriter::Create(cfg_.log_path, opt.log_header, {opt.log_sync_every_s}));
  }
}

// --resume: restore the checkpoint (if any), replay the logged inputs of the steps after it
// through the same code, then go live
void MissionServer::Resume() {
  const missionlog::MissionLog logged = missionlog::ReadMissionLog(cfg_.log_path);
  ResumeFigures& r = st_.resume;
  const auto restored = CheckpointToRestore(cfg_.checkpoint_path, logged);
  if (restored) RestoreCheckpoint(*restored);
  for (const auto& st : logged.steps) {
    if (restored && st.step <= restored->step) continue;
    for (const auto& p : st.poses) TakePose(p);
    for (const auto& t : st.telemetry) TakeTelemetry(t);
    for (const auto& s : st.samples) TakeSample(s);
    st_.last_end_run = Decide(st.step, st.time_s);
    for (size_t i = 0; i < cfg_.n && i < st.commands.size(); ++i)
      if (st.commands[i].heading_rad != st_.last_commands[i].heading_rad ||
          st.commands[i].enable != static_cast<uint8_t>(st_.last_commands[i].enable))
        ++r.command_mismatches;
    if (st.commands.size() != cfg_.n || st.end_run != st_.last_end_run) ++r.command_mismatches;
    while (st.time_s + 1e-9 >= st_.next_shot_s) {  // written by the run that made the log
      ++st_.screenshots;
      st_.next_shot_s += cfg_.m.outputs.screenshot_every_s;
    }
    st_.counters.commands_sent += cfg_.n;
    st_.summary.steps = st.step;
    st_.summary.sim_time_s = st.time_s;
    ++r.replayed_steps;
  }
  r.resumed_from_step = st_.summary.steps;
  r.log_dropped_bytes = logged.dropped_bytes;
  // lockstep counts restart with the pond's next clock
  st_.lockstep.poses_arrived = st_.lockstep.telemetry_arrived = 0;
  st_.log.emplace(missionlog::LogWriter::Append(cfg_.log_path, logged.valid_bytes,
                                                {std::max(0.0, cfg_.opt.log_sync_every_s)}));
  if (!cfg_.opt.quiet)
    std::fprintf(stderr,
                 "swarm server: resumed from %s: checkpoint of step %" PRIu64 ", %" PRIu64
                 " steps replayed (t=%.1f s), %zu samples, "
                 "%" PRIu64 " command mismatches, %" PRIu64 " torn bytes dropped\n",
                 cfg_.log_path.c_str(), r.checkpoint_step, r.replayed_steps, st_.summary.sim_time_s,
                 st_.samples.size(), r.command_mismatches, r.log_dropped_bytes);
}

}  // namespace swima::server
