// What the mission server talks through: its DDS entities (made first, so the pond's writers
// match while the survey plans) and what shows the run (renderer, frame writer, web UI; made
// after the plan). Built from the configuration alone (server_setup.cpp).
#pragma once

#include <memory>
#include <optional>

#include "dds/swima_dds.h"
#include "foxglove_bridge.h"
#include "recorder/recorder.h"
#include "server_state.h"
#include "swima/render/renderer.h"
#include "swima/web/ui_server.h"

namespace swima::server {

struct ServerDds {
  explicit ServerDds(const ServerConfig& cfg);

  dds::Participant participant;
  dds::Reader<dds::Clock> clock_reader;
  dds::Reader<dds::TrackerPose> tracker_reader;
  dds::Reader<dds::AgentTelemetry> telemetry_reader;
  dds::WriterLivelinessLog telemetry_liveliness;  // which agents' writers lapse (real time)
  dds::Reader<dds::PollutionSample> sample_reader;
  dds::Writer<dds::HeadingCommand> command_writer;
  dds::Writer<dds::StepAck> ack_writer;
  dds::Writer<dds::MissionStatus> status_writer;
  dds::Writer<dds::SimControl> control_writer;
  // every topic this process sees: into an MCAP file (`--record` / outputs.record) and to the
  // Foxglove server's clients; null: neither
  std::unique_ptr<recorder::Recorder> recorder;
};

struct ServerViews {
  // Adds the Foxglove server, if any, as a sink of `recorder` (made for it, then).
  ServerViews(const ServerConfig& cfg, const dds::Participant& participant,
              recorder::Recorder* recorder);

  std::unique_ptr<render::Renderer> renderer;  // null: the mission renders nothing
  dds::Writer<dds::Frame> frame_writer;
  std::unique_ptr<web::UiServer> ui;         // null: no --serve
  std::unique_ptr<FoxgloveBridge> foxglove;  // null: no Foxglove server
  // made last, once every endpoint of the participant exists: the server as the ROS 2 node
  // swima_mission_server on ros_discovery_info (dds/ros_graph.h; under --secure too)
  std::optional<dds::RosNode> ros_node;
};

}  // namespace swima::server
