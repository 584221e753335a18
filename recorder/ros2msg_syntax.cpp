#include "recorder/ros2msg_syntax.h"

#include <regex>
#include <sstream>

namespace swima::recorder {
namespace {

// rosidl_adapter/parser.py: a type is [pkg/]Name or a primitive, strings may be bounded
// (string<=N), arrays unbounded [], fixed [N] or bounded [<=N]; field names are lower case,
// constant names upper case.
const std::regex kType(
    R"(([A-Za-z][A-Za-z0-9_]*/)*[A-Za-z][A-Za-z0-9_]*(<=[0-9]+)?(\[(<=)?[0-9]*\])?)");
const std::regex kField(R"(([^ \t]+)[ \t]+([a-z][a-z0-9_]*)([ \t]+.+)?)");
const std::regex kConstant(R"(([^ \t]+)[ \t]+([A-Z][A-Z0-9_]*)[ \t]*=.*)");
// a default value: a string's is any text, an array's [a, b, ...], a number's or bool's a literal
const std::regex kScalarDefault(R"([-+]?[0-9.]+([eE][-+]?[0-9]+)?|true|false|True|False)");
const std::regex kArrayDefault(R"(\[.*\])");
const std::regex kMsgLine(R"(MSG: [A-Za-z][A-Za-z0-9_]*(/msg)?/[A-Za-z][A-Za-z0-9_]*)");

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

std::optional<std::string> Ros2MsgSyntaxError(const std::string& schema) {
  std::istringstream lines(schema);
  bool expect_msg_line = false;
  int number = 0;
  for (std::string raw; std::getline(lines, raw);) {
    ++number;
    const std::string line = Trim(raw);
    const auto fail = [&](const std::string& why) {
      return "line " + std::to_string(number) + ": '" + line.substr(0, 60) + "': " + why;
    };
    if (line == std::string(80, '=')) {
      expect_msg_line = true;
      continue;
    }
    if (expect_msg_line) {
      if (line.empty()) continue;
      if (!std::regex_match(line, kMsgLine))
        return fail("a separator line must be followed by 'MSG: pkg/msg/Type'");
      expect_msg_line = false;
      continue;
    }
    const std::string code = Trim(line.substr(0, line.find('#')));
    if (code.empty()) continue;
    std::smatch m;
    const bool constant = std::regex_match(code, m, kConstant);
    if (!constant && !std::regex_match(code, m, kField))
      return fail("not a field (type name [default]) or a constant (type NAME=value)");
    const std::string type = m[1].str();
    if (!std::regex_match(type, kType)) return fail("'" + type + "' is not a type");
    const std::string value = constant ? "" : Trim(m[3].str());
    const bool text = type.rfind("string", 0) == 0 || type.rfind("wstring", 0) == 0;
    if (!value.empty() && !text &&
        !std::regex_match(value, type.back() == ']' ? kArrayDefault : kScalarDefault))
      return fail("'" + value + "' is not a default value of " + type);
  }
  if (expect_msg_line)
    return "line " + std::to_string(number) + ": a separator line ends the schema";
  return std::nullopt;
}

}  // namespace swima::recorder
