// What the server leaves in the output directory at the end of a run: samples.csv, final.png
// and final_poses.json (when it renders), the map outputs and server_report.json.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "mapping_output.h"
#include "mission_server.h"
#include "swima/render/png_codec.h"
#include "swima/render/view.h"

namespace swima::server {
namespace {

// samples.csv appears whole or not at all: a kill while writing leaves the old one
void WriteSamplesCsv(const SampleStore& samples, const std::string& out_dir) {
  const std::string path = out_dir + "/samples.csv";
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

// where the tracker says each agent is, in metres and in final.png's pixels
nlohmann::json TrackedPoses(const std::vector<AgentDisplay>& display, const render::View& view) {
  nlohmann::json tracked = nlohmann::json::array();
  for (size_t i = 0; i < display.size(); ++i) {
    if (!display[i].seen) continue;
    const auto px = render::WorldToPixel(view, display[i].x_m, display[i].y_m);
    tracked.push_back({{"id", i},
                       {"x_m", display[i].x_m},
                       {"y_m", display[i].y_m},
                       {"psi_rad", display[i].psi_rad},
                       {"x_px", px.x_px},
                       {"y_px", px.y_px}});
  }
  return tracked;
}

nlohmann::json ResumeJson(const ResumeFigures& r, const ServerCounters& c,
                          const SampleStore& samples) {
  nlohmann::json j = {
      {"resumed_from_step", r.resumed_from_step},   {"replayed_steps", r.replayed_steps},
      {"command_mismatches", r.command_mismatches}, {"log_dropped_bytes", r.log_dropped_bytes},
      {"repeats_ignored", c.repeats_ignored},       {"sample_mismatches", samples.mismatches()}};
  // only a resumed server has one (a run that was never resumed keeps its report as it was)
  if (r.resumed_from_step > 0) j["checkpoint_step"] = r.checkpoint_step;
  return j;
}

}  // namespace

void MissionServer::WriteOutputs() {
  const std::string& out = cfg_.opt.out_dir;
  const double t_s = st_.summary.sim_time_s;
  std::filesystem::create_directories(out);
  WriteSamplesCsv(st_.samples, out);
  if (views_.renderer) {
    render::WritePng(out + "/final.png", RenderScene(t_s));
    const render::View view =
        views_.renderer->ViewFor(BuildScene(cfg_.m, st_.display, t_s, cfg_.m.name));
    std::ofstream(out + "/final_poses.json")
        << nlohmann::json{{"sim_time_s", t_s}, {"agents", TrackedPoses(st_.display, view)}}.dump(2)
        << '\n';
  }
  const nlohmann::json map = WriteMapOutputs(cfg_.m, st_.samples, out, cfg_.threads);
  nlohmann::json survey_json = survey_.Report();
  for (auto it = map.begin(); it != map.end(); ++it) survey_json[it.key()] = it.value();
  survey_json["agents_never_located"] = AgentsNeverLocated(st_.agents);  // no tracker pose, ever
  const ServerCounters& c = st_.counters;
  nlohmann::json j = {{"survey", survey_json},
                      {"timing", {{"planning_time_ms", survey_.planning_wall_ms()}}},
                      {"dds",
                       {{"telemetry_received", c.telemetry_received},
                        {"tracker_received", c.tracker_received},
                        {"samples_received", st_.samples.size()},
                        {"samples_not_located", st_.locator.unlocatable() + st_.locator.waiting() +
                                                    c.samples_from_the_future},
                        {"commands_sent", c.commands_sent},
                        {"status_sent", st_.status.sent},
                        {"rejected", c.rejected},
                        {"liveliness_lost", c.liveliness_lost}}},
                      {"log",
                       {{"file", missionlog::kFileName},
                        {"bytes", st_.log ? st_.log->bytes() : 0},
                        {"syncs", st_.log ? st_.log->syncs() : 0}}},
                      {"steps", st_.summary.steps}};
  j["timing"]["server_threads"] = cfg_.threads;
  // samples that arrived twice: after a server restart, those DDS hands over again that the
  // crashed server had already logged, which depends on the wall-clock instant of the crash
  // (fault_drill: 742 or 768 in otherwise identical lockstep runs)
  j["timing"]["sample_repeats"] = st_.samples.duplicates();
  if (views_.foxglove) {  // what the live viewers got: wall-clock dependent
    const foxglove::WsServerStats f = views_.foxglove->Stats();
    j["timing"]["foxglove"] = {
        {"url", views_.foxglove->Url()},          {"clients_accepted", f.clients_accepted},
        {"clients_refused", f.clients_refused},   {"messages_sent", f.messages_sent},
        {"messages_dropped", f.messages_dropped}, {"client_errors", f.client_errors},
        {"connections_cut", f.connections_cut}};
  }
  if (dds_.recorder && !dds_.recorder->path().empty())  // what went into the MCAP file
    j["record"] = {{"file", dds_.recorder->path()}, {"messages", dds_.recorder->Counts()}};
  if (cfg_.opt.resume) j["resume"] = ResumeJson(st_.resume, c, st_.samples);
  std::ofstream r(out + "/server_report.json");
  r << j.dump(2) << '\n';
}

}  // namespace swima::server
