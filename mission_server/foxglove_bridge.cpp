#include "foxglove_bridge.h"

#include "server.h"
#include "swima/web/serve_address.h"

namespace swima::server {
namespace {

std::vector<foxglove::WsChannel> Channels(const std::vector<recorder::TopicDescription>& topics) {
  std::vector<foxglove::WsChannel> channels;
  for (const recorder::TopicDescription& t : topics)
    channels.push_back({t.ros_topic, "cdr", t.schema_name, "ros2msg", t.schema_ros2msg});
  return channels;
}

}  // namespace

std::optional<foxglove::WsServerOptions> FoxgloveServerOptions(const ServerOptions& opt) {
  if (opt.foxglove == "off" || (opt.foxglove.empty() && opt.serve.empty())) return std::nullopt;
  web::ServeAddress at;
  if (!opt.foxglove.empty()) {
    at = web::ParseServeAddress(opt.foxglove);
  } else {  // next to the web UI
    at = web::ParseServeAddress(opt.serve);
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
    : server_(options, Channels(topics)) {
  server_.Start();
}

}  // namespace swima::server
