#include "swima/web/ui_command.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace swima::web {

namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& problem) {
  throw std::invalid_argument(problem);
}

const json& Field(const json& body, const char* name, const std::string& command,
                  const char* meaning) {
  const auto it = body.find(name);
  if (it == body.end()) {
    Fail("command '" + command + "' needs field '" + name + "' (" + meaning + ")");
  }
  return *it;
}

}  // namespace

UiCommand ParseUiCommand(const std::string& body) {
  json parsed;
  try {
    parsed = json::parse(body);
  } catch (const json::exception& e) {
    // e.what() names the byte position and what the parser expected there; a number too
    // large for a double (1e309) is an out_of_range, not a parse_error (found by fuzzing)
    Fail(std::string("body is not valid JSON: ") + e.what());
  }
  if (!parsed.is_object())
    Fail("body must be a JSON object, got " + std::string(parsed.type_name()));

  for (const auto& [key, _] : parsed.items()) {
    if (key != "command" && key != "agent_id" && key != "value") {
      Fail("unknown field '" + key + "' (expected command, agent_id, value)");
    }
  }
  const auto command_it = parsed.find("command");
  if (command_it == parsed.end()) Fail("missing field 'command' (pause, resume, speed or kill)");
  if (!command_it->is_string()) {
    Fail("field 'command' must be a string, got " + std::string(command_it->type_name()));
  }

  UiCommand out;
  out.command = command_it->get<std::string>();
  if (out.command == "pause" || out.command == "resume") return out;

  if (out.command == "speed") {
    const json& value = Field(parsed, "value", out.command, "the real-time factor");
    if (!value.is_number()) {
      Fail("field 'value' must be a number, got " + std::string(value.type_name()));
    }
    out.value = value.get<double>();
    if (!std::isfinite(out.value) || out.value < mission::kMinRealtimeFactor ||
        out.value > mission::kMaxRealtimeFactor) {
      Fail("field 'value' (real-time factor) must be between " +
           json(mission::kMinRealtimeFactor).dump() + " and " +
           json(mission::kMaxRealtimeFactor).dump() + ", got " + value.dump());
    }
    return out;
  }

  if (out.command == "kill") {
    const json& id = Field(parsed, "agent_id", out.command, "the agent to stop");
    if (id.is_number_unsigned()) {
      const auto raw = id.get<std::uint64_t>();
      if (raw <= std::numeric_limits<std::uint32_t>::max()) {
        out.agent_id = static_cast<std::uint32_t>(raw);
        return out;
      }
    }
    Fail("field 'agent_id' must be an integer in 0..4294967295, got " + id.dump());
  }

  Fail("unknown command '" + out.command + "' (expected pause, resume, speed or kill)");
}

json UiLimits() {
  return {{"realtime_factor",
           {{"min", mission::kMinRealtimeFactor}, {"max", mission::kMaxRealtimeFactor}}}};
}

}  // namespace swima::web
