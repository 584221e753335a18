// The server's inputs, apart from DDS: accepting or rejecting one tracker pose, telemetry
// sample or pollution sample into the server's view of the agents, and turning that view into
// the survey's inputs and the agents' commands. Pure functions over plain values, so the live
// loop and the replay of a mission log (--resume) run the same code, and so they can be fuzzed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dds/topic_traits.h"
#include "guidance.h"
#include "sample_store.h"
#include "survey.h"
#include "util/agent_health.h"

namespace swima::server {

// What the server knows of one agent: the newest tracker pose and telemetry.
struct AgentView {
  bool have_pose = false;
  uint32_t pose_seq = 0;
  double x = 0, y = 0, psi = 0;
  bool have_telemetry = false;
  uint32_t telemetry_seq = 0;
  double psi_hat = 0;
  AgentHealth firmware_state = AgentHealth::kRunning;
  double soc = 1.0;
  double battery_v = 0;
  uint32_t brownouts = 0;  // the agent's count since start
  double heading_error_rad = 0;
  // real time: the agent's telemetry writer missed its DDS liveliness lease (qos::Telemetry);
  // cleared by its next sample. Lockstep ignores it (silence is judged on simulated time).
  bool liveliness_lost = false;
  GuidanceState guidance;
};

// InputVerdict: sample_store.h

// Tracker poses carry the step as seq, one per agent and step: seq <= the view's is a repeat.
InputVerdict ApplyPose(const dds::TrackerPose& p, std::vector<AgentView>& agents);

// Telemetry seqs increase per agent; the same seq again is a repeat, an older one is stale
// (a delayed sample: the newer state is kept).
InputVerdict ApplyTelemetry(const dds::AgentTelemetry& t, std::vector<AgentView>& agents);

// Pollution samples: SampleStore (sample_store.h).

// The survey's view of each agent at `step`: seen (pose and telemetry), lost (browned out now or
// since the last sample, by its brown-out count: a reset shorter than a telemetry period shows
// only there; off, silent for 3 simulated s, or its liveliness lease lapsed).
std::vector<SurveyAgentInput> SurveyInputs(const std::vector<AgentView>& agents, uint64_t step);

// The agents the server never had a tracker pose of, by id (report.json survey
// agents_never_located): a tracker that lost them from the start, or an agent off the pond.
std::vector<uint32_t> AgentsNeverLocated(const std::vector<AgentView>& agents);

// The heading command for agent `id` (in its firmware frame) from the survey's decision;
// updates the view's frame offset.
dds::HeadingCommand MakeCommand(uint32_t id, AgentView& a, const SurveyCommand& decision,
                                uint64_t step);

}  // namespace swima::server
