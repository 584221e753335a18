// Colours the renderer uses, exposed so tests and the web UI can match them.
#pragma once

#include <cstdint>

#include "swima/render/scene.h"

namespace swima::render {

struct Rgba8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// Viridis-like colour map (a polynomial fit of matplotlib's viridis); t clamped to 0..1.
Rgba8 Viridis(double t);

// The colour the renderer gives a field cell whose value sits at fraction t of the display
// range: the map quantised to 256 levels, Viridis(round(t * 255) / 255).
Rgba8 FieldColour(double t);

// Body colour from state of charge: 1 green, 0.5 yellow, 0 red (clamped, NaN is red).
Rgba8 BatteryColour(double soc);

// Outline colour that marks the agent's health: running near black, browned out magenta,
// booting cyan, failsafe orange, off grey (an agent that is off is also filled grey).
Rgba8 AgentHealthColour(AgentHealth state);

}  // namespace swima::render
