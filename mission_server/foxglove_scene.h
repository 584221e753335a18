// The mission server's own Foxglove channels, as JSON under Foxglove's well-known schema names
// so its panels show them without a plugin: /swarm/scene (foxglove.SceneUpdate, for the 3D
// panel: the pond's boundary and obstacles as line strips in frame "pond", and each tracked
// agent as an arrow along its heading, colored by firmware state, with its id) and
// /swarm/camera (foxglove.CompressedImage, for the Image panel: the rendered frame as sent on
// rt/swarm/frame). Bytes fields are base64, as Foxglove's JSON encoding wants them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frame_builder.h"
#include "mission/mission.h"
#include "swima/foxglove/ws_server.h"

namespace swima::server {

inline constexpr const char* kSceneTopic = "/swarm/scene";
inline constexpr const char* kCameraTopic = "/swarm/camera";

// The two channels (encoding "json", schemaEncoding "jsonschema"), scene first.
std::vector<foxglove::WsChannel> SceneChannels();

// The scene at `sim_time_ns`: one entity "pond" (boundary and obstacles), one "agent_<id>" per
// agent the server has a pose of.
std::string SceneUpdateJson(const mission::Mission& m, const std::vector<AgentDisplay>& agents,
                            uint64_t sim_time_ns);

// One rendered frame; `format` is "jpeg" or "png".
std::string CompressedImageJson(const std::vector<uint8_t>& image, const std::string& format,
                                uint64_t sim_time_ns);

}  // namespace swima::server
