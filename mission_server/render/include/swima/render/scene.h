// The renderer's input: a plain snapshot of what one frame shows. No project types but the
// shared vocabulary (util/), so the mission server (or a test, or a tool) fills it from
// whatever it holds. SI metres, radians, world frame x right, y up.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "util/agent_health.h"

namespace swima::render {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

// A simple polygon (not self-intersecting), either winding, not closed (last != first).
using Polygon = std::vector<Point2>;
// An open polyline, points in order.
using Polyline = std::vector<Point2>;

struct Segment {
  Point2 a;
  Point2 b;
};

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
  std::vector<Point2> trail;  // past positions, oldest first (drawn fading toward the oldest)
};

struct PlannedPath {
  std::uint32_t agent_id = 0;
  Polyline points;
};

// A regular grid of scalar values. Cell (ix, iy) covers
// [origin_x_m + ix * cell_m, origin_x_m + (ix + 1) * cell_m) x [origin_y_m + iy * cell_m, ...);
// values[iy * nx + ix]; iy = 0 is the lowest row (smallest y). NaN marks an unknown cell
// (drawn transparent). An empty grid (nx == 0 or ny == 0) is not drawn.
struct FieldGrid {
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double cell_m = 1.0;
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
  std::vector<float> values;
};

struct Scene {
  Polygon pond;                    // the pond's wall; the view is fitted to it
  std::vector<Polygon> obstacles;  // islands, rocks
  std::vector<AgentView> agents;
  std::vector<PlannedPath> paths;
  std::vector<Segment> lanes;  // coverage lanes
  FieldGrid field;             // the server's estimate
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
