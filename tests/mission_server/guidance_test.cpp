// The server's frame conversion (mission_server/guidance.h): the pond frame (tracker) against
// each agent's firmware boot frame.
#include "mission_server/guidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swima::server {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FrameOffset, FirstSampleIsTakenWhole) {
  GuidanceState g;
  UpdateFrameOffset(g, 1.0, 0.25);
  EXPECT_TRUE(g.have_offset);
  EXPECT_DOUBLE_EQ(g.offset_rad, 0.75);
}

TEST(FrameOffset, LaterSamplesAreLowPassed) {
  GuidanceState g;
  UpdateFrameOffset(g, 0.5, 0.0);  // offset 0.5
  UpdateFrameOffset(g, 1.5, 0.0);  // sample 1.5: a fifth of the way there
  EXPECT_NEAR(g.offset_rad, 0.5 + 0.2 * 1.0, 1e-12);
}

TEST(FrameOffset, WrapsAcrossPi) {
  GuidanceState g;
  UpdateFrameOffset(g, kPi - 0.1, -kPi + 0.1);  // 2 pi - 0.2, i.e. -0.2
  EXPECT_NEAR(g.offset_rad, -0.2, 1e-12);
  // a sample just across the seam moves the offset the short way round, not by ~2 pi
  GuidanceState h;
  h.have_offset = true;
  h.offset_rad = kPi - 0.05;
  UpdateFrameOffset(h, -kPi + 0.05, 0.0);  // 0.1 rad further, across the seam
  EXPECT_NEAR(std::remainder(h.offset_rad - (kPi - 0.05 + 0.02), 2 * kPi), 0.0, 1e-12);
  EXPECT_GT(h.offset_rad, -kPi);
  EXPECT_LE(h.offset_rad, kPi);
}

TEST(ToFirmwareFrame, SubtractsTheOffset) {
  GuidanceState g;
  g.have_offset = true;
  g.offset_rad = 0.3;
  EXPECT_NEAR(ToFirmwareFrame(g, 1.0, 0.6), 0.7, 1e-12);
}

TEST(ToFirmwareFrame, StaysWithinHalfATurnOfTheFirmwareEstimate) {
  // the firmware wraps its error itself: the command is kept near its own (unwrapped) estimate
  GuidanceState g;
  g.have_offset = true;
  g.offset_rad = 0.0;
  const double psi_hat = 4 * kPi + 0.1;  // two turns already made
  const double cmd = ToFirmwareFrame(g, 0.3, psi_hat);
  EXPECT_NEAR(cmd, 4 * kPi + 0.3, 1e-9);
  const double across = ToFirmwareFrame(g, -kPi + 0.05, kPi - 0.05);
  EXPECT_NEAR(across, kPi + 0.05, 1e-12);  // 0.1 rad on, not 2 pi - 0.1 back
}

}  // namespace
}  // namespace swima::server
