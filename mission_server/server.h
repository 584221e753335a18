// `swarm server`: the mission server. It sees the pond only through DDS (tracker poses,
// telemetry, samples, the clock), guides every agent by heading commands, acknowledges each
// lockstep step, and writes what it received.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mission/mission.h"
#include "missionlog/mission_log.h"

namespace swima::server {

struct ServerOptions {
  uint32_t domain_id = 0;
  bool lockstep = true;
  double realtime_factor = 1.0;  // real time: the pace asked of the pond (`--realtime X`)
  std::string out_dir;
  bool quiet = false;
  double idle_timeout_s = 120;  // give up when no clock arrives this long
  std::string serve;            // [ADDR:]PORT for the web UI; empty: none
  std::string url_file;         // written with the UI's URL once it listens
  // [ADDR:]PORT of the Foxglove WebSocket server; empty: with `serve`, the UI's address and the
  // next port (any free one if the UI's is 0), else none; "off": none
  std::string foxglove;
  std::string foxglove_url_file;  // written with its ws:// URL once it listens
  // with a recording (the mission's outputs.record): its MCAP Metadata records, by name (the
  // cli's "swarm_mission": the mission, for `swarm replay`; cli/mission_metadata.h)
  std::map<std::string, std::map<std::string, std::string>> record_metadata;
  std::string security_dir;  // non-empty: DDS Security with these files (dds/security.h)
  unsigned threads = 0;      // for the plan and the map (neither depends on it); 0: per core
  // OUT/mission.log (mission_log.h): written whenever out_dir is set, starting with this
  // header; with `resume`, read first: the logged steps are replayed, then the server goes live
  bool resume = false;
  nlohmann::json log_header = nlohmann::json::object();
  double log_sync_every_s = 0.5;  // fdatasync at most this often; 0: every step; < 0: no log
};

struct ServerSummary {
  uint64_t steps = 0;
  double sim_time_s = 0;
  uint64_t samples_received = 0;
};

// Runs until the pond's end-of-run clock sample, `stop` becoming true, or the idle timeout.
ServerSummary RunServer(const mission::Mission& mission, const ServerOptions& options,
                        const std::atomic<bool>& stop);

// The final frame of a recorded run, as its final.png shows it, from the inputs the run
// recorded: each step's tracker poses, telemetry and samples through the same Take* and
// Decide code as the live server (as --resume replays the mission log), then the same
// RenderScene at `end_time_s` (the pond's end-of-run clock). `options` gives the domain (the
// server's DDS entities are made, never read or written), threads and quiet; no output
// directory, log or recording. Throws std::runtime_error if the mission does not render.
void WriteRecordedFinalPng(const mission::Mission& mission, const ServerOptions& options,
                           const std::vector<missionlog::LoggedStep>& steps, double end_time_s,
                           const std::string& png_path);

}  // namespace swima::server
