// The mission server's Foxglove WebSocket server: every topic the recorder takes (recorder/),
// advertised as a ROS 2 channel (encoding "cdr", schema swarm_msgs/msg/X in ros2msg, the same
// text the MCAP file embeds) and handed to the subscribed clients as the CDR bytes on the wire,
// stamped with the simulated time; the time capability's clock is the simulated time too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
  std::string Url() const { return server_.Url(); }
  foxglove::WsServerStats Stats() const { return server_.Stats(); }

 private:
  foxglove::WsServer server_;
};

}  // namespace swima::server
