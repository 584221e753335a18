// A recorded run's final frame: its steps through the live server's Take* and Decide, as
// Resume() replays the mission log, then final.png's RenderScene (server_report.cpp).
#include <stdexcept>

#include "mission_server.h"
#include "swima/render/png_codec.h"

namespace swima::server {

void MissionServer::RenderRecorded(const std::vector<missionlog::LoggedStep>& steps,
                                   double end_time_s, const std::string& png_path) {
  if (!views_.renderer)
    throw std::runtime_error("the mission does not render (outputs.render is false)");
  for (const missionlog::LoggedStep& st : steps) {
    st_.summary.sim_time_s = st.time_s;  // as Step(): TakePose/TakeSample compare with it
    for (const auto& p : st.poses) TakePose(p);
    for (const auto& t : st.telemetry) TakeTelemetry(t);
    for (const auto& s : st.samples) TakeSample(s);
    st_.last_end_run = Decide(st.step, st.time_s);
    st_.summary.steps = st.step;
  }
  st_.summary.sim_time_s = end_time_s;
  render::WritePng(png_path, RenderScene(end_time_s));
}

void WriteRecordedFinalPng(const mission::Mission& mission, const ServerOptions& options,
                           const std::vector<missionlog::LoggedStep>& steps, double end_time_s,
                           const std::string& png_path) {
  mission::Mission m = mission;
  m.outputs.record.clear();  // a second recording of nothing
  ServerOptions o = options;
  o.out_dir.clear();  // no mission log, no outputs
  o.resume = false;
  o.serve.clear();
  MissionServer server(m, o);
  server.RenderRecorded(steps, end_time_s, png_path);
}

}  // namespace swima::server
