// A check that a ros2msg schema (MCAP's well-known encoding: .msg text, dependent types after
// lines of 80 '=' and "MSG: pkg/msg/Type") is made of lines ROS 2's .msg grammar allows:
// fields "type name [default]", constants "type NAME=value", comments and blank lines.
#pragma once

#include <optional>
#include <string>

namespace swima::recorder {

// "line 3: 'float64 x y z': not a field (type name [default]) or constant (type NAME=value)"
// for the first line that does not parse; nothing if every line does.
std::optional<std::string> Ros2MsgSyntaxError(const std::string& schema);

}  // namespace swima::recorder
