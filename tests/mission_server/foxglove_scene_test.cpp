// The server's own Foxglove channels (mission_server/foxglove_scene.h): what the 3D and Image
// panels read from them.
#include "mission_server/foxglove_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace swima::server {
namespace {

mission::Mission SquarePond() {
  mission::Mission m;
  m.pond.boundary = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  m.pond.obstacles.push_back({"rock", {{1, 0.4}, {1.2, 0.4}, {1.1, 0.6}}});
  return m;
}

TEST(FoxgloveScene, ChannelsUseFoxgloveSchemaNamesInJson) {
  const auto channels = SceneChannels();
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0].topic, kSceneTopic);
  EXPECT_EQ(channels[0].schema_name, "foxglove.SceneUpdate");
  EXPECT_EQ(channels[1].schema_name, "foxglove.CompressedImage");
  for (const auto& c : channels) {
    EXPECT_EQ(c.encoding, "json");
    EXPECT_EQ(c.schema_encoding, "jsonschema");
    EXPECT_FALSE(nlohmann::json::parse(c.schema, nullptr, false).is_discarded()) << c.topic;
  }
}

TEST(FoxgloveScene, PondAndEachSeenAgentAsAnArrowAlongItsHeading) {
  std::vector<AgentDisplay> agents(3);
  agents[0].seen = true;
  agents[0].x_m = 1.0;
  agents[0].y_m = 0.5;
  agents[0].psi_rad = M_PI / 2;  // facing +y
  agents[2].seen = true;
  agents[2].firmware_state = AgentHealth::kBrownedOut;
  const auto j = nlohmann::json::parse(SceneUpdateJson(SquarePond(), agents, 12'500'000'000u));
  const auto& e = j["entities"];
  ASSERT_EQ(e.size(), 3u);  // pond, agent_0, agent_2 (agent 1 has no pose)
  EXPECT_EQ(e[0]["id"], "pond");
  ASSERT_EQ(e[0]["lines"].size(), 2u);               // boundary and the rock
  EXPECT_EQ(e[0]["lines"][0]["points"].size(), 5u);  // closed: the first point again
  EXPECT_EQ(e[1]["id"], "agent_0");
  EXPECT_EQ(e[2]["id"], "agent_2");
  EXPECT_EQ(e[1]["timestamp"]["sec"], 12);
  EXPECT_EQ(e[1]["timestamp"]["nsec"], 500'000'000);
  EXPECT_EQ(e[1]["frame_id"], "pond");
  const auto& pose = e[1]["arrows"][0]["pose"];
  // the arrow's tail is half a body length behind the centre
  EXPECT_NEAR(pose["position"]["x"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(pose["position"]["y"].get<double>(), 0.5 - 0.02, 1e-12);
  EXPECT_NEAR(pose["orientation"]["z"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(pose["orientation"]["w"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(e[1]["texts"][0]["text"], "0");
  EXPECT_NE(e[1]["arrows"][0]["color"], e[2]["arrows"][0]["color"]);  // running vs browned out
}

TEST(FoxgloveScene, CompressedImageCarriesTheBytesInBase64) {
  const auto j =
      nlohmann::json::parse(CompressedImageJson({0xff, 0xd8, 0xff, 0xe0}, "jpeg", 1'000'000'001u));
  EXPECT_EQ(j["data"], "/9j/4A==");
  EXPECT_EQ(j["format"], "jpeg");
  EXPECT_EQ(j["timestamp"]["sec"], 1);
  EXPECT_EQ(j["timestamp"]["nsec"], 1);
}

}  // namespace
}  // namespace swima::server
