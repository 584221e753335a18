#include "recorder/ros2_schema.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dds/topic_traits.h"
#include "gtest/gtest.h"
#include "idl/msg_definitions.h"

namespace swima::recorder {
namespace {

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(RosTypeName, FromTheDdsTypeName) {
  EXPECT_EQ(RosTypeName(dds::TypeName<dds::AgentTelemetry>()), "swarm_msgs/msg/AgentTelemetry");
  EXPECT_EQ(RosTypeName("swarm_msgs::msg::dds_::Clock_"), "swarm_msgs/msg/Clock");
  EXPECT_THROW(RosTypeName("std_msgs::msg::dds_::String_"), std::invalid_argument);
  EXPECT_THROW(RosTypeName("swarm_msgs::msg::dds_::Clock"), std::invalid_argument);
}

// The schemas are the package's .msg files byte for byte (embedded at build time), one per
// file; swarm_msgs' messages use no other message type, so no dependency section follows.
TEST(Ros2MsgSchema, IsTheMsgFileOfThePackage) {
  const std::filesystem::path dir = std::filesystem::path(SWIMA_SOURCE_DIR) / "idl/swarm_msgs/msg";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".msg") continue;
    ++files;
    const std::string type = "swarm_msgs/msg/" + entry.path().stem().string();
    const std::string schema = Ros2MsgSchema(type);
    EXPECT_EQ(schema, ReadFile(entry.path())) << type;
    EXPECT_EQ(schema.find("MSG: "), std::string::npos) << type;
  }
  std::size_t embedded = 0;
  for (const idl::MsgDefinition& d : idl::MsgDefinitions()) embedded += d.package == kRosPackage;
  EXPECT_EQ(files, embedded);
  EXPECT_EQ(files, 9u);
}

TEST(Ros2MsgSchema, EveryTopicTypeHasOne) {
  std::apply([](auto... t) { (Ros2MsgSchema(RosTypeName(dds::TypeName<decltype(t)>())), ...); },
             dds::AllTopicTypes{});
  EXPECT_THROW(Ros2MsgSchema("swarm_msgs/msg/Nope"), std::invalid_argument);
  EXPECT_THROW(Ros2MsgSchema("std_msgs/msg/String"), std::invalid_argument);
}

}  // namespace
}  // namespace swima::recorder
