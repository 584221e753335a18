#include "swima/render/colour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace swima::render {
namespace {

void ExpectNear(Rgba8 got, int r, int g, int b, int tolerance) {
  EXPECT_LE(std::abs(got.r - r), tolerance) << int{got.r};
  EXPECT_LE(std::abs(got.g - g), tolerance) << int{got.g};
  EXPECT_LE(std::abs(got.b - b), tolerance) << int{got.b};
}

TEST(Colour, ViridisMatchesMatplotlibAtKnownPoints) {
  // matplotlib viridis: 0 -> #440154, 0.5 -> #21918c, 1 -> #fde725
  ExpectNear(Viridis(0.0), 0x44, 0x01, 0x54, 5);
  ExpectNear(Viridis(0.5), 0x21, 0x91, 0x8c, 5);
  ExpectNear(Viridis(1.0), 0xfd, 0xe7, 0x25, 5);
  EXPECT_EQ(Viridis(-3.0), Viridis(0.0));
  EXPECT_EQ(Viridis(7.0), Viridis(1.0));
  EXPECT_EQ(Viridis(std::nan("")), Viridis(0.0));
}

TEST(Colour, ViridisGetsBrighterAlongTheMap) {
  double last = -1.0;
  for (int i = 0; i <= 20; ++i) {
    const Rgba8 c = Viridis(i / 20.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, last) << i;
    last = luma;
  }
}

TEST(Colour, BatteryGoesGreenYellowRed) {
  const Rgba8 full = BatteryColour(1.0);
  const Rgba8 half = BatteryColour(0.5);
  const Rgba8 empty = BatteryColour(0.0);
  EXPECT_GT(full.g, full.r + 100);
  EXPECT_GT(half.r, 200);
  EXPECT_GT(half.g, 180);
  EXPECT_LT(half.b, 60);
  EXPECT_GT(empty.r, empty.g + 100);
  EXPECT_EQ(BatteryColour(1.5), full);
  EXPECT_EQ(BatteryColour(-1.0), empty);
  EXPECT_EQ(BatteryColour(std::nan("")), empty);
}

TEST(Colour, AgentHealthsAreDistinct) {
  const AgentHealth states[] = {AgentHealth::kRunning, AgentHealth::kBrownedOut,
                                AgentHealth::kBooting, AgentHealth::kFailsafe, AgentHealth::kOff};
  for (AgentHealth a : states) {
    for (AgentHealth b : states) {
      if (a != b) {
        EXPECT_NE(AgentHealthColour(a), AgentHealthColour(b));
      }
    }
  }
}

}  // namespace
}  // namespace swima::render

namespace swima::render {
namespace {

TEST(Colour, FieldColourIsViridisIn256Levels) {
  EXPECT_EQ(FieldColour(0.0), Viridis(0.0));
  EXPECT_EQ(FieldColour(1.0), Viridis(1.0));
  EXPECT_EQ(FieldColour(0.75), Viridis(191.0 / 255.0));
  EXPECT_EQ(FieldColour(2.0), Viridis(1.0));
}

}  // namespace
}  // namespace swima::render
