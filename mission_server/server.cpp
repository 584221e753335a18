#include "server.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mission_server.h"
#include "missionlog/mission_log.h"

namespace swima::server {

ServerSummary RunServer(const mission::Mission& m, const ServerOptions& opt,
                        const std::atomic<bool>& stop) {
  MissionServer server(m, opt);
  return server.Run(stop);
}

ServerSummary MissionServer::Run(const std::atomic<bool>& stop) {
  st_.last_clock = SteadyClock::now();
  bool finished = false;
  while (!finished && !stop.load()) {
    RequestRepublish();
    SendReady();
    auto clocks = dds_.clock_reader.Take();
    if (clocks.empty()) {
      WaitForClock();
      continue;
    }
    st_.last_clock = SteadyClock::now();
    st_.announce_ready = false;
    for (const auto& c : clocks) {
      if (!c.valid()) continue;
      if (c.data().paused) {  // the pond's end of run
        st_.summary.sim_time_s = c.data().time_s;
        finished = true;
        break;
      }
      st_.pace.Add(std::chrono::duration<double>(st_.last_clock.time_since_epoch()).count(),
                   c.data().time_s);
      // a step this server has already decided (the pond published it again for a resumed
      // server): its inputs are repeats
      if (c.data().step <= st_.summary.steps && st_.summary.steps > 0) {
        ReplayDecidedStep(c.data().step);
        continue;
      }
      Step(c.data());
    }
    if (views_.ui) ForwardUiCommands();
  }
  DrainInFlight();
  SendFinalStatus(finished);
  if (dds_.recorder) dds_.recorder->Close(st_.summary.sim_time_s);
  st_.summary.samples_received = st_.samples.size();
  if (st_.log) st_.log->Close();
  if (!cfg_.opt.out_dir.empty()) WriteOutputs();
  return st_.summary;
}

void MissionServer::Step(const dds::Clock& clock) {
  st_.summary.sim_time_s = clock.time_s;
  Ingest(clock);
  if (dds_.recorder) RecordPond(clock);
  const bool end_run = Decide(clock.step, clock.time_s);
  Render(clock.time_s);
  // the step is in the log (handed to the kernel) before anyone hears of its decisions
  Log(clock.step, clock.time_s, end_run);
  Send(clock.step, end_run);
  SendStatus(clock.step, clock.time_s);
  if (dds_.recorder) dds_.recorder->Record(recorder::Side::kServer, clock.time_s);
  st_.counters.commands_sent += cfg_.n;
  st_.last_end_run = end_run;
  st_.summary.steps = clock.step;
  st_.resync = false;  // a live step is through: the pond and this server agree again
  Checkpoint(clock.step, clock.time_s);
  ReportProgress(clock.time_s);
}

// lockstep: wait until every pose and telemetry sample the pond has published so far is in
// (each clock says how many it added), so each decision sees the same data every run
void MissionServer::Ingest(const dds::Clock& clock) {
  LockstepCounts& k = st_.lockstep;
  k.poses_expected += clock.poses_published;
  k.telemetry_expected += clock.telemetry_published;
  const auto wait_start = SteadyClock::now();
  for (;;) {
    Drain();
    const bool all =
        k.poses_arrived >= k.poses_expected && k.telemetry_arrived >= k.telemetry_expected;
    if (all || !cfg_.opt.lockstep) break;
    if (SteadyClock::now() - wait_start > std::chrono::seconds(10))
      throw std::runtime_error("lockstep: step " + std::to_string(clock.step) +
                               " data did not arrive within 10 s");
    RequestRepublish();
    dds_.tracker_reader.WaitForData(std::chrono::milliseconds(2));
  }
}

// the pond's topics of this step, stamped with its time: in lockstep once the recorder holds
// at least what the server has taken (every step's clock, poses, telemetry; the samples so far)
void MissionServer::RecordPond(const dds::Clock& clock) {
  if (!cfg_.opt.lockstep) return dds_.recorder->Record(recorder::Side::kPond, clock.time_s);
  const ServerCounters& c = st_.counters;
  dds_.recorder->Record(recorder::Side::kPond, clock.time_s,
                        {{dds::TopicTraits<dds::Clock>::kTopicName, clock.step},
                         {dds::TopicTraits<dds::TrackerPose>::kTopicName, c.tracker_received},
                         {dds::TopicTraits<dds::AgentTelemetry>::kTopicName, c.telemetry_received},
                         {dds::TopicTraits<dds::PollutionSample>::kTopicName, st_.samples.size()}});
}

// the decision of one step: the survey's guidance for every agent it can see
bool MissionServer::Decide(uint64_t step, double t_s) {
  const auto decisions = survey_.Step(t_s, SurveyInputs(st_.agents, step));
  ShowAgents(st_.agents, step, st_.display);
  st_.last_commands.clear();
  for (size_t i = 0; i < cfg_.n; ++i)
    st_.last_commands.push_back(
        MakeCommand(static_cast<uint32_t>(i), st_.agents[i], decisions[i], step));
  return cfg_.m.end.when_survey_complete && survey_.Ended(t_s);
}

void MissionServer::Log(uint64_t step, double t_s, bool end_run) {
  if (!st_.log) return;
  std::vector<missionlog::LoggedCommand> logged(cfg_.n);
  for (size_t i = 0; i < cfg_.n; ++i)
    logged[i] = {st_.last_commands[i].heading_rad,
                 static_cast<uint8_t>(st_.last_commands[i].enable ? 1 : 0)};
  st_.log->EndStep(step, t_s, end_run, logged);
}

void MissionServer::Send(uint64_t step, bool end_run) {
  for (const auto& cmd : st_.last_commands) dds_.command_writer.Write(cmd);
  if (end_run && !cfg_.opt.lockstep) {
    dds::SimControl sc{};
    sc.command = const_cast<char*>("end");
    dds_.control_writer.Write(sc);
  }
  if (cfg_.opt.lockstep) {
    dds::StepAck ack{};
    ack.participant_id = 0;
    ack.step = step;
    ack.end_run = end_run;
    dds_.ack_writer.Write(ack);
  }
}

void MissionServer::Drain() {
  // real time: a telemetry writer that missed its lease is a lost agent (its next sample
  // clears that); lockstep judges silence on simulated time and drops the events
  for (const dds::LivelinessEvent& e : dds_.telemetry_liveliness.Take()) {
    if (cfg_.opt.lockstep || e.alive) continue;
    ++st_.counters.liveliness_lost;
    const auto it = st_.writer_agent.find(e.writer);
    if (it != st_.writer_agent.end()) st_.agents[it->second].liveliness_lost = true;
  }
  for (const auto& s : dds_.tracker_reader.Take()) {
    if (!s.valid()) continue;
    if (TakePose(s.data()) && st_.log) st_.log->AddPose(s.data());
  }
  for (const auto& s : dds_.telemetry_reader.Take()) {
    // the topic is keyless: a state notice (every writer gone) names no agent
    if (!s.valid()) continue;
    const uint32_t id = s.data().agent_id;
    if (id < cfg_.n) {
      st_.agents[id].liveliness_lost = false;
      st_.writer_agent[s.info().publication_handle] = id;
    }
    if (TakeTelemetry(s.data()) && st_.log) st_.log->AddTelemetry(s.data());
  }
  for (const auto& s : dds_.sample_reader.Take(1024)) {
    if (!s.valid()) continue;
    if (TakeSample(s.data()) && st_.log) st_.log->AddSample(s.data());
  }
}

// take what is still in flight (samples are reliable and transient-local)
void MissionServer::DrainInFlight() {
  const auto drain_start = SteadyClock::now();
  size_t before = st_.samples.size() + 1;
  while (st_.samples.size() != before &&
         SteadyClock::now() - drain_start < std::chrono::seconds(3)) {
    before = st_.samples.size();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    Drain();
  }
}

bool MissionServer::TakePose(const dds::TrackerPose& p) {
  const InputVerdict v = ApplyPose(p, st_.agents);
  if (v == InputVerdict::kDuplicate) return ++st_.counters.repeats_ignored, false;
  if (v == InputVerdict::kRejected) {
    ++st_.counters.rejected;
  } else {
    ++st_.counters.tracker_received;
    ++st_.lockstep.poses_arrived;
    if (p.stamp_s <= st_.summary.sim_time_s + kClockSlackS) {
      st_.locator.AddPose(p.agent_id, p.stamp_s, p.x_m, p.y_m, st_.located);
      StoreLocated();
    }
  }
  return true;
}

bool MissionServer::TakeTelemetry(const dds::AgentTelemetry& t) {
  const InputVerdict v = ApplyTelemetry(t, st_.agents);
  if (v == InputVerdict::kDuplicate) return ++st_.counters.repeats_ignored, false;
  if (v == InputVerdict::kRejected) {
    ++st_.counters.rejected;
  } else {
    ++st_.counters.telemetry_received;
    ++st_.lockstep.telemetry_arrived;
  }
  return true;
}

bool MissionServer::TakeSample(const dds::PollutionSample& s) {
  const InputVerdict v = st_.samples.Add(s);
  if (v == InputVerdict::kRejected) ++st_.counters.rejected;
  if (v == InputVerdict::kApplied && s.time_s <= st_.summary.sim_time_s + kClockSlackS) {
    st_.locator.AddSample(s.agent_id, s.seq, s.time_s, st_.located);
    StoreLocated();
  } else if (v == InputVerdict::kApplied) {
    ++st_.counters.samples_from_the_future;
  }
  return v == InputVerdict::kApplied;  // rejected ones change nothing but the counter: kept out
}

void MissionServer::StoreLocated() {
  for (const auto& l : st_.located) st_.samples.SetPosition(l.agent_id, l.seq, l.x_m, l.y_m);
  st_.located.clear();
}

void MissionServer::WaitForClock() {
  Drain();
  if (views_.ui) ForwardUiCommands();  // a paused pond sends no clock: resume must still pass
  if (SteadyClock::now() - st_.last_clock > std::chrono::duration<double>(cfg_.opt.idle_timeout_s))
    throw std::runtime_error("no clock from the pond for " +
                             std::to_string(cfg_.opt.idle_timeout_s) + " s");
  dds_.clock_reader.WaitForData(std::chrono::milliseconds(50));
}

// a step already decided, published again for a resumed server: its commands and ack again,
// once per request
void MissionServer::ReplayDecidedStep(uint64_t step) {
  if (step != st_.summary.steps || !cfg_.opt.lockstep) return;
  Drain();
  Send(step, st_.last_end_run);
}

void MissionServer::RequestRepublish() {
  if (!st_.resync || SteadyClock::now() - st_.last_request < std::chrono::milliseconds(500)) return;
  if (dds_.clock_reader.MatchedPublications() == 0 || dds_.ack_writer.MatchedSubscriptions() == 0 ||
      dds_.command_writer.MatchedSubscriptions() == 0 ||
      dds_.tracker_reader.MatchedPublications() == 0)
    return;
  dds::StepAck req{};
  req.participant_id = missionlog::kRepublishRequestId;
  req.step = st_.resume.resumed_from_step;
  dds_.ack_writer.Write(req);
  st_.last_request = SteadyClock::now();
}

// lockstep: step 0 is the server's "ready": the plan is made and every agent's writers are
// matched here, so the pond publishes nothing the server would miss (volatile topics) and no
// pond times out on step 1 while the server is still planning. Repeated until a clock comes.
void MissionServer::SendReady() {
  if (!st_.announce_ready || SteadyClock::now() - st_.last_ready < std::chrono::milliseconds(200))
    return;
  if (dds_.telemetry_reader.MatchedPublications() < cfg_.n ||
      dds_.sample_reader.MatchedPublications() < cfg_.n ||
      dds_.tracker_reader.MatchedPublications() == 0 ||
      dds_.ack_writer.MatchedSubscriptions() == 0 ||
      dds_.command_writer.MatchedSubscriptions() == 0 ||
      (dds_.recorder && !dds_.recorder->Matched(static_cast<uint32_t>(cfg_.n))))
    return;
  dds::StepAck ready{};
  ready.participant_id = 0;
  ready.step = 0;
  dds_.ack_writer.Write(ready);
  st_.last_ready = SteadyClock::now();
}

void MissionServer::ReportProgress(double t_s) {
  if (!cfg_.opt.quiet && SteadyClock::now() - st_.last_progress > std::chrono::seconds(2)) {
    st_.last_progress = SteadyClock::now();
    std::fprintf(stderr, "server t=%.1f s  survey coverage %.1f %%\n", t_s,
                 100.0 * survey_.CoverageFraction());
  }
  if (views_.ui && SteadyClock::now() - st_.last_state_wall > std::chrono::milliseconds(200)) {
    PublishState(t_s);
    st_.last_state_wall = SteadyClock::now();
  }
}

}  // namespace swima::server
