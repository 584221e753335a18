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

UiCommand ParseUiCommand(const std::string& body, const std::optional<ReplaySpan>& replay) {
  const char* const expected =
      replay ? "pause, resume, speed or seek" : "pause, resume, speed or kill";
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
  if (command_it == parsed.end()) Fail(std::string("missing field 'command' (") + expected + ")");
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

  if (out.command == "seek") {
    if (!replay) Fail("command 'seek' is for a replay (swarm replay --serve), not a live run");
    const json& value = Field(parsed, "value", out.command, "the simulated time to show, s");
    if (!value.is_number()) {
      const bool show = value.is_string() || value.is_boolean();  // what was sent instead
      Fail("field 'value' (seek time, s) must be a number, got " + std::string(value.type_name()) +
           (show ? " " + value.dump() : ""));
    }
    out.value = value.get<double>();
    if (!std::isfinite(out.value) || out.value < replay->start_s || out.value > replay->end_s) {
      Fail("field 'value' (seek time) must be within the recording's " +
           json(replay->start_s).dump() + " .. " + json(replay->end_s).dump() + " s, got " +
           value.dump());
    }
    return out;
  }

  if (out.command == "kill") {
    if (replay) Fail("command 'kill' cannot change a recorded run (this is a replay)");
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

  Fail("unknown command '" + out.command + "' (expected " + expected + ")");
}

json UiLimits(const std::optional<ReplaySpan>& replay) {
  json limits = {{"realtime_factor",
                  {{"min", mission::kMinRealtimeFactor}, {"max", mission::kMaxRealtimeFactor}}}};
  if (replay) limits["replay"] = {{"start_s", replay->start_s}, {"end_s", replay->end_s}};
  return limits;
}

}  // namespace swima::web
