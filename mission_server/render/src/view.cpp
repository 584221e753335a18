#include "swima/render/view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "swima/render/image.h"

namespace swima::render {
namespace {

struct BoxAccumulator {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void Add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
  bool Empty() const { return !(min_x <= max_x); }
};

void AddGrid(BoxAccumulator& box, const FieldGrid& grid) {
  const geom::GridSpec& g = grid.spec;
  if (g.nx <= 0 || g.ny <= 0 || !(g.cell_m > 0.0)) return;
  box.Add(g.origin.x, g.origin.y);
  box.Add(g.origin.x + g.nx * g.cell_m, g.origin.y + g.ny * g.cell_m);
}

}  // namespace

WorldBounds SceneBounds(const Scene& scene) {
  BoxAccumulator box;
  for (const geom::Vec2& p : scene.pond) box.Add(p.x, p.y);
  if (box.Empty()) {
    // no pond: fit whatever else there is
    for (const geom::Polygon& obstacle : scene.obstacles) {
      for (const geom::Vec2& p : obstacle) box.Add(p.x, p.y);
    }
    AddGrid(box, scene.field);
    for (const AgentView& agent : scene.agents) box.Add(agent.x_m, agent.y_m);
  }
  WorldBounds bounds;
  if (box.Empty()) return bounds;
  bounds = {box.min_x, box.min_y, box.max_x, box.max_y};
  // grow a degenerate box (one point, a line) to 1 m around its centre
  if (bounds.max_x_m - bounds.min_x_m <= 0.0) {
    bounds.min_x_m -= 0.5;
    bounds.max_x_m += 0.5;
  }
  if (bounds.max_y_m - bounds.min_y_m <= 0.0) {
    bounds.min_y_m -= 0.5;
    bounds.max_y_m += 0.5;
  }
  return bounds;
}

View FitView(const WorldBounds& bounds, int width_px, int height_px, const ViewMargins& margins) {
  ValidateFrameSize(width_px, height_px, "FitView");
  const int inner_w = width_px - margins.left_px - margins.right_px;
  const int inner_h = height_px - margins.top_px - margins.bottom_px;
  if (margins.left_px < 0 || margins.right_px < 0 || margins.top_px < 0 || margins.bottom_px < 0 ||
      inner_w < 1 || inner_h < 1) {
    throw std::invalid_argument("FitView: margins (left " + std::to_string(margins.left_px) +
                                ", right " + std::to_string(margins.right_px) + ", top " +
                                std::to_string(margins.top_px) + ", bottom " +
                                std::to_string(margins.bottom_px) + ") leave no room in " +
                                std::to_string(width_px) + " x " + std::to_string(height_px));
  }
  const double world_w = bounds.max_x_m - bounds.min_x_m;
  const double world_h = bounds.max_y_m - bounds.min_y_m;
  if (!(world_w > 0.0) || !(world_h > 0.0) || !std::isfinite(world_w) || !std::isfinite(world_h)) {
    throw std::invalid_argument("FitView: world bounds are empty or not finite");
  }
  View view;
  view.width_px = width_px;
  view.height_px = height_px;
  view.px_per_m = std::min(inner_w / world_w, inner_h / world_h);
  // centre the box in the inner rectangle
  const double centre_x_px = margins.left_px + inner_w / 2.0;
  const double centre_y_px = margins.top_px + inner_h / 2.0;
  const double centre_x_m = (bounds.min_x_m + bounds.max_x_m) / 2.0;
  const double centre_y_m = (bounds.min_y_m + bounds.max_y_m) / 2.0;
  view.origin_x_px = centre_x_px - centre_x_m * view.px_per_m;
  view.origin_y_px = centre_y_px + centre_y_m * view.px_per_m;
  return view;
}

View FitView(const Scene& scene, int width_px, int height_px, const ViewMargins& margins) {
  return FitView(SceneBounds(scene), width_px, height_px, margins);
}

PixelPoint WorldToPixel(const View& view, double x_m, double y_m) {
  return {view.origin_x_px + x_m * view.px_per_m, view.origin_y_px - y_m * view.px_per_m};
}

geom::Vec2 PixelToWorld(const View& view, double x_px, double y_px) {
  return {(x_px - view.origin_x_px) / view.px_per_m, (view.origin_y_px - y_px) / view.px_per_m};
}

}  // namespace swima::render
