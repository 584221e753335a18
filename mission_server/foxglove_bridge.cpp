#include "foxglove_bridge.h"

#include <cmath>

#include "mission/serve_address.h"
#include "server.h"

namespace swima::server {
namespace {

// the recorder's topics, in its order (OnSample's index), then the scene and the camera
std::vector<foxglove::WsChannel> Channels(const std::vector<recorder::TopicDescription>& topics) {
  std::vector<foxglove::WsChannel> channels;
  for (const recorder::TopicDescription& t : topics)
    channels.push_back({t.ros_topic, "cdr", t.schema_name, "ros2msg", t.schema_ros2msg});
  for (foxglove::WsChannel& c : SceneChannels()) channels.push_back(std::move(c));
  return channels;
}

uint64_t SimTimeNs(double sim_time_s) {
  return sim_time_s > 0 ? static_cast<uint64_t>(std::llround(sim_time_s * 1e9)) : 0;
}

void Publish(foxglove::WsServer& server, std::size_t channel, double sim_time_s,
             const std::string& json) {
  server.Publish(channel, SimTimeNs(sim_time_s), reinterpret_cast<const uint8_t*>(json.data()),
                 json.size());
}

}  // namespace

std::optional<foxglove::WsServerOptions> FoxgloveServerOptions(const ServerOptions& opt) {
  if (opt.foxglove.empty() && opt.serve.empty()) return std::nullopt;
  mission::ServeAddress at;
  if (!opt.foxglove.empty()) {
    const auto asked = mission::ParseServeAddressOrOff(opt.foxglove);
    if (!asked) return std::nullopt;
    at = *asked;
  } else {  // next to the web UI
    at = mission::ParseServeAddress(opt.serve);
    if (at.port != 0) at.port = at.port == 65535 ? 0 : at.port + 1;
  }
  foxglove::WsServerOptions o;
  o.address = at.address;
  o.port = at.port;
  o.name = "swima-swarm mission server";
  return o;
}

FoxgloveBridge::FoxgloveBridge(const std::vector<recorder::TopicDescription>& topics,
                               const foxglove::WsServerOptions& options)
    : server_(options, Channels(topics)),
      scene_channel_(topics.size()),
      camera_channel_(topics.size() + 1) {
  server_.Start();
}

void FoxgloveBridge::PublishScene(const mission::Mission& m,
                                  const std::vector<AgentDisplay>& agents, double sim_time_s) {
  if (!server_.Subscribed(scene_channel_)) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_scene_ < kScenePeriod) return;
  last_scene_ = now;
  Publish(server_, scene_channel_, sim_time_s, SceneUpdateJson(m, agents, SimTimeNs(sim_time_s)));
}

void FoxgloveBridge::PublishImage(const std::vector<uint8_t>& image, const std::string& format,
                                  double sim_time_s) {
  if (!server_.Subscribed(camera_channel_)) return;
  Publish(server_, camera_channel_, sim_time_s,
          CompressedImageJson(image, format, SimTimeNs(sim_time_s)));
}

}  // namespace swima::server
