// Shared fixtures for the mapper's tests: a two-plume truth, rectangular grids, and the
// samples a swarm would take along boustrophedon lanes.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "swima/mapping/grid.h"
#include "swima/mapping/sample_bins.h"

namespace swima::mapping::test {

struct Plume {
  double x_m, y_m, strength, spread_m;
};

struct PlumeField {
  double background = 0.1;
  std::vector<Plume> plumes;

  double At(double x_m, double y_m) const {
    double c = background;
    for (const Plume& p : plumes) {
      const double dx = x_m - p.x_m, dy = y_m - p.y_m;
      c += p.strength * std::exp(-(dx * dx + dy * dy) / (2.0 * p.spread_m * p.spread_m));
    }
    return c;
  }
  std::vector<geom::Vec2> Sources() const {
    std::vector<geom::Vec2> s;
    for (const Plume& p : plumes) s.push_back({p.x_m, p.y_m});
    return s;
  }
};

// The default survey region (2.5 m x 1.7 m) with two sources of the usual scale.
inline PlumeField TwoPlumes() {
  PlumeField f;
  f.background = 0.1;
  f.plumes = {{0.70, 0.55, 1.0, 0.18}, {1.75, 1.15, 0.8, 0.25}};
  return f;
}

inline geom::Polygon Rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline Grid RectGrid(double width_m, double height_m, double cell_m = 0.05) {
  GridDef def;
  def.region = Rectangle(0.0, 0.0, width_m, height_m);
  def.cell_m = cell_m;
  return Grid(def);
}

inline std::vector<double> TruthOn(const Grid& grid, const PlumeField& field) {
  std::vector<double> t(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const geom::Vec2 c = grid.CellCentre(i);
    t[i] = field.At(c.x, c.y);
  }
  return t;
}

struct LaneSurvey {
  double width_m = 2.5, height_m = 1.7;
  double lane_spacing_m = 0.12;
  double step_m = 0.002;         // along a lane between samples (0.022 m/s at 10 Hz ~ 2.2 mm)
  double max_x_m = 1e9;          // lanes stop here (half-region coverage)
  double noise_std = 0.01;       // sensor noise
  double tracker_noise_m = 0.0;  // noise on the reported positions
  double lag_s = 0.0;            // first-order sensor lag (0: none)
  double speed_m_s = 0.022;      // for the lag
  unsigned seed = 7;
};

// Boustrophedon lanes along x at y = spacing/2 + k spacing, alternating direction; the
// sensor sees the truth at the true position (through the lag), the tracker reports a noisy
// one.
inline std::vector<Sample> Lanes(const PlumeField& field, const LaneSurvey& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> sensor(0.0, s.noise_std);
  std::normal_distribution<double> tracker(0.0, s.tracker_noise_m > 0 ? s.tracker_noise_m : 1.0);
  std::vector<Sample> out;
  const double x_end = std::min(s.width_m, s.max_x_m);
  const double dt = s.step_m / s.speed_m_s;
  const double alpha = s.lag_s > 0.0 ? 1.0 - std::exp(-dt / s.lag_s) : 1.0;
  double t = 0.0;
  int lane = 0;
  bool primed = false;
  double filtered = 0.0;
  for (double y = 0.5 * s.lane_spacing_m; y < s.height_m; y += s.lane_spacing_m, ++lane) {
    const int n = static_cast<int>(std::floor((x_end - 0.02) / s.step_m));
    for (int k = 0; k <= n; ++k) {
      const double along = 0.01 + k * s.step_m;
      const double x = (lane % 2 == 0) ? along : x_end - along;
      const double c = field.At(x, y);
      filtered = primed ? filtered + alpha * (c - filtered) : c;
      primed = true;
      Sample smp;
      smp.x_m = x + (s.tracker_noise_m > 0 ? tracker(rng) : 0.0);
      smp.y_m = y + (s.tracker_noise_m > 0 ? tracker(rng) : 0.0);
      smp.time_s = t;
      smp.value = filtered + sensor(rng);
      out.push_back(smp);
      t += dt;
    }
  }
  return out;
}

}  // namespace swima::mapping::test
