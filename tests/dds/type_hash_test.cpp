// dds/type_hash against hashes ROS 2 itself published (tests/dds/rosidl_vectors/README.md), and
// the hashes of the project's own types, computed from idl/*/msg/*.msg.
#include "dds/type_hash.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "dds/topic_traits.h"
#include "idl/rmw_dds_common.h"

namespace swima::dds {
namespace {

namespace fs = std::filesystem;

// "pkg/msg/Name" -> the text of <dir>/pkg/msg/Name.msg, kept for the test's lifetime.
MsgTextLookup FilesUnder(const fs::path& dir) {
  auto texts = std::make_shared<std::map<std::string, std::string>>();
  return [dir, texts](const std::string& type_name) -> std::string_view {
    auto it = texts->find(type_name);
    if (it == texts->end()) {
      std::ifstream in(dir / (type_name + ".msg"));
      if (!in) throw std::invalid_argument("no .msg for " + type_name);
      std::stringstream text;
      text << in.rdbuf();
      it = texts->emplace(type_name, text.str()).first;
    }
    return it->second;
  };
}

const fs::path kVectors = fs::path(SWIMA_SOURCE_DIR) / "tests/dds/rosidl_vectors";

std::string HashOf(const std::string& type_name, const fs::path& dir = kVectors) {
  return Rihs01TypeHash(DescribeRosType(type_name, FilesUnder(dir)));
}

// rosidl_runtime_c/src/type_description/*__description.c: constants and a default value
// (FieldType), bounded strings, a nested type, nested sequences and a type referencing three.
TEST(Rihs01TypeHash, MatchesRosidlsTypeDescriptionInterfaces) {
  const std::map<std::string, std::string> expected = {
      {"FieldType", "RIHS01_a70b6dd919645a03a3586f7f821defbc886ea3e531a1d95cc0f380a3973ccaa6"},
      {"KeyValue", "RIHS01_274fe56bf14f33c7512e34c646a37579ee36779f745f049a9760763e817f0c42"},
      {"TypeSource", "RIHS01_faeaec7596c04ecf5b6e99ad225e4c7cbb997ad5435f793526fb3984d011aae5"},
      {"Field", "RIHS01_c0b01379cd4226281285ccaf6be46653968f855f7c5e41614ff5d7a854efef7c"},
      {"IndividualTypeDescription",
       "RIHS01_55c827d86c3c141bdd318fe6c22e11190e4d3b37c8f4f9751a084aa05ce96560"},
      {"TypeDescription",
       "RIHS01_739f2508c9fa3a6f330913ff5b9d25fb74159a077da71e1087f51a60c12a080b"}};
  for (const auto& [name, hash] : expected)
    EXPECT_EQ(HashOf("type_description_interfaces/msg/" + name), hash) << name;
}

// std_msgs/String (the brief's vector), sensor_msgs/Image (uint8[] like swarm_msgs/Frame,
// another package's nested type, indented comment lines), Float64MultiArray (float64[] and a
// sequence of nested types two levels down).
TEST(Rihs01TypeHash, MatchesTheHashesRos2Announces) {
  EXPECT_EQ(HashOf("std_msgs/msg/String"),
            "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18");
  EXPECT_EQ(HashOf("sensor_msgs/msg/Image"),
            "RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47");
  EXPECT_EQ(HashOf("std_msgs/msg/Float64MultiArray"),
            "RIHS01_1025ddc6b9552d191f89ef1a8d2f60f3d373e28b283d8891ddcc974e8c55397f");
}

// The copies in idl/rmw_dds_common/msg/ (char[16] is uint8[16]; string<=256) hash as rosidl's
// generated participant_entities_info__description.c says; so does the DDS type of idl/.
TEST(Rihs01TypeHash, MatchesRmwDdsCommonsParticipantEntitiesInfo) {
  const fs::path idl = fs::path(SWIMA_SOURCE_DIR) / "idl";
  EXPECT_EQ(HashOf("rmw_dds_common/msg/Gid", idl),
            "RIHS01_ab6f21cfbb0a6dbb837161e1110c2051a2850ed9f9c53944d7115d9bcebedf71");
  EXPECT_EQ(HashOf("rmw_dds_common/msg/NodeEntitiesInfo", idl),
            "RIHS01_8ffef65ee2d088c63b1e8fcd31e800ba9fc8dbe0ee15ca60d1676de5218087a7");
  const std::string expected =
      "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e";
  EXPECT_EQ(HashOf("rmw_dds_common/msg/ParticipantEntitiesInfo", idl), expected);
  EXPECT_EQ(TypeHashOfDdsType(rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc.m_typename),
            expected);
}

TEST(TypeHashJson, IsPythonsJsonDumpsWithoutDefaultValues) {
  const RosTypeDescription d =
      DescribeRosType("pkg/msg/A", [](const std::string& name) -> std::string_view {
        if (name == "pkg/msg/A")
          return "# c\nuint8 K = 1\nB[<=3] b\nstring<=5 s \"x\"\nchar[2] c\n";
        if (name == "pkg/msg/B") return "";
        throw std::invalid_argument(name);
      });
  EXPECT_EQ(
      TypeHashJson(d),
      "{\"type_description\": {\"type_name\": \"pkg/msg/A\", \"fields\": ["
      "{\"name\": \"b\", \"type\": {\"type_id\": 97, \"capacity\": 3, \"string_capacity\": 0, "
      "\"nested_type_name\": \"pkg/msg/B\"}}, "
      "{\"name\": \"s\", \"type\": {\"type_id\": 21, \"capacity\": 0, \"string_capacity\": 5, "
      "\"nested_type_name\": \"\"}}, "
      "{\"name\": \"c\", \"type\": {\"type_id\": 51, \"capacity\": 2, \"string_capacity\": 0, "
      "\"nested_type_name\": \"\"}}]}, "
      "\"referenced_type_descriptions\": [{\"type_name\": \"pkg/msg/B\", \"fields\": ["
      "{\"name\": \"structure_needs_at_least_one_member\", \"type\": {\"type_id\": 3, "
      "\"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}]}");
}

TEST(ParseMsgFields, RejectsWhatRosidlRejects) {
  EXPECT_THROW(ParseMsgFields("p/msg/A", "uint8"), std::invalid_argument);
  EXPECT_THROW(ParseMsgFields("p/msg/A", "uint8[0] a"), std::invalid_argument);
  EXPECT_THROW(ParseMsgFields("p/msg/A", "string<=x a"), std::invalid_argument);
  EXPECT_THROW(ParseMsgFields("p/msg/A", "a/b/C c"), std::invalid_argument);
  EXPECT_THROW(ParseMsgFields("p/msg/A", "time t"), std::invalid_argument);
}

TEST(RosTypeNameOf, MapsRosidlDdsNames) {
  EXPECT_EQ(RosTypeNameOf("swarm_msgs::msg::dds_::AgentTelemetry_"),
            "swarm_msgs/msg/AgentTelemetry");
  EXPECT_EQ(RosTypeNameOf("swarm_msgs::msg::dds_::AgentTelemetry"), "");
  EXPECT_EQ(RosTypeNameOf("swarm_msgs::srv::dds_::X_"), "");
  EXPECT_EQ(RosTypeNameOf("DDS::ParticipantBuiltinTopicData"), "");
}

// Every topic type has a hash from its .msg (none pasted by hand), and they all differ.
TEST(TypeHashOfDdsType, EveryTopicTypeHasItsOwn) {
  std::set<std::string> hashes;
  std::apply(
      [&](auto... t) {
        for (const char* name : {TypeName<decltype(t)>()...}) {
          const std::string& hash = TypeHashOfDdsType(name);
          EXPECT_EQ(hash.size(), 7u + 64u) << name;
          EXPECT_EQ(hash.rfind("RIHS01_", 0), 0u) << name;
          EXPECT_EQ(TypeHashUserData(name), "typehash=" + hash + ";");
          hashes.insert(hash);
        }
      },
      AllTopicTypes{});
  EXPECT_EQ(hashes.size(), std::tuple_size_v<AllTopicTypes>);
  EXPECT_EQ(TypeHashOfDdsType("nope::msg::dds_::Nope_"), "");
  EXPECT_EQ(TypeHashUserData("nope::msg::dds_::Nope_"), "");
}

}  // namespace
}  // namespace swima::dds
