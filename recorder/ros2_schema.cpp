#include "recorder/ros2_schema.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "idl/msg_definitions.h"

namespace swima::recorder {
namespace {

std::string_view Definition(std::string_view name) {
  for (const idl::MsgDefinition& d : idl::MsgDefinitions())
    if (d.package == kRosPackage && d.name == name) return d.text;
  throw std::invalid_argument(std::string(kRosPackage) + " has no message " + std::string(name));
}

// The swarm_msgs message types the fields of `text` name ("Pose", "swarm_msgs/Pose",
// "swarm_msgs/msg/Pose[]"), in field order; primitive types and constants are skipped.
std::vector<std::string> FieldTypes(std::string_view text) {
  static const std::set<std::string> kPrimitives = {
      "bool",   "byte",  "char",   "float32", "float64", "int8",   "uint8",  "int16",
      "uint16", "int32", "uint32", "int64",   "uint64",  "string", "wstring"};
  std::vector<std::string> out;
  std::istringstream lines{std::string(text)};
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type;
    if (!(words >> type)) continue;
    type = type.substr(0, type.find_first_of("[<"));  // arrays, bounded strings
    if (kPrimitives.count(type)) continue;
    const std::size_t slash = type.rfind('/');
    const std::string pkg =
        slash == std::string::npos ? kRosPackage : type.substr(0, type.find('/'));
    if (pkg != kRosPackage) continue;  // another package: not embedded here
    out.push_back(slash == std::string::npos ? type : type.substr(slash + 1));
  }
  return out;
}

}  // namespace

std::string RosTypeName(std::string_view dds) {
  const std::string prefix = std::string(kRosPackage) + "::msg::dds_::";
  if (dds.substr(0, prefix.size()) != prefix || dds.size() < prefix.size() + 2 || dds.back() != '_')
    throw std::invalid_argument("not a " + std::string(kRosPackage) +
                                " DDS type name: " + std::string(dds));
  return std::string(kRosPackage) + "/msg/" +
         std::string(dds.substr(prefix.size(), dds.size() - prefix.size() - 1));
}

std::string RosTopicName(const std::string& dds_topic) {
  return dds_topic.rfind("rt/", 0) == 0 ? dds_topic.substr(2) : "/" + dds_topic;
}

std::string Ros2MsgSchema(const std::string& ros_type_name) {
  const std::string prefix = std::string(kRosPackage) + "/msg/";
  if (ros_type_name.rfind(prefix, 0) != 0)
    throw std::invalid_argument("not a " + std::string(kRosPackage) + " type: " + ros_type_name);
  const std::string root = ros_type_name.substr(prefix.size());
  std::string schema(Definition(root));
  // each dependency once, breadth first, as rosbag2 writes them
  std::vector<std::string> queue = FieldTypes(schema), done = {root};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const std::string dep = queue[i];
    if (std::find(done.begin(), done.end(), dep) != done.end()) continue;
    done.push_back(dep);
    const std::string_view text = Definition(dep);
    if (!schema.empty() && schema.back() != '\n') schema += '\n';
    schema += std::string(80, '=') + "\nMSG: " + prefix + dep + "\n" + std::string(text);
    for (std::string& t : FieldTypes(text)) queue.push_back(std::move(t));
  }
  return schema;
}

}  // namespace swima::recorder
