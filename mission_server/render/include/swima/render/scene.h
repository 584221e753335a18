// The renderer's input: a plain snapshot of what one frame shows. No project types but the
// shared vocabulary (geom/, util/), so the mission server (or a test, or a tool) fills it from
// whatever it holds. SI metres, radians, world frame x right, y up. Polygons: simple, either
// winding, not closed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geom/grid_spec.h"
#include "geom/polygon.h"
#include "geom/segment.h"
#include "util/agent_health.h"

namespace swima::render {

// An open polyline, points in order.
using Polyline = std::vector<geom::Vec2>;

// Which tail is flapping this frame (the firmware drives the tails alternately).
enum class FiringTail : std::uint8_t { kNone = 0, kRight = 1 /* tail 1 */, kLeft = 2 /* tail 2 */ };

struct AgentView {
  std::uint32_t id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double psi_rad = 0.0;      // heading, counter-clockwise from +x
  double battery_soc = 1.0;  // state of charge 0..1 (clamped when drawn)
  FiringTail firing_tail = FiringTail::kNone;
  AgentHealth firmware_state = AgentHealth::kRunning;
  std::vector<geom::Vec2> trail;  // past positions, oldest first (drawn fading toward the oldest)
};

struct PlannedPath {
  std::uint32_t agent_id = 0;
  Polyline points;
};

// A regular grid of scalar values: values[spec.Index(ix, iy)] (geom::GridSpec's layout, the
// mapping grid's). NaN marks an unknown cell (drawn transparent). An empty grid (nx == 0 or
// ny == 0) is not drawn.
struct FieldGrid {
  geom::GridSpec spec;
  std::vector<float> values;
};

struct Scene {
  geom::Polygon pond;                    // the pond's wall; the view is fitted to it
  std::vector<geom::Polygon> obstacles;  // islands, rocks
  std::vector<AgentView> agents;
  std::vector<PlannedPath> paths;
  std::vector<geom::Segment> lanes;  // coverage lanes
  FieldGrid field;                   // the server's estimate
  // Colour range of the field (and of the truth). When field_max <= field_min the range is
  // taken from the finite values of the grid shown.
  float field_min = 0.0F;
  float field_max = 0.0F;
  bool show_truth = false;  // draw `truth` in place of `field` (and say so on the frame)
  FieldGrid truth;
  double time_s = 0.0;  // simulated time, shown as "t = 123.4 s"
  std::string title;    // shown top left (ASCII; other bytes are drawn as '?')
};

}  // namespace swima::render
