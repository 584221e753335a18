// Setting up the pond's run: its constant configuration, its DDS participants (the pond's
// own, then one per agent), the agents in the water, and the lockstep start (discovery of the
// server, then its "ready").
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "command_router.h"
#include "dds/swima_dds.h"
#include "mission/mission.h"
#include "mission/placement.h"
#include "sim_state.h"

namespace swima::sim {

// The pond's own participant: tracker, clock, control, and the agents' commands.
struct PondPorts {
  PondPorts(const SimOptions& opt, uint32_t agent_count);
  dds::Participant participant;
  dds::Writer<dds::TrackerPose> tracker_writer;
  dds::Writer<dds::Clock> clock_writer;
  dds::Reader<dds::StepAck> ack_reader;
  dds::Reader<dds::SimControl> control_reader;
  CommandRouter commands;
  // made last, once every endpoint above exists: the pond as the ROS 2 node swima_pond on
  // ros_discovery_info (dds/ros_graph.h; under --secure too)
  std::optional<dds::RosNode> ros_node;
};

// Throws std::runtime_error when the firmware tick does not divide the physics step.
SimConfig MakeSimConfig(const mission::Mission& m, const SimOptions& opt);

// Each agent: its state, its body at its start pose, its own participant, its sensor's stream.
void AddAgents(const SimConfig& config, const std::vector<mission::StartPose>& poses,
               SimState& state);

// Lockstep: nothing may be published before the server listens (volatile topics). Throws
// std::runtime_error when no server matched within options.server_timeout_s.
void AwaitServerDiscovery(const SimConfig& config, const PondPorts& ports, const SimState& state,
                          const std::atomic<bool>& stop);

// Lockstep: the server's "ready" (StepAck of step 0) says its plan is made and it hears every
// agent; only then step 1 (a resumed run's server re-syncs instead: docs/resume.md). Throws
// std::runtime_error when none came within options.ready_timeout_s.
void AwaitServerReady(const SimConfig& config, PondPorts& ports, const std::atomic<bool>& stop);

}  // namespace swima::sim
