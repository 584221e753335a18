// Ros2MsgSyntaxError: every schema the recorder writes parses; lines that are no field,
// constant, comment or separator are named by their line number.
#include "recorder/ros2msg_syntax.h"

#include <gtest/gtest.h>

#include <string>

#include "idl/msg_definitions.h"
#include "recorder/ros2_schema.h"

namespace swima::recorder {
namespace {

TEST(Ros2MsgSyntax, EverySchemaTheRecorderWritesParses) {
  for (const idl::MsgDefinition& d : idl::MsgDefinitions()) {
    if (d.package != kRosPackage) continue;
    const std::string schema = Ros2MsgSchema("swarm_msgs/msg/" + std::string(d.name));
    EXPECT_EQ(Ros2MsgSyntaxError(schema), std::nullopt) << d.name;
  }
}

TEST(Ros2MsgSyntax, AcceptsTheMsgGrammar) {
  EXPECT_EQ(Ros2MsgSyntaxError("# c\n\nuint8 A_B=3\nstring<=8 name \"x\"\nfloat64[] xs\n"
                               "swarm_msgs/Pose[<=4] poses  # trailing\n" +
                               std::string(80, '=') + "\nMSG: swarm_msgs/msg/Pose\nfloat64 x\n"),
            std::nullopt);
}

TEST(Ros2MsgSyntax, NamesTheFirstBadLine) {
  EXPECT_EQ(Ros2MsgSyntaxError("uint32 id\nfloat64 x y z w\n").value_or("").rfind("line 2:", 0),
            0u);
  EXPECT_NE(Ros2MsgSyntaxError("uint32\n"), std::nullopt);         // no name
  EXPECT_NE(Ros2MsgSyntaxError("uint32 Id\n"), std::nullopt);      // field name case
  EXPECT_NE(Ros2MsgSyntaxError("3bad x\n"), std::nullopt);         // type
  EXPECT_NE(Ros2MsgSyntaxError("float64[x] xs\n"), std::nullopt);  // array bound
  EXPECT_NE(Ros2MsgSyntaxError(std::string(80, '=') + "\nuint8 x\n"), std::nullopt);  // no MSG:
  EXPECT_NE(Ros2MsgSyntaxError("uint8 x\n" + std::string(80, '=') + "\n"), std::nullopt);
}

}  // namespace
}  // namespace swima::recorder
