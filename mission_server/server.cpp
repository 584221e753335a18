#include "server.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "dds/swima_dds.h"
#include "frame_builder.h"
#include "guidance.h"
#include "mapping_output.h"
#include "mission/placement.h"
#include "survey.h"
#include "swima/render/jpeg_codec.h"
#include "swima/render/png_codec.h"
#include "swima/render/renderer.h"
#include "swima/render/view.h"
#include "swima/web/ui_server.h"

namespace swima::server {
namespace {

using SteadyClock = std::chrono::steady_clock;

struct AgentView {
  bool have_pose = false;
  uint32_t pose_seq = 0;
  double x = 0, y = 0, psi = 0;
  bool have_telemetry = false;
  uint32_t telemetry_seq = 0;
  double psi_hat = 0;
  uint8_t firmware_state = 0;
  double soc = 1.0;
  double battery_v = 0;
  double heading_error_rad = 0;
  GuidanceState guidance;
};

struct SampleRow {
  uint32_t agent_id, seq;
  double time_s, reading;
};

}  // namespace

ServerSummary RunServer(const mission::Mission& m, const ServerOptions& opt,
                        const std::atomic<bool>& stop) {
  dds::UseProjectConfigUnlessSet();
  const auto poses = mission::StartPoses(m);
  const size_t n = poses.size();

  dds::Participant participant(opt.domain_id, "swima-mission-server");
  dds::Reader<dds::Clock> clock_reader(participant);
  dds::Reader<dds::TrackerPose> tracker_reader(participant);
  dds::Reader<dds::AgentTelemetry> telemetry_reader(participant);
  dds::Reader<dds::PollutionSample> sample_reader(participant);
  dds::Writer<dds::HeadingCommand> command_writer(participant);
  dds::Writer<dds::StepAck> ack_writer(participant);
  dds::Writer<dds::MissionStatus> status_writer(participant);
  dds::Writer<dds::SimControl> control_writer(participant);

  std::vector<AgentView> agents(n);
  Survey survey(m, poses);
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
  double realtime_factor = 1.0;
  bool ui_paused = false;
  auto last_state_wall = SteadyClock::now() - std::chrono::seconds(10);
  auto last_progress = SteadyClock::now();
  auto publish_state = [&](double t) {
    nlohmann::json list = nlohmann::json::array();
    uint32_t alive = 0;
    static const char* kStates[] = {"running", "browned_out", "booting", "failsafe", "off"};
    for (size_t i = 0; i < n; ++i) {
      const AgentView& a = agents[i];
      if (a.firmware_state != 4) ++alive;
      list.push_back({{"id", i},
                      {"battery_v", a.battery_v},
                      {"soc", a.soc},
                      {"firmware_state", kStates[a.firmware_state <= 4 ? a.firmware_state : 4]},
                      {"heading_error_deg", a.heading_error_rad * 57.29577951308232},
                      {"x_m", a.x},
                      {"y_m", a.y}});
    }
    ui->PublishState({{"sim_time_s", t},
                      {"paused", ui_paused},
                      {"realtime_factor", realtime_factor},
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
  std::vector<std::vector<TrackPoint>> tracks(n);  // every tracked pose, for the map
  std::vector<SampleRow> samples;
  // lockstep bookkeeping: what the pond said it published so far, and what has arrived
  uint64_t poses_expected = 0, telemetry_expected = 0, poses_arrived = 0, telemetry_arrived = 0;
  uint64_t telemetry_received = 0, tracker_received = 0, rejected = 0, commands_sent = 0;

  auto drain = [&]() {
    for (const auto& s : tracker_reader.Take()) {
      if (!s.valid()) continue;
      const auto& p = s.data();
      if (p.agent_id >= n || !std::isfinite(p.x_m) || !std::isfinite(p.y_m) ||
          !std::isfinite(p.psi_rad)) {
        ++rejected;
        continue;
      }
      ++tracker_received;
      ++poses_arrived;
      AgentView& a = agents[p.agent_id];
      a.have_pose = true;
      a.pose_seq = std::max(a.pose_seq, p.seq);
      a.x = p.x_m;
      a.y = p.y_m;
      a.psi = p.psi_rad;
      tracks[p.agent_id].push_back({p.stamp_s, p.x_m, p.y_m});
    }
    for (const auto& s : telemetry_reader.Take()) {
      if (!s.valid()) continue;
      const auto& t = s.data();
      if (t.agent_id >= n || !std::isfinite(t.psi_hat_rad)) {
        ++rejected;
        continue;
      }
      ++telemetry_received;
      ++telemetry_arrived;
      AgentView& a = agents[t.agent_id];
      a.have_telemetry = true;
      if (t.seq < a.telemetry_seq) continue;  // a late (delayed) sample: keep the newer state
      a.telemetry_seq = t.seq;
      a.psi_hat = t.psi_hat_rad;
      a.firmware_state = t.firmware_state;
      a.soc = t.soc;
      a.battery_v = t.battery_v;
      a.heading_error_rad = std::remainder(t.psi_d_rad - t.psi_hat_rad, 2 * 3.14159265358979323846);
    }
    for (const auto& s : sample_reader.Take(1024)) {
      if (!s.valid()) continue;
      const auto& p = s.data();
      if (p.agent_id >= n || !std::isfinite(p.reading)) {
        ++rejected;
        continue;
      }
      samples.push_back({p.agent_id, p.seq, p.time_s, p.reading});
    }
  };

  ServerSummary summary;
  auto last_clock = SteadyClock::now();
  bool finished = false;
  while (!finished && !stop.load()) {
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
    for (const auto& c : clocks) {
      if (!c.valid()) continue;
      const uint64_t step = c.data().step;
      summary.sim_time_s = c.data().time_s;
      if (c.data().paused) {
        finished = true;
        break;
      }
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
        tracker_reader.WaitForData(std::chrono::milliseconds(2));
      }
      // decide: the survey's guidance for every agent it can see
      std::vector<SurveyAgentInput> in(n);
      for (size_t i = 0; i < n; ++i) {
        const AgentView& a = agents[i];
        in[i].have_pose = a.have_pose && a.have_telemetry;
        in[i].x_m = a.x;
        in[i].y_m = a.y;
        in[i].psi_rad = a.psi;
        in[i].soc = a.soc;
        // lost: browned out or off, or silent for 3 s
        in[i].lost = a.have_telemetry && (a.firmware_state == 1 || a.firmware_state == 4 ||
                                          a.telemetry_seq + 30 < step);
      }
      const auto decisions = survey.Step(c.data().time_s, in);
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
      for (size_t i = 0; i < n; ++i) {
        AgentView& a = agents[i];
        dds::HeadingCommand cmd{};
        cmd.agent_id = static_cast<uint32_t>(i);
        cmd.seq = static_cast<uint32_t>(step);
        cmd.heading_rad = a.psi_hat;  // no pose yet: hold what it has
        cmd.enable = decisions[i].active;
        if (a.have_pose && a.have_telemetry) {
          UpdateFrameOffset(a.guidance, a.psi, a.psi_hat);
          cmd.heading_rad = ToFirmwareFrame(a.guidance, decisions[i].heading_rad, a.psi_hat);
        }
        command_writer.Write(cmd);
        ++commands_sent;
      }
      const bool end_run = m.end.when_survey_complete && (survey.Complete() || survey.AllDone());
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
      summary.steps = step;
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

  if (!opt.out_dir.empty()) {
    std::filesystem::create_directories(opt.out_dir);
    std::sort(samples.begin(), samples.end(), [](const SampleRow& a, const SampleRow& b) {
      return std::tie(a.agent_id, a.seq) < std::tie(b.agent_id, b.seq);
    });
    samples.erase(std::unique(samples.begin(), samples.end(),
                              [](const SampleRow& a, const SampleRow& b) {
                                return a.agent_id == b.agent_id && a.seq == b.seq;
                              }),
                  samples.end());
    std::ofstream f(opt.out_dir + "/samples.csv");
    f << "agent_id,seq,time_s,reading\n";
    char line[128];
    for (const auto& s : samples) {
      std::snprintf(line, sizeof line, "%u,%u,%.3f,%.9g\n", s.agent_id, s.seq, s.time_s, s.reading);
      f << line;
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
    std::vector<MapSample> map_samples;
    map_samples.reserve(samples.size());
    for (const auto& s : samples) map_samples.push_back({s.agent_id, s.time_s, s.reading});
    const nlohmann::json map = WriteMapOutputs(m, map_samples, tracks, opt.out_dir);
    nlohmann::json survey_json = survey.Report();
    for (auto it = map.begin(); it != map.end(); ++it) survey_json[it.key()] = it.value();
    nlohmann::json j = {{"survey", survey_json},
                        {"timing", {{"planning_time_ms", survey.planning_wall_ms()}}},
                        {"dds",
                         {{"telemetry_received", telemetry_received},
                          {"tracker_received", tracker_received},
                          {"samples_received", samples.size()},
                          {"commands_sent", commands_sent},
                          {"rejected", rejected}}},
                        {"steps", summary.steps}};
    std::ofstream r(opt.out_dir + "/server_report.json");
    r << j.dump(2) << '\n';
  }
  return summary;
}

}  // namespace swima::server
