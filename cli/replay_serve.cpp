#include "replay_serve.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "mission/clock_limits.h"
#include "replay_view.h"
#include "stop_signal.h"
#include "swima/web/ui_server.h"

namespace swima::cli {
namespace {

using Clock = std::chrono::steady_clock;

// While playing, a frame at most this often (the live server's UI frames: 200 ms)
constexpr auto kFramePeriod = std::chrono::milliseconds(100);
// Commands are looked at this often
constexpr auto kPollPeriod = std::chrono::milliseconds(20);

struct Playhead {
  double t_s = 0;
  bool playing = true;
  double factor = 1;
};

// The page's commands (web/ui_command.h: the UiServer has checked each against the span).
// True when something the page shows changed.
bool Apply(const std::vector<web::UiCommand>& commands, const web::ReplaySpan& span, Playhead& p) {
  for (const web::UiCommand& c : commands) {
    if (c.command == "pause") p.playing = false;
    if (c.command == "resume") {
      if (p.t_s >= span.end_s) p.t_s = span.start_s;  // played to the end: from the start again
      p.playing = true;
    }
    if (c.command == "speed") p.factor = c.value;
    if (c.command == "seek") p.t_s = std::clamp(c.value, span.start_s, span.end_s);
  }
  return !commands.empty();
}

nlohmann::json StateOf(const ReplayFrame& f, const Playhead& p, const web::ReplaySpan& span,
                       const std::string& file, size_t agents_total) {
  return {{"sim_time_s", f.time_s},
          {"paused", !p.playing},
          {"realtime_factor", p.factor},
          {"measured_realtime_factor", nullptr},
          {"mode", "replay"},
          {"phase", "replay"},
          {"agents_alive", f.agents_alive},
          {"agents_total", agents_total},
          {"agents", f.agents},
          {"replay",
           {{"file", file}, {"start_s", span.start_s}, {"end_s", span.end_s}, {"step", f.step}}}};
}

void WriteUrlFile(const std::string& path, const std::string& url) {
  if (path.empty()) return;
  std::ofstream(path + ".tmp") << url << '\n';
  std::filesystem::rename(path + ".tmp", path);
}

}  // namespace

void ServeReplay(const mission::Mission& m, const mcap::Reader& reader, const std::string& file,
                 const ReplayServeOptions& o) {
  if (!(o.realtime >= mission::kMinRealtimeFactor && o.realtime <= mission::kMaxRealtimeFactor))
    throw std::invalid_argument("--serve plays at --realtime X with X in [" +
                                std::to_string(mission::kMinRealtimeFactor) + ", " +
                                std::to_string(mission::kMaxRealtimeFactor) + "], got " +
                                std::to_string(o.realtime));
  InstallStopHandlers();
  ReplayView view(m, reader, file);
  const web::ReplaySpan span = view.span();
  web::UiServerOptions uo = web::MakeUiServerOptions(o.serve);
  uo.replay = span;
  web::UiServer ui(uo);
  ui.Start();
  if (!o.quiet)
    std::fprintf(stderr, "swarm replay: web UI at %s (t = %.3f..%.3f s; Ctrl-C ends)\n",
                 ui.Url().c_str(), span.start_s, span.end_s);
  WriteUrlFile(o.url_file, ui.Url());

  Playhead p{std::clamp(o.from_s, span.start_s, span.end_s), true, o.realtime};
  bool changed = true;
  Clock::time_point last_tick = Clock::now(), last_frame = last_tick - kFramePeriod;
  while (!StopRequested().load()) {
    changed |= Apply(ui.TakeCommands(), span, p);
    const Clock::time_point now = Clock::now();
    if (p.playing) {
      p.t_s += std::chrono::duration<double>(now - last_tick).count() * p.factor;
      if (p.t_s >= span.end_s) p.t_s = span.end_s, p.playing = false, changed = true;
    }
    last_tick = now;
    if (changed || (p.playing && now - last_frame >= kFramePeriod)) {
      ReplayFrame f = view.At(p.t_s);
      ui.PublishState(StateOf(f, p, span, file, m.agents.count));
      ui.PublishFrame(std::move(f.jpeg), f.time_s);
      last_frame = now;
      changed = false;
    }
    std::this_thread::sleep_for(kPollPeriod);
  }
  ui.Stop();
}

}  // namespace swima::cli
