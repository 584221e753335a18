#include "server.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "dds/swima_dds.h"
#include "frame_builder.h"
#include "guidance.h"
#include "inputs.h"
#include "mapping_output.h"
#include "mission/placement.h"
#include "missionlog/mission_log.h"
#include "pace_meter.h"
#include "sample_locator.h"
#include "survey.h"
#include "swima/render/jpeg_codec.h"
#include "swima/render/png_codec.h"
#include "swima/render/renderer.h"
#include "swima/render/view.h"
#include "swima/web/ui_server.h"

namespace swima::server {
namespace {

using SteadyClock = std::chrono::steady_clock;

// How far behind an agent's newest pose a sample may have been taken and still be located:
// dds_delay and the tracker's latency (at most 60 s each, docs/mission_file.md) plus a margin,
// plus every dds_loss and server_crash of the mission (an agent keeps its samples on board
// meanwhile and sends them late; a real-time pond keeps going while the server restarts).
double TrackWindowS(const mission::Mission& m) {
  double window_s = 150.0;
  for (const mission::Fault& f : m.faults) {
    const char* arg = f.kind == mission::FaultKind::kDdsLoss       ? "duration_s"
                      : f.kind == mission::FaultKind::kServerCrash ? "restart_after_s"
                                                                   : nullptr;
    if (!arg) continue;
    const double s = mission::FaultArg(f, arg);
    if (std::isfinite(s)) window_s += s + 60.0;
  }
  return window_s;
}

}  // namespace

ServerSummary RunServer(const mission::Mission& m, const ServerOptions& opt,
                        const std::atomic<bool>& stop) {
  dds::UseProjectConfigUnlessSet();
  const auto poses = mission::StartPoses(m);
  const size_t n = poses.size();

  // under DDS Security each agent publishes in its own partition: read them all
  const bool secure = !opt.security_dir.empty();
  dds::Participant participant(
      opt.domain_id, "swima-mission-server",
      secure ? std::optional(dds::SecurityFilesFor(opt.security_dir, dds::SecurityRole::kServer))
             : std::nullopt);
  auto agents_qos = [secure](dds::Qos q) {
    return secure ? q.Partition(dds::kAllAgentsPartition) : q;
  };
  dds::Reader<dds::Clock> clock_reader(participant);
  dds::Reader<dds::TrackerPose> tracker_reader(participant);
  dds::Reader<dds::AgentTelemetry> telemetry_reader(participant, agents_qos(dds::qos::Telemetry()));
  dds::Reader<dds::PollutionSample> sample_reader(
      participant,
      agents_qos(dds::qos::PollutionSample().EntityName(dds::qos::kServerSampleReaderName)));
  dds::Writer<dds::HeadingCommand> command_writer(participant);
  dds::Writer<dds::StepAck> ack_writer(participant);
  dds::Writer<dds::MissionStatus> status_writer(participant);
  dds::Writer<dds::SimControl> control_writer(participant);

  std::vector<AgentView> agents(n);
  const unsigned threads =
      opt.threads != 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  // a progress line while planning takes long (each second), so a slow plan is not a silent stall
  Survey survey(
      m, poses,
      [&](const planner::PlanProgress& p) {
        if (opt.quiet) return;
        std::fprintf(stderr,
                     "server planning: %zu of %zu agents, %zu of %zu lanes, %.0f s (limit %g s)\n",
                     p.agents_done, p.agents_total, p.lanes_done, p.lanes_total, p.elapsed_s,
                     m.survey.plan_time_limit_s);
      },
      threads);
  std::vector<AgentDisplay> display(n);

  // rendering: screenshots on the simulated clock, frames for viewers on the wall clock
  std::unique_ptr<render::Renderer> renderer;
  if (m.outputs.render) {
    render::RenderOptions ro = render::MakeDefaultRenderOptions();
    ro.width_px = m.outputs.frame_width;
    ro.height_px = m.outputs.frame_height;
    renderer = std::make_unique<render::Renderer>(ro);
    if (!opt.out_dir.empty()) std::filesystem::create_directories(opt.out_dir + "/screenshots");
  }
  dds::Writer<dds::Frame> frame_writer(participant);

  // the web UI: state and frames out, pause / resume / speed / kill back to the pond
  std::unique_ptr<web::UiServer> ui;
  if (!opt.serve.empty()) {
    ui = std::make_unique<web::UiServer>(web::MakeUiServerOptions(opt.serve));
    ui->Start();
    if (!opt.quiet) std::fprintf(stderr, "swarm server: web UI at %s\n", ui->Url().c_str());
    if (!opt.url_file.empty()) {
      std::ofstream(opt.url_file + ".tmp") << ui->Url() << '\n';
      std::filesystem::rename(opt.url_file + ".tmp", opt.url_file);
    }
  }
  uint32_t control_seq = 0;
  double realtime_factor = opt.realtime_factor;  // as asked: --realtime, then the UI's speed
  PaceMeter pace;                                // as kept: the pond's clock over the wall's
  bool ui_paused = false;
  auto last_state_wall = SteadyClock::now() - std::chrono::seconds(10);
  auto last_progress = SteadyClock::now();
  auto publish_state = [&](double t) {
    nlohmann::json list = nlohmann::json::array();
    uint32_t alive = 0;
    for (size_t i = 0; i < n; ++i) {
      const AgentView& a = agents[i];
      if (a.firmware_state != AgentHealth::kOff) ++alive;
      list.push_back({{"id", i},
                      {"battery_v", a.battery_v},
                      {"soc", a.soc},
                      {"firmware_state", AgentHealthName(a.firmware_state)},
                      {"heading_error_deg", a.heading_error_rad * 57.29577951308232},
                      {"x_m", a.x},
                      {"y_m", a.y}});
    }
    ui->PublishState({{"sim_time_s", t},
                      {"paused", ui_paused},
                      {"realtime_factor", realtime_factor},
                      {"measured_realtime_factor",
                       pace.Factor() ? nlohmann::json(*pace.Factor()) : nlohmann::json()},
                      {"mode", opt.lockstep ? "lockstep" : "realtime"},
                      {"phase", "survey"},
                      {"coverage_fraction", survey.CoverageFraction()},
                      {"agents_alive", alive},
                      {"agents_total", n},
                      {"agents", list}});
  };
  auto forward_ui_commands = [&]() {
    for (const auto& c : ui->TakeCommands()) {
      dds::SimControl sc{};
      sc.seq = ++control_seq;
      std::string cmd = c.command;
      sc.command = cmd.data();
      sc.agent_id = c.agent_id;
      sc.value = c.value;
      control_writer.Write(sc);
      if (c.command == "pause") ui_paused = true;
      if (c.command == "resume") ui_paused = false;
      if (c.command == "speed") realtime_factor = c.value;
    }
  };
  double next_shot_s = m.outputs.screenshot_every_s > 0 ? m.outputs.screenshot_every_s : 1e300;
  uint32_t frame_seq = 0, screenshots = 0;
  auto last_frame_wall = SteadyClock::now() - std::chrono::seconds(10);
  auto render_scene = [&](double t) -> const render::Image& {
    std::vector<render::PlannedPath> paths;
    for (const auto& ap : survey.plan().agents) {
      render::PlannedPath pp;
      pp.agent_id = ap.agent_id;
      for (const auto& q : ap.path) pp.points.push_back({q.x_m, q.y_m});
      paths.push_back(std::move(pp));
    }
    std::vector<render::Segment> lanes;
    for (const auto& l : survey.plan().lanes)
      lanes.push_back({{l.a.x(), l.a.y()}, {l.b.x(), l.b.y()}});
    return renderer->Render(BuildScene(m, display, t, m.name, std::move(paths), std::move(lanes)));
  };
  auto publish_frame = [&](const render::Image& img, double t) {
    std::vector<uint8_t> jpeg =
        render::JpegAvailable() ? render::EncodeJpeg(img, 80) : render::EncodePng(img);
    dds::Frame f{};
    f.seq = ++frame_seq;
    f.time_s = t;
    f.width = static_cast<uint32_t>(img.width_px);
    f.height = static_cast<uint32_t>(img.height_px);
    std::string enc = render::JpegAvailable() ? "jpeg" : "png";
    f.encoding = enc.data();
    f.data = dds::BorrowOctets(jpeg);
    frame_writer.Write(f);
  };
  ServerSummary summary;  // sim_time_s: the pond's clock as the server last saw it
  SampleStore samples(n);
  // where each sample was taken: SampleLocator keeps the poses within TrackWindowS(m) of each
  // agent's newest; stamps and sample times beyond the pond's clock + kClockSlackS are bogus
  // (hostile or corrupt: one pose at 1e300 would end an agent's track) and are not located
  constexpr double kClockSlackS = 60.0;
  SampleLocator locator(n, m.pollution.sensor.response_time_s, TrackWindowS(m));
  std::vector<SampleLocator::Located> located;
  auto store_located = [&]() {
    for (const auto& l : located) samples.SetPosition(l.agent_id, l.seq, l.x_m, l.y_m);
    located.clear();
  };
  // lockstep bookkeeping: what the pond said it published so far, and what has arrived
  uint64_t poses_expected = 0, telemetry_expected = 0, poses_arrived = 0, telemetry_arrived = 0;
  uint64_t telemetry_received = 0, tracker_received = 0, rejected = 0, commands_sent = 0;
  uint64_t repeats_ignored = 0;  // inputs the pond sent again for a resumed server

  // the mission log: every input taken (repeats aside) and every step's commands
  std::optional<missionlog::LogWriter> log;
  // one input, live or replayed from the log: the same code either way
  auto take_pose = [&](const dds::TrackerPose& p) {
    const InputVerdict v = ApplyPose(p, agents);
    if (v == InputVerdict::kDuplicate) return ++repeats_ignored, false;
    if (v == InputVerdict::kRejected) {
      ++rejected;
    } else {
      ++tracker_received;
      ++poses_arrived;
      if (p.stamp_s <= summary.sim_time_s + kClockSlackS) {
        locator.AddPose(p.agent_id, p.stamp_s, p.x_m, p.y_m, located);
        store_located();
      }
    }
    return true;
  };
  auto take_telemetry = [&](const dds::AgentTelemetry& t) {
    const InputVerdict v = ApplyTelemetry(t, agents);
    if (v == InputVerdict::kDuplicate) return ++repeats_ignored, false;
    if (v == InputVerdict::kRejected) {
      ++rejected;
    } else {
      ++telemetry_received;
      ++telemetry_arrived;
    }
    return true;
  };
  uint64_t samples_from_the_future = 0;  // kept for samples.csv, not located
  auto take_sample = [&](const dds::PollutionSample& s) {
    const InputVerdict v = samples.Add(s);
    if (v == InputVerdict::kRejected) ++rejected;
    if (v == InputVerdict::kApplied && s.time_s <= summary.sim_time_s + kClockSlackS) {
      locator.AddSample(s.agent_id, s.seq, s.time_s, located);
      store_located();
    } else if (v == InputVerdict::kApplied) {
      ++samples_from_the_future;
    }
    return v == InputVerdict::kApplied;  // rejected ones change nothing but the counter: kept out
  };
  uint64_t liveliness_lost = 0;  // agents whose telemetry lease lapsed (real time)
  std::map<dds::PublicationHandle, uint32_t> writer_agent;  // telemetry writer -> agent
  auto drain = [&]() {
    if (!opt.lockstep) {  // a telemetry writer missed its lease: its agent is lost
      const dds::LivelinessChange st = telemetry_reader.TakeLivelinessChanged();
      if (st.not_alive_count_change > 0) {
        liveliness_lost += static_cast<uint64_t>(st.not_alive_count_change);
        const auto it = writer_agent.find(st.last_publication);
        if (it != writer_agent.end()) agents[it->second].liveliness_lost = true;
      }
    }
    for (const auto& s : tracker_reader.Take()) {
      if (!s.valid()) continue;
      if (take_pose(s.data()) && log) log->AddPose(s.data());
    }
    for (const auto& s : telemetry_reader.Take()) {
      if (!s.valid()) {
        // the agent's writer lost its liveliness (lease lapsed) or left: real time only
        if (!opt.lockstep && s.info().instance_state == dds::InstanceState::kNoWriters &&
            s.data().agent_id < n)
          agents[s.data().agent_id].liveliness_lost = true;
        continue;
      }
      if (s.data().agent_id < n) {
        agents[s.data().agent_id].liveliness_lost = false;
        writer_agent[s.info().publication_handle] = s.data().agent_id;
      }
      if (take_telemetry(s.data()) && log) log->AddTelemetry(s.data());
    }
    for (const auto& s : sample_reader.Take(1024)) {
      if (!s.valid()) continue;
      if (take_sample(s.data()) && log) log->AddSample(s.data());
    }
  };
  // the decision of one step: the survey's guidance for every agent it can see
  std::vector<dds::HeadingCommand> last_commands;
  auto decide = [&](uint64_t step, double t) {
    const auto decisions = survey.Step(t, SurveyInputs(agents, step));
    for (size_t i = 0; i < n; ++i) {
      AgentDisplay& d = display[i];
      d.seen = agents[i].have_pose;
      d.x_m = agents[i].x;
      d.y_m = agents[i].y;
      d.psi_rad = agents[i].psi;
      d.soc = agents[i].soc;
      d.firmware_state = agents[i].firmware_state;
      if (step % 5 == 0) PushTrail(d, 400);
    }
    last_commands.clear();
    for (size_t i = 0; i < n; ++i)
      last_commands.push_back(MakeCommand(static_cast<uint32_t>(i), agents[i], decisions[i], step));
    return m.end.when_survey_complete && (survey.Complete() || survey.AllDone());
  };

  // --resume: replay the logged inputs of steps 1..L through the same code, then go live
  uint64_t resumed_from_step = 0, replayed_steps = 0, command_mismatches = 0;
  uint64_t log_dropped_bytes = 0;
  bool last_end_run = false;
  const std::string log_path = missionlog::LogPath(opt.out_dir);
  if (opt.resume) {
    const missionlog::MissionLog logged = missionlog::ReadMissionLog(log_path);
    for (const auto& st : logged.steps) {
      for (const auto& p : st.poses) take_pose(p);
      for (const auto& t : st.telemetry) take_telemetry(t);
      for (const auto& s : st.samples) take_sample(s);
      last_end_run = decide(st.step, st.time_s);
      for (size_t i = 0; i < n && i < st.commands.size(); ++i)
        if (st.commands[i].heading_rad != last_commands[i].heading_rad ||
            st.commands[i].enable != static_cast<uint8_t>(last_commands[i].enable))
          ++command_mismatches;
      if (st.commands.size() != n || st.end_run != last_end_run) ++command_mismatches;
      while (st.time_s + 1e-9 >= next_shot_s) {  // written by the run that made the log
        ++screenshots;
        next_shot_s += m.outputs.screenshot_every_s;
      }
      commands_sent += n;
      summary.steps = st.step;
      summary.sim_time_s = st.time_s;
      ++replayed_steps;
    }
    resumed_from_step = summary.steps;
    log_dropped_bytes = logged.dropped_bytes;
    poses_arrived = telemetry_arrived = 0;  // lockstep counts restart with the pond's next clock
    log.emplace(missionlog::LogWriter::Append(log_path, logged.valid_bytes,
                                              {std::max(0.0, opt.log_sync_every_s)}));
    if (!opt.quiet)
      std::fprintf(stderr,
                   "swarm server: resumed from %s: %" PRIu64
                   " steps (t=%.1f s), %zu samples, "
                   "%" PRIu64 " command mismatches, %" PRIu64 " torn bytes dropped\n",
                   log_path.c_str(), replayed_steps, summary.sim_time_s, samples.size(),
                   command_mismatches, log_dropped_bytes);
  } else if (!opt.out_dir.empty() && opt.log_sync_every_s >= 0) {
    std::filesystem::create_directories(opt.out_dir);
    log.emplace(missionlog::LogWriter::Create(log_path, opt.log_header, {opt.log_sync_every_s}));
  }
  // a resumed lockstep server asks the pond to publish its current step again until a live
  // step is through: the pond's volatile samples of that step went to the dead server
  bool resync = opt.resume && opt.lockstep;
  auto last_request = SteadyClock::now() - std::chrono::seconds(10);
  auto request_republish = [&]() {
    if (!resync || SteadyClock::now() - last_request < std::chrono::milliseconds(500)) return;
    if (clock_reader.MatchedPublications() == 0 || ack_writer.MatchedSubscriptions() == 0 ||
        command_writer.MatchedSubscriptions() == 0 || tracker_reader.MatchedPublications() == 0)
      return;
    dds::StepAck req{};
    req.participant_id = missionlog::kRepublishRequestId;
    req.step = resumed_from_step;
    ack_writer.Write(req);
    last_request = SteadyClock::now();
  };
  auto send_step = [&](uint64_t step, bool end_run) {
    for (const auto& cmd : last_commands) command_writer.Write(cmd);
    if (end_run && !opt.lockstep) {
      dds::SimControl sc{};
      sc.command = const_cast<char*>("end");
      control_writer.Write(sc);
    }
    if (opt.lockstep) {
      dds::StepAck ack{};
      ack.participant_id = 0;
      ack.step = step;
      ack.end_run = end_run;
      ack_writer.Write(ack);
    }
  };

  // lockstep: step 0 is the server's "ready": the plan is made and every agent's writers are
  // matched here, so the pond publishes nothing the server would miss (volatile topics) and no
  // pond times out on step 1 while the server is still planning. Repeated until a clock comes.
  bool announce_ready = opt.lockstep && !opt.resume;
  auto last_ready = SteadyClock::now() - std::chrono::seconds(10);
  auto send_ready = [&]() {
    if (!announce_ready || SteadyClock::now() - last_ready < std::chrono::milliseconds(200)) return;
    if (telemetry_reader.MatchedPublications() < n || sample_reader.MatchedPublications() < n ||
        tracker_reader.MatchedPublications() == 0 || ack_writer.MatchedSubscriptions() == 0 ||
        command_writer.MatchedSubscriptions() == 0)
      return;
    dds::StepAck ready{};
    ready.participant_id = 0;
    ready.step = 0;
    ack_writer.Write(ready);
    last_ready = SteadyClock::now();
  };

  auto last_clock = SteadyClock::now();
  bool finished = false;
  while (!finished && !stop.load()) {
    request_republish();
    send_ready();
    auto clocks = clock_reader.Take();
    if (clocks.empty()) {
      drain();
      if (ui) forward_ui_commands();  // a paused pond sends no clock: resume must still pass
      if (SteadyClock::now() - last_clock > std::chrono::duration<double>(opt.idle_timeout_s))
        throw std::runtime_error("no clock from the pond for " +
                                 std::to_string(opt.idle_timeout_s) + " s");
      clock_reader.WaitForData(std::chrono::milliseconds(50));
      continue;
    }
    last_clock = SteadyClock::now();
    announce_ready = false;
    for (const auto& c : clocks) {
      if (!c.valid()) continue;
      const uint64_t step = c.data().step;
      if (c.data().paused) {
        summary.sim_time_s = c.data().time_s;
        finished = true;
        break;
      }
      pace.Add(std::chrono::duration<double>(last_clock.time_since_epoch()).count(),
               c.data().time_s);
      // a step this server has already decided (the pond published it again for a resumed
      // server): its inputs are repeats; send its commands and ack again, once per request
      if (step <= summary.steps && summary.steps > 0) {
        if (step == summary.steps && opt.lockstep) {
          drain();
          send_step(step, last_end_run);
        }
        continue;
      }
      summary.sim_time_s = c.data().time_s;
      // lockstep: wait until every pose and telemetry sample the pond has published so far is
      // in (each clock says how many it added), so each decision sees the same data every run
      poses_expected += c.data().poses_published;
      telemetry_expected += c.data().telemetry_published;
      const auto wait_start = SteadyClock::now();
      for (;;) {
        drain();
        const bool all = poses_arrived >= poses_expected && telemetry_arrived >= telemetry_expected;
        if (all || !opt.lockstep) break;
        if (SteadyClock::now() - wait_start > std::chrono::seconds(10))
          throw std::runtime_error("lockstep: step " + std::to_string(step) +
                                   " data did not arrive within 10 s");
        request_republish();
        tracker_reader.WaitForData(std::chrono::milliseconds(2));
      }
      const bool end_run = decide(step, c.data().time_s);
      if (renderer) {
        const double t = c.data().time_s;
        const bool shot = t + 1e-9 >= next_shot_s;
        const bool live =
            !opt.lockstep && SteadyClock::now() - last_frame_wall > std::chrono::milliseconds(200);
        if (shot || live) {
          const render::Image& img = render_scene(t);
          if (shot && !opt.out_dir.empty()) {
            char name[64];
            std::snprintf(name, sizeof name, "/screenshots/t%07.1f.png", t);
            render::WritePng(opt.out_dir + name, img);
            ++screenshots;
            next_shot_s += m.outputs.screenshot_every_s;
          }
          publish_frame(img, t);
          if (ui) {
            const auto jpeg =
                render::JpegAvailable() ? render::EncodeJpeg(img, 75) : std::vector<uint8_t>{};
            if (!jpeg.empty()) ui->PublishFrame(jpeg, t);
          }
          last_frame_wall = SteadyClock::now();
        }
      }
      // the step is in the log (handed to the kernel) before anyone hears of its decisions
      if (log) {
        std::vector<missionlog::LoggedCommand> logged(n);
        for (size_t i = 0; i < n; ++i)
          logged[i] = {last_commands[i].heading_rad,
                       static_cast<uint8_t>(last_commands[i].enable ? 1 : 0)};
        log->EndStep(step, c.data().time_s, end_run, logged);
      }
      send_step(step, end_run);
      commands_sent += n;
      last_end_run = end_run;
      summary.steps = step;
      resync = false;  // a live step is through: the pond and this server agree again
      if (!opt.quiet && SteadyClock::now() - last_progress > std::chrono::seconds(2)) {
        last_progress = SteadyClock::now();
        std::fprintf(stderr, "server t=%.1f s  survey coverage %.1f %%\n", c.data().time_s,
                     100.0 * survey.CoverageFraction());
      }
      if (ui && SteadyClock::now() - last_state_wall > std::chrono::milliseconds(200)) {
        publish_state(c.data().time_s);
        last_state_wall = SteadyClock::now();
      }
    }
    if (ui) forward_ui_commands();
  }
  // take what is still in flight (samples are reliable and transient-local)
  const auto drain_start = SteadyClock::now();
  size_t before = samples.size() + 1;
  while (samples.size() != before && SteadyClock::now() - drain_start < std::chrono::seconds(3)) {
    before = samples.size();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    drain();
  }
  summary.samples_received = samples.size();
  if (log) log->Close();

  if (!opt.out_dir.empty()) {
    std::filesystem::create_directories(opt.out_dir);
    {
      // samples.csv appears whole or not at all: a kill while writing leaves the old one
      const std::string path = opt.out_dir + "/samples.csv";
      std::ofstream f(path + ".tmp");
      f << "agent_id,seq,time_s,reading\n";
      char line[128];
      samples.ForEach([&](uint32_t agent_id, uint32_t seq, const SampleStore::Entry& e) {
        std::snprintf(line, sizeof line, "%u,%u,%.3f,%.9g\n", agent_id, seq, e.time_s, e.reading);
        f << line;
      });
      f.close();
      std::filesystem::rename(path + ".tmp", path);
    }
    if (renderer) {
      // final.png and, beside it, where the tracker says each agent is (metres and pixels)
      render::WritePng(opt.out_dir + "/final.png", render_scene(summary.sim_time_s));
      const render::View view =
          renderer->ViewFor(BuildScene(m, display, summary.sim_time_s, m.name));
      nlohmann::json tracked = nlohmann::json::array();
      for (size_t i = 0; i < n; ++i) {
        if (!display[i].seen) continue;
        const auto px = render::WorldToPixel(view, display[i].x_m, display[i].y_m);
        tracked.push_back({{"id", i},
                           {"x_m", display[i].x_m},
                           {"y_m", display[i].y_m},
                           {"psi_rad", display[i].psi_rad},
                           {"x_px", px.x_px},
                           {"y_px", px.y_px}});
      }
      std::ofstream(opt.out_dir + "/final_poses.json")
          << nlohmann::json{{"sim_time_s", summary.sim_time_s}, {"agents", tracked}}.dump(2)
          << '\n';
    }
    const nlohmann::json map = WriteMapOutputs(m, samples, opt.out_dir, threads);
    nlohmann::json survey_json = survey.Report();
    for (auto it = map.begin(); it != map.end(); ++it) survey_json[it.key()] = it.value();
    survey_json["agents_never_located"] = AgentsNeverLocated(agents);  // no tracker pose, ever
    nlohmann::json j = {{"survey", survey_json},
                        {"timing", {{"planning_time_ms", survey.planning_wall_ms()}}},
                        {"dds",
                         {{"telemetry_received", telemetry_received},
                          {"tracker_received", tracker_received},
                          {"samples_received", samples.size()},
                          {"samples_not_located",
                           locator.unlocatable() + locator.waiting() + samples_from_the_future},
                          {"commands_sent", commands_sent},
                          {"rejected", rejected},
                          {"liveliness_lost", liveliness_lost}}},
                        {"log",
                         {{"file", missionlog::kFileName},
                          {"bytes", log ? log->bytes() : 0},
                          {"syncs", log ? log->syncs() : 0}}},
                        {"steps", summary.steps}};
    j["timing"]["server_threads"] = threads;
    if (opt.resume)
      j["resume"] = {
          {"resumed_from_step", resumed_from_step},   {"replayed_steps", replayed_steps},
          {"command_mismatches", command_mismatches}, {"log_dropped_bytes", log_dropped_bytes},
          {"repeats_ignored", repeats_ignored},       {"sample_repeats", samples.duplicates()},
          {"sample_mismatches", samples.mismatches()}};
    std::ofstream r(opt.out_dir + "/server_report.json");
    r << j.dump(2) << '\n';
  }
  return summary;
}

}  // namespace swima::server
