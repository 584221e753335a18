// The server's inputs, apart from DDS: accepting or rejecting one tracker pose, telemetry
// sample or pollution sample into the server's view of the agents, and turning that view into
// the survey's inputs and the agents' commands. Pure functions over plain values, so the live
// loop and the replay of a mission log (--resume) run the same code, and so they can be fuzzed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "dds/topic_traits.h"
#include "guidance.h"
#include "survey.h"

namespace swima::server {

// What the server knows of one agent: the newest tracker pose and telemetry.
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
  // real time: the agent's telemetry writer missed its DDS liveliness lease (qos::Telemetry);
  // cleared by its next sample. Lockstep ignores it (silence is judged on simulated time).
  bool liveliness_lost = false;
  GuidanceState guidance;
};

enum class InputVerdict : uint8_t {
  kApplied,    // taken into the view
  kStale,      // valid but older than what the view has: counted, the view kept
  kDuplicate,  // the same sample again (a resumed server asked the pond to re-publish)
  kRejected,   // unknown agent or non-finite values
};

// Tracker poses carry the step as seq, one per agent and step: seq <= the view's is a repeat.
InputVerdict ApplyPose(const dds::TrackerPose& p, std::vector<AgentView>& agents);

// Telemetry seqs increase per agent; the same seq again is a repeat, an older one is stale
// (a delayed sample: the newer state is kept).
InputVerdict ApplyTelemetry(const dds::AgentTelemetry& t, std::vector<AgentView>& agents);

// Pollution samples, each kept once per (agent_id, seq).
class SampleStore {
 public:
  struct Row {
    uint32_t agent_id, seq;
    double time_s, reading;
  };
  explicit SampleStore(size_t agents) : agents_(agents) {}

  // kApplied: new; kDuplicate: this (agent_id, seq) is already here (a reading that differs
  // from the kept one is also counted in mismatches()); kRejected: unknown agent or non-finite.
  InputVerdict Add(const dds::PollutionSample& s);

  const std::vector<Row>& rows() const { return rows_; }  // in arrival order
  size_t size() const { return rows_.size(); }
  uint64_t duplicates() const { return duplicates_; }
  uint64_t mismatches() const { return mismatches_; }

 private:
  size_t agents_;
  std::vector<Row> rows_;
  std::map<std::pair<uint32_t, uint32_t>, size_t> index_;  // (agent_id, seq) -> row
  uint64_t duplicates_ = 0, mismatches_ = 0;
};

// The survey's view of each agent at `step`: seen (pose and telemetry), lost (browned out, off,
// silent for 3 simulated s, or its liveliness lease lapsed).
std::vector<SurveyAgentInput> SurveyInputs(const std::vector<AgentView>& agents, uint64_t step);

// The heading command for agent `id` (in its firmware frame) from the survey's decision;
// updates the view's frame offset.
dds::HeadingCommand MakeCommand(uint32_t id, AgentView& a, const SurveyCommand& decision,
                                uint64_t step);

}  // namespace swima::server
