#include "swima/web/ui_command.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace swima::web {
namespace {

std::string ErrorOf(const std::string& body, const std::optional<ReplaySpan>& replay = {}) {
  try {
    (void)ParseUiCommand(body, replay);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UiCommand, PauseAndResumeNeedNoFields) {
  EXPECT_EQ(ParseUiCommand(R"({"command": "pause"})").command, "pause");
  const UiCommand resume = ParseUiCommand(R"({"command": "resume", "agent_id": 4, "value": 9})");
  EXPECT_EQ(resume.command, "resume");
  EXPECT_EQ(resume.agent_id, 0u);  // unused fields are not passed on
  EXPECT_EQ(resume.value, 0.0);
}

TEST(UiCommand, SpeedCarriesTheRealTimeFactor) {
  const UiCommand c = ParseUiCommand(R"({"command": "speed", "value": 2.5})");
  EXPECT_EQ(c.command, "speed");
  EXPECT_DOUBLE_EQ(c.value, 2.5);
  EXPECT_DOUBLE_EQ(ParseUiCommand(R"({"command": "speed", "value": 3})").value, 3.0);
}

// issue #17 item 7: 1e-300 was accepted (and shown on the page) while the pond refused it.
TEST(UiCommand, SpeedOutsideThePondsRangeIsRefused) {
  for (const char* value : {"1e-300", "0.0009", "1000001", "1e308"}) {
    const std::string error =
        ErrorOf(std::string(R"({"command": "speed", "value": )") + value + "}");
    EXPECT_NE(error.find("must be between 0.001 and 1000000"), std::string::npos)
        << value << ": " << error;
  }
  // the ends of the range are speeds
  EXPECT_DOUBLE_EQ(ParseUiCommand(R"({"command": "speed", "value": 0.001})").value,
                   mission::kMinRealtimeFactor);
  EXPECT_DOUBLE_EQ(ParseUiCommand(R"({"command": "speed", "value": 1e6})").value,
                   mission::kMaxRealtimeFactor);
}

TEST(UiCommand, LimitsAreTheRangeTheParserChecks) {
  const nlohmann::json limits = UiLimits();
  EXPECT_EQ(limits.at("realtime_factor").at("min").get<double>(), mission::kMinRealtimeFactor);
  EXPECT_EQ(limits.at("realtime_factor").at("max").get<double>(), mission::kMaxRealtimeFactor);
}

TEST(UiCommand, KillCarriesTheAgent) {
  const UiCommand c = ParseUiCommand(R"({"command": "kill", "agent_id": 4294967295})");
  EXPECT_EQ(c.command, "kill");
  EXPECT_EQ(c.agent_id, 4294967295u);
}

TEST(UiCommand, ErrorsNameTheProblem) {
  EXPECT_NE(ErrorOf("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]").find("JSON object"), std::string::npos);
  EXPECT_NE(ErrorOf("{}").find("missing field 'command'"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": 3})").find("'command' must be a string"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "jump"})").find("unknown command 'jump'"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "pause", "agentid": 1})").find("unknown field 'agentid'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "speed"})").find("needs field 'value'"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "speed", "value": "2"})").find("must be a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "speed", "value": 0})").find("must be between"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "speed", "value": -1.5})").find("must be between"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"command": "kill"})").find("needs field 'agent_id'"), std::string::npos);
  for (const char* id : {"-1", "1.5", "\"3\"", "4294967296", "null"}) {
    EXPECT_NE(ErrorOf(std::string(R"({"command": "kill", "agent_id": )") + id + "}")
                  .find("'agent_id' must be an integer"),
              std::string::npos)
        << id;
  }
}

// A replay (swarm replay --serve) seeks within its recording's span, and cannot kill.
TEST(UiCommand, SeekIsAReplaysWithinItsSpan) {
  const ReplaySpan span{0.1, 30.0};
  const UiCommand c = ParseUiCommand(R"({"command": "seek", "value": 12.5})", span);
  EXPECT_EQ(c.command, "seek");
  EXPECT_DOUBLE_EQ(c.value, 12.5);
  EXPECT_DOUBLE_EQ(ParseUiCommand(R"({"command": "seek", "value": 0.1})", span).value, 0.1);
  EXPECT_DOUBLE_EQ(ParseUiCommand(R"({"command": "seek", "value": 30})", span).value, 30.0);
  EXPECT_EQ(ParseUiCommand(R"({"command": "pause"})", span).command, "pause");
  EXPECT_EQ(ParseUiCommand(R"({"command": "speed", "value": 4})", span).command, "speed");
}

TEST(UiCommand, SeekErrorsNameTheProblem) {
  const ReplaySpan span{0.1, 30.0};
  const auto error = [&](const std::string& body) { return ErrorOf(body, span); };
  for (const char* value : {"30.01", "0.05", "-1", "1e308", "1e400"}) {
    const std::string e = error(std::string(R"({"command": "seek", "value": )") + value + "}");
    EXPECT_TRUE(e.find("within the recording's 0.1 .. 30.0 s") != std::string::npos ||
                e.find("not valid JSON") != std::string::npos)  // 1e400: not a double
        << value << ": " << e;
  }
  EXPECT_NE(error(R"({"command": "seek", "value": 31})").find("got 31"), std::string::npos);
  EXPECT_NE(error(R"({"command": "seek"})").find("needs field 'value' (the simulated time"),
            std::string::npos);
  for (const char* value : {"\"12\"", "null", "true", "[1]", "{}"})
    EXPECT_NE(error(std::string(R"({"command": "seek", "value": )") + value + "}")
                  .find("'value' (seek time, s) must be a number"),
              std::string::npos)
        << value;
  EXPECT_NE(error(R"({"command": "kill", "agent_id": 1})").find("replay"), std::string::npos);
  EXPECT_NE(error(R"({"command": "jump"})").find("expected pause, resume, speed or seek"),
            std::string::npos);
  // a live run has nothing to seek in
  EXPECT_NE(ErrorOf(R"({"command": "seek", "value": 1})").find("is for a replay"),
            std::string::npos);
}

TEST(UiCommand, LimitsNameAReplaysSpan) {
  EXPECT_FALSE(UiLimits().contains("replay"));
  const nlohmann::json limits = UiLimits(ReplaySpan{0.1, 30.0});
  EXPECT_EQ(limits.at("replay").at("start_s").get<double>(), 0.1);
  EXPECT_EQ(limits.at("replay").at("end_s").get<double>(), 30.0);
  EXPECT_EQ(limits.at("realtime_factor"), UiLimits().at("realtime_factor"));
}

}  // namespace
}  // namespace swima::web
