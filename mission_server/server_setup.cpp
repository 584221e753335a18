// Building a MissionServer: its configuration, DDS entities, renderer and web UI, first state.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <thread>
#include <variant>

#include "mission_server.h"

namespace swima::server {
namespace {

// How far behind an agent's newest pose a sample may have been taken and still be located:
// dds_delay and the tracker's latency (at most 60 s each, docs/mission_file.md) plus a margin,
// plus every dds_loss and server_crash of the mission (an agent keeps its samples on board
// meanwhile and sends them late; a real-time pond keeps going while the server restarts).
double TrackWindowS(const mission::Mission& m) {
  double window_s = 150.0;
  for (const mission::Fault& f : m.faults) {
    double s = std::numeric_limits<double>::infinity();
    if (const auto* loss = std::get_if<mission::DdsLoss>(&f.effect)) s = loss->duration_s;
    if (const auto* crash = std::get_if<mission::ServerCrash>(&f.effect))
      s = crash->restart_after_s;
    if (std::isfinite(s)) window_s += s + 60.0;
  }
  return window_s;
}

constexpr const char* kRosNodeName =
    "swima_mission_server";  // `ros2 node list`: /swima_mission_server

// under DDS Security each agent publishes in its own partition: read them all
dds::Qos AgentsQos(const ServerConfig& cfg, dds::Qos q) {
  return cfg.opt.security_dir.empty() ? q : q.Partition(dds::kAllAgentsPartition);
}

dds::Participant MakeParticipant(const ServerConfig& cfg) {
  dds::UseProjectConfigUnlessSet();
  const bool secure = !cfg.opt.security_dir.empty();
  return dds::Participant(cfg.opt.domain_id, "swima-mission-server",
                          secure ? std::optional(dds::SecurityFilesFor(cfg.opt.security_dir,
                                                                       dds::SecurityRole::kServer))
                                 : std::nullopt);
}

// The recorder lives in the server's process (recorder/recorder.h): every topic it records
// already reaches this process, so recording sends nothing more over the network. It is made
// for an MCAP file, for the Foxglove server's clients, or both.
std::unique_ptr<recorder::Recorder> MakeRecorder(const ServerConfig& cfg) {
  std::filesystem::path path = cfg.m.outputs.record;
  if (!path.empty() && cfg.opt.resume) {  // a restarted server would overwrite the first part
    std::fprintf(stderr, "swarm server: resumed: not recording to %s again\n", path.c_str());
    path.clear();
  }
  const bool live = FoxgloveServerOptions(cfg.opt).has_value();
  if (path.empty() && !live) return nullptr;
  if (path.is_relative() && !path.empty()) path = std::filesystem::path(cfg.opt.out_dir) / path;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  recorder::RecorderOptions options{path, false, cfg.opt.record_metadata, std::nullopt};
  if (cfg.opt.security_dir.empty())
    return std::make_unique<recorder::Recorder>(cfg.opt.domain_id, options);
  // under DDS Security, with the server's identity: its grant lets it read what it writes
  // (scripts/make_security.sh); credentials made before that refuse the recorder's readers
  options.security = dds::SecurityFilesFor(cfg.opt.security_dir, dds::SecurityRole::kServer);
  try {
    return std::make_unique<recorder::Recorder>(cfg.opt.domain_id, options);
  } catch (const dds::Error& e) {
    if (e.code() != DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) throw;
    throw std::runtime_error(
        "--record / --foxglove under --secure: the server's permissions in " +
        cfg.opt.security_dir +
        " do not let it read its own topics (made before recording worked under security); "
        "run scripts/make_security.sh " +
        cfg.opt.security_dir + " --force, or --foxglove off");
  }
}

// the Foxglove WebSocket server, fed by the recorder's readers (foxglove_bridge.h)
std::unique_ptr<FoxgloveBridge> StartFoxglove(const ServerOptions& opt,
                                              recorder::Recorder* recorder) {
  const auto options = FoxgloveServerOptions(opt);
  if (!options) return nullptr;
  std::unique_ptr<FoxgloveBridge> bridge;
  try {
    bridge = std::make_unique<FoxgloveBridge>(recorder->Topics(), *options);
  } catch (const std::runtime_error& e) {
    if (!opt.foxglove.empty()) throw;  // asked for: its address must work
    // the default next to --serve: a busy port must not cost the user the run
    std::fprintf(stderr, "swarm server: %s; no Foxglove server (--foxglove ADDR to choose)\n",
                 e.what());
    return nullptr;
  }
  recorder->AddSink(bridge.get());
  if (!opt.quiet) std::fprintf(stderr, "swarm server: Foxglove at %s\n", bridge->Url().c_str());
  if (!opt.foxglove_url_file.empty()) {
    std::ofstream(opt.foxglove_url_file + ".tmp") << bridge->Url() << '\n';
    std::filesystem::rename(opt.foxglove_url_file + ".tmp", opt.foxglove_url_file);
  }
  return bridge;
}

std::unique_ptr<render::Renderer> MakeRenderer(const ServerConfig& cfg) {
  if (!cfg.m.outputs.render) return nullptr;
  render::RenderOptions ro = render::MakeDefaultRenderOptions();
  ro.width_px = cfg.m.outputs.frame_width;
  ro.height_px = cfg.m.outputs.frame_height;
  auto renderer = std::make_unique<render::Renderer>(ro);
  if (!cfg.opt.out_dir.empty())
    std::filesystem::create_directories(cfg.opt.out_dir + "/screenshots");
  return renderer;
}

// the web UI: state and frames out, pause / resume / speed / kill back to the pond
std::unique_ptr<web::UiServer> StartUi(const ServerOptions& opt) {
  if (opt.serve.empty()) return nullptr;
  auto ui = std::make_unique<web::UiServer>(web::MakeUiServerOptions(opt.serve));
  ui->Start();
  if (!opt.quiet) std::fprintf(stderr, "swarm server: web UI at %s\n", ui->Url().c_str());
  if (!opt.url_file.empty()) {
    std::ofstream(opt.url_file + ".tmp") << ui->Url() << '\n';
    std::filesystem::rename(opt.url_file + ".tmp", opt.url_file);
  }
  return ui;
}

// a progress line while planning takes long (each second), so a slow plan is not a silent stall
void PrintPlanProgress(const ServerConfig& cfg, const planner::PlanProgress& p) {
  if (cfg.opt.quiet) return;
  std::fprintf(stderr,
               "server planning: %zu of %zu agents, %zu of %zu lanes, %.0f s (limit %g s)\n",
               p.agents_done, p.agents_total, p.lanes_done, p.lanes_total, p.elapsed_s,
               cfg.m.survey.plan_time_limit_s);
}

}  // namespace

ServerConfig MakeServerConfig(const mission::Mission& m, const ServerOptions& opt) {
  ServerConfig cfg{m,
                   opt,
                   mission::StartPoses(m),
                   0,
                   TrackWindowS(m),
                   missionlog::LogPath(opt.out_dir),
                   missionlog::CheckpointPath(opt.out_dir)};
  cfg.n = cfg.poses.size();
  cfg.threads = opt.threads != 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  return cfg;
}

ServerDds::ServerDds(const ServerConfig& cfg)
    : participant(MakeParticipant(cfg)),
      clock_reader(participant),
      // keyless topics: every agent's samples share one history, sized by the agent count
      tracker_reader(participant, dds::qos::TrackerPose(cfg.n)),
      telemetry_reader(participant, AgentsQos(cfg, dds::qos::Telemetry(cfg.n))),
      telemetry_liveliness(telemetry_reader.handle()),
      sample_reader(participant, AgentsQos(cfg, dds::qos::PollutionSample().EntityName(
                                                    dds::qos::kServerSampleReaderName))),
      command_writer(participant, dds::qos::HeadingCommand(cfg.n)),
      ack_writer(participant),
      status_writer(participant),
      control_writer(participant),
      recorder(MakeRecorder(cfg)) {}

ServerViews::ServerViews(const ServerConfig& cfg, const dds::Participant& participant,
                         recorder::Recorder* recorder)
    : renderer(MakeRenderer(cfg)),
      frame_writer(participant),
      ui(StartUi(cfg.opt)),
      foxglove(StartFoxglove(cfg.opt, recorder)) {
  ros_node = dds::MakeRosNodeIfAllowed(participant, kRosNodeName);
}

ServerState::ServerState(const ServerConfig& cfg)
    : agents(cfg.n),
      display(cfg.n),
      samples(cfg.n),
      locator(cfg.n, cfg.m.pollution.sensor.response_time_s, cfg.track_window_s),
      next_checkpoint_s(cfg.m.outputs.log_checkpoint_every_s),
      next_shot_s(cfg.m.outputs.screenshot_every_s > 0 ? cfg.m.outputs.screenshot_every_s : 1e300),
      realtime_factor(cfg.opt.realtime_factor),
      resync(cfg.opt.resume && cfg.opt.lockstep),
      announce_ready(cfg.opt.lockstep && !cfg.opt.resume),
      last_state_wall(SteadyClock::now() - std::chrono::seconds(10)),
      last_progress(SteadyClock::now()),
      last_frame_wall(SteadyClock::now() - std::chrono::seconds(10)),
      last_request(SteadyClock::now() - std::chrono::seconds(10)),
      last_ready(SteadyClock::now() - std::chrono::seconds(10)),
      last_clock(SteadyClock::now()) {}

MissionServer::MissionServer(const mission::Mission& m, const ServerOptions& opt)
    : cfg_(MakeServerConfig(m, opt)),
      dds_(cfg_),
      survey_(
          m, cfg_.poses, [this](const planner::PlanProgress& p) { PrintPlanProgress(cfg_, p); },
          cfg_.threads),
      views_(cfg_, dds_.participant, dds_.recorder.get()),
      st_(cfg_) {
  OpenLog();
}

}  // namespace swima::server
