#include "swima/render/colour.h"

#include <algorithm>
#include <cmath>

namespace swima::render {
namespace {

std::uint8_t ToByte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

}  // namespace

Rgba8 Viridis(double t) {
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0);
  // 6th-order polynomial fit of matplotlib's viridis (public-domain fit by Matt Zucker)
  static constexpr double kC[7][3] = {
      {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
      {0.1050930431085774, 1.404613529898575, 1.384590162594685},
      {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
      {-4.634230498983486, -5.799100973351585, -19.33244095627987},
      {6.228269936347081, 14.17993336680509, 56.69055260068105},
      {4.776384997670288, -13.74514537774601, -65.35303263337234},
      {-5.435455855934631, 4.645852612178535, 26.3124352495832},
  };
  double rgb[3];
  for (int c = 0; c < 3; ++c) {
    double v = kC[6][c];
    for (int k = 5; k >= 0; --k) v = kC[k][c] + t * v;
    rgb[c] = v;
  }
  return {ToByte(rgb[0]), ToByte(rgb[1]), ToByte(rgb[2]), 255};
}

Rgba8 FieldColour(double t) {
  if (!std::isfinite(t)) t = 0.0;
  return Viridis(std::round(std::clamp(t, 0.0, 1.0) * 255.0) / 255.0);
}

Rgba8 BatteryColour(double soc) {
  if (!std::isfinite(soc)) soc = 0.0;
  soc = std::clamp(soc, 0.0, 1.0);
  // red (0) -> yellow (0.5) -> green (1)
  const Rgba8 red{220, 40, 30, 255};
  const Rgba8 yellow{240, 210, 20, 255};
  const Rgba8 green{40, 200, 60, 255};
  const Rgba8& lo = soc < 0.5 ? red : yellow;
  const Rgba8& hi = soc < 0.5 ? yellow : green;
  const double f = soc < 0.5 ? soc / 0.5 : (soc - 0.5) / 0.5;
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(lo.r, hi.r), mix(lo.g, hi.g), mix(lo.b, hi.b), 255};
}

Rgba8 AgentHealthColour(AgentHealth state) {
  switch (state) {
    case AgentHealth::kRunning:
      return {15, 15, 15, 255};
    case AgentHealth::kBrownedOut:
      return {235, 40, 235, 255};
    case AgentHealth::kBooting:
      return {40, 230, 240, 255};
    case AgentHealth::kFailsafe:
      return {255, 140, 0, 255};
    case AgentHealth::kOff:
      return {120, 120, 120, 255};
  }
  return {15, 15, 15, 255};
}

}  // namespace swima::render
