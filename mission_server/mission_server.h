// MissionServer: the mission server's run (RunServer, server.h). Each clock sample of the pond
// is one Step(): Ingest (DDS readers into the agent views, sample store and locator; in
// lockstep until the counts the clock announces are in), Decide (the survey's guidance to
// commands), Render (screenshots, frames, UI frames), Log (the mission log's step), Send
// (commands, StepAck, end, mission status). --resume replays the mission log through the same Take*
// and Decide code (server_resume.cpp); setup and the outputs at the end have their own files
// (server_setup.cpp, server_report.cpp). Not copyable or movable (DDS entities, the UI).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "server.h"
#include "server_io.h"
#include "server_state.h"
#include "survey.h"

namespace swima::server {

class MissionServer {
 public:
  // Makes the DDS entities, plans the survey, opens the renderer and UI, then opens the mission
  // log (with --resume: replays it first).
  MissionServer(const mission::Mission& m, const ServerOptions& opt);
  MissionServer(const MissionServer&) = delete;
  MissionServer& operator=(const MissionServer&) = delete;

  // Runs until the pond's end-of-run clock sample, `stop` becoming true, or the idle timeout;
  // then writes the outputs (with an output directory).
  ServerSummary Run(const std::atomic<bool>& stop);
  // Recorded steps through Take* and Decide, then the final frame (server_recorded.cpp).
  void RenderRecorded(const std::vector<missionlog::LoggedStep>& steps, double end_time_s,
                      const std::string& png_path);

 private:
  // the pipeline of one step (server.cpp)
  void Step(const dds::Clock& clock);
  void Ingest(const dds::Clock& clock);
  void RecordPond(const dds::Clock& clock);
  bool Decide(uint64_t step, double t_s);  // true: the run should end
  void Render(double t_s);                 // server_render.cpp
  void Log(uint64_t step, double t_s, bool end_run);
  void Send(uint64_t step, bool end_run);
  // rt/swarm/mission_status: each simulated second and on a phase change; the last one when
  // the run ends (pond_ended: its end-of-run clock came; else the server was stopped)
  void SendStatus(uint64_t step, double t_s);  // server_status.cpp
  void SendFinalStatus(bool pond_ended);       // server_status.cpp
  void WriteStatus(double t_s, uint64_t step, const char* phase, bool done,
                   const std::string& end_reason);

  // inputs: what the readers hold now, and one input, live or replayed (false: a repeat, or a
  // sample that changed nothing; not logged)
  void Drain();
  void DrainInFlight();  // at the end: what is still in flight
  bool TakePose(const dds::TrackerPose& p);
  bool TakeTelemetry(const dds::AgentTelemetry& t);
  bool TakeSample(const dds::PollutionSample& s);
  void StoreLocated();

  // between steps: the handshakes with the pond and the UI
  void WaitForClock();  // no clock yet: inputs, UI commands, the idle timeout
  void ReplayDecidedStep(uint64_t step);
  void RequestRepublish();
  void SendReady();
  void ReportProgress(double t_s);
  void PublishState(double t_s);  // server_ui.cpp
  void ForwardUiCommands();       // server_ui.cpp

  // rendering (server_render.cpp)
  const render::Image& RenderScene(double t_s);
  void PublishFrame(const render::Image& img, double t_s);

  void OpenLog();  // server_resume.cpp
  void Resume();   // server_resume.cpp
  // after a live step, when one is due: OUT/mission.ckpt, then the log compacted through it
  void Checkpoint(uint64_t step, double t_s);               // server_checkpoint.cpp
  void RestoreCheckpoint(const missionlog::Checkpoint& c);  // server_checkpoint.cpp
  void WriteOutputs();                                      // server_report.cpp

  const ServerConfig cfg_;
  ServerDds dds_;
  Survey survey_;  // plans in its constructor: after the DDS entities, before the views
  ServerViews views_;
  ServerState st_;
};

}  // namespace swima::server
