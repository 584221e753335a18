// Scenes shared by the renderer tests.
#pragma once

#include <cmath>
#include <cstdint>

#include "swima/render/scene.h"

namespace swima::render::testing {

// A rectangular pond [0, w] x [0, h] in metres.
inline geom::Polygon RectanglePond(double w_m, double h_m) {
  return {{0.0, 0.0}, {w_m, 0.0}, {w_m, h_m}, {0.0, h_m}};
}

inline AgentView MakeAgent(std::uint32_t id, double x_m, double y_m, double psi_rad,
                           double soc = 1.0) {
  AgentView agent;
  agent.id = id;
  agent.x_m = x_m;
  agent.y_m = y_m;
  agent.psi_rad = psi_rad;
  agent.battery_soc = soc;
  return agent;
}

// n agents on a grid inside a w x h pond, each with a short trail.
inline Scene GridScene(int n, double w_m, double h_m) {
  Scene scene;
  scene.pond = RectanglePond(w_m, h_m);
  const int cols = static_cast<int>(std::ceil(std::sqrt(n * w_m / h_m)));
  const int rows = (n + cols - 1) / cols;
  for (int i = 0; i < n; ++i) {
    const double x = (0.5 + i % cols) * w_m / cols;
    const double y = (0.5 + static_cast<double>(i / cols)) * h_m / rows;
    AgentView agent = MakeAgent(static_cast<std::uint32_t>(i), x, y, 0.3 * i, (i % 11) / 10.0);
    for (int k = 0; k < 10; ++k) agent.trail.push_back({x - 0.01 * (10 - k), y});
    scene.agents.push_back(agent);
  }
  return scene;
}

}  // namespace swima::render::testing
