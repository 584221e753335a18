// The mission server's Foxglove WebSocket server: every topic the recorder takes (recorder/),
// advertised as a ROS 2 channel (encoding "cdr", schema swarm_msgs/msg/X in ros2msg, the same
// text the MCAP file embeds) and handed to the subscribed clients as the CDR bytes on the wire,
// stamped with the simulated time; the time capability's clock is the simulated time too. Then
// the server's own two channels (foxglove_scene.h): the 3D scene of the tracked agents and the
// rendered frames, built only while a client is subscribed to them.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foxglove_scene.h"
#include "recorder/sample_sink.h"
#include "swima/foxglove/ws_server.h"

namespace swima::server {

struct ServerOptions;

// Where the Foxglove server listens for these options (ServerOptions::foxglove); none: off.
// Throws std::invalid_argument for a malformed address.
std::optional<foxglove::WsServerOptions> FoxgloveServerOptions(const ServerOptions& opt);

class FoxgloveBridge final : public recorder::SampleSink {
 public:
  // Starts listening; throws std::runtime_error if it cannot.
  FoxgloveBridge(const std::vector<recorder::TopicDescription>& topics,
                 const foxglove::WsServerOptions& options);
  void OnTime(uint64_t sim_time_ns) override { server_.PublishTime(sim_time_ns); }
  void OnSample(std::size_t topic_index, uint64_t sim_time_ns,
                const std::vector<uint8_t>& cdr) override {
    server_.Publish(topic_index, sim_time_ns, cdr.data(), cdr.size());
  }
  // The scene of the step at `sim_time_s`, at most every kScenePeriod of wall time.
  void PublishScene(const mission::Mission& m, const std::vector<AgentDisplay>& agents,
                    double sim_time_s);
  // A rendered frame, "jpeg" or "png".
  void PublishImage(const std::vector<uint8_t>& image, const std::string& format,
                    double sim_time_s);
  static constexpr std::chrono::milliseconds kScenePeriod{100};  // a 10 Hz view is smooth

  std::string Url() const { return server_.Url(); }
  foxglove::WsServerStats Stats() const { return server_.Stats(); }

 private:
  foxglove::WsServer server_;
  std::size_t scene_channel_, camera_channel_;
  std::chrono::steady_clock::time_point last_scene_{};
};

}  // namespace swima::server
