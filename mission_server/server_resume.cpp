// The mission log at the server's start: created, or (--resume) read and replayed through the
// same TakePose / TakeTelemetry / TakeSample and Decide code as a live step, then appended to.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>

#include "mission_server.h"

namespace swima::server {

void MissionServer::OpenLog() {
  const ServerOptions& opt = cfg_.opt;
  if (opt.resume) {
    Resume();
  } else if (!opt.out_dir.empty() && opt.log_sync_every_s >= 0) {
    std::filesystem::create_directories(opt.out_dir);
    st_.log.emplace(
        missionlog::LogWriter::Create(cfg_.log_path, opt.log_header, {opt.log_sync_every_s}));
  }
}

// --resume: replay the logged inputs of steps 1..L through the same code, then go live
void MissionServer::Resume() {
  const missionlog::MissionLog logged = missionlog::ReadMissionLog(cfg_.log_path);
  ResumeFigures& r = st_.resume;
  for (const auto& st : logged.steps) {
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
                 "swarm server: resumed from %s: %" PRIu64
                 " steps (t=%.1f s), %zu samples, "
                 "%" PRIu64 " command mismatches, %" PRIu64 " torn bytes dropped\n",
                 cfg_.log_path.c_str(), r.replayed_steps, st_.summary.sim_time_s,
                 st_.samples.size(), r.command_mismatches, r.log_dropped_bytes);
}

}  // namespace swima::server
