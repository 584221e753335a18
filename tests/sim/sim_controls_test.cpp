// DecideSimControl (sim/sim_controls.h): what each SimControl sample asks the pond for.
#include "sim/sim_controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swima::sim {
namespace {

dds::SimControl Control(const char* command, double value = 0, uint32_t agent_id = 0) {
  dds::SimControl c{};
  c.command = const_cast<char*>(command);
  c.value = value;
  c.agent_id = agent_id;
  return c;
}

TEST(DecideSimControl, PauseResumeAndSpeedOnlyInRealTime) {
  EXPECT_EQ(DecideSimControl(Control("pause"), false, 4).action, SimControlAction::kPause);
  EXPECT_EQ(DecideSimControl(Control("resume"), false, 4).action, SimControlAction::kResume);
  const SimControlDecision speed = DecideSimControl(Control("speed", 8.0), false, 4);
  EXPECT_EQ(speed.action, SimControlAction::kSpeed);
  EXPECT_EQ(speed.realtime_factor, 8.0);
  // lockstep time is the server's
  EXPECT_EQ(DecideSimControl(Control("pause"), true, 4).action, SimControlAction::kRejected);
  EXPECT_EQ(DecideSimControl(Control("resume"), true, 4).action, SimControlAction::kRejected);
  EXPECT_EQ(DecideSimControl(Control("speed", 8.0), true, 4).action, SimControlAction::kRejected);
}

TEST(DecideSimControl, SpeedOutsideItsRangeIsRejected) {
  for (double v :
       {kMinRealtimeFactor / 2, kMaxRealtimeFactor * 2, 0.0, -1.0,
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e-300})
    EXPECT_EQ(DecideSimControl(Control("speed", v), false, 4).action, SimControlAction::kRejected)
        << v;
  EXPECT_EQ(DecideSimControl(Control("speed", kMinRealtimeFactor), false, 4).action,
            SimControlAction::kSpeed);
  EXPECT_EQ(DecideSimControl(Control("speed", kMaxRealtimeFactor), false, 4).action,
            SimControlAction::kSpeed);
}

TEST(DecideSimControl, EndInEitherMode) {
  EXPECT_EQ(DecideSimControl(Control("end"), true, 4).action, SimControlAction::kEnd);
  EXPECT_EQ(DecideSimControl(Control("end"), false, 4).action, SimControlAction::kEnd);
}

TEST(DecideSimControl, KillNamesAnAgentOfThisPond) {
  const SimControlDecision kill = DecideSimControl(Control("kill", 0, 3), true, 4);
  EXPECT_EQ(kill.action, SimControlAction::kKill);
  EXPECT_EQ(kill.agent_id, 3u);
  EXPECT_EQ(DecideSimControl(Control("kill", 0, 4), true, 4).action, SimControlAction::kRejected);
}

TEST(DecideSimControl, UnknownOrNullCommandIsRejected) {
  EXPECT_EQ(DecideSimControl(Control("explode"), false, 4).action, SimControlAction::kRejected);
  EXPECT_EQ(DecideSimControl(Control(""), false, 4).action, SimControlAction::kRejected);
  dds::SimControl null_command{};
  null_command.command = nullptr;
  EXPECT_EQ(DecideSimControl(null_command, false, 4).action, SimControlAction::kRejected);
}

}  // namespace
}  // namespace swima::sim
