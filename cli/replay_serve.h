// `swarm replay FILE.mcap --serve [ADDR:]PORT`: the web UI (web_ui_static/, the page of
// `swarm run --serve`, through the same UiServer) for a recorded run. Frames come from the
// recorded poses and telemetry (replay_view.h); GET /api/limits names the recording's span, so
// the page shows a time slider whose seeks (POST /api/control {"command": "seek", "value": S})
// move the frame and the simulated time; pause / resume play it at the real-time factor, which
// the page's speed control changes. Nothing is published on DDS.
#pragma once

#include <string>

#include "mcap/reader.h"
#include "mission/mission.h"

namespace swima::cli {

struct ReplayServeOptions {
  std::string serve;     // [ADDR:]PORT (web::ParseServeAddress)
  std::string url_file;  // written with the page's URL once it listens; empty: none
  double realtime = 1;   // simulated seconds per wall second while playing (> 0)
  double from_s = 0;     // where it starts, playing (clamped into the recording's span)
  bool quiet = false;
};

// Serves until SIGINT or SIGTERM. Throws std::invalid_argument for a bad address or factor,
// or a recording with nothing to show; std::runtime_error when it cannot listen.
void ServeReplay(const mission::Mission& m, const mcap::Reader& reader, const std::string& file,
                 const ReplayServeOptions& options);

}  // namespace swima::cli
