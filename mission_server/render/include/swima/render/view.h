// World-to-pixel projection: the pond fitted into the frame with margins, y up, equal scale
// on both axes. Pixel coordinates are continuous: pixel (col, row) covers
// [col, col + 1) x [row, row + 1), row 0 is the top of the image.
#pragma once

#include "swima/render/scene.h"

namespace swima::render {

struct ViewMargins {
  int left_px = 16;
  int right_px = 16;
  int top_px = 34;     // the title and time line
  int bottom_px = 34;  // the scale bar and colour bar line
};

struct PixelPoint {
  double x_px = 0.0;
  double y_px = 0.0;
};

struct View {
  int width_px = 0;
  int height_px = 0;
  double px_per_m = 1.0;
  // x_px = origin_x_px + x_m * px_per_m; y_px = origin_y_px - y_m * px_per_m.
  double origin_x_px = 0.0;
  double origin_y_px = 0.0;
};

// The world box a view fits: the pond's bounds; without a pond, the obstacles', field's and
// agents' bounds; with nothing at all, the unit square. A zero-size box is grown to 1 m.
struct WorldBounds {
  double min_x_m = 0.0;
  double min_y_m = 0.0;
  double max_x_m = 1.0;
  double max_y_m = 1.0;
};
WorldBounds SceneBounds(const Scene& scene);

// Fits `bounds` centred into the frame inside `margins`. Throws std::invalid_argument when
// the frame size is outside 16..8192 or the margins leave no room.
View FitView(const WorldBounds& bounds, int width_px, int height_px,
             const ViewMargins& margins = {});
View FitView(const Scene& scene, int width_px, int height_px, const ViewMargins& margins = {});

PixelPoint WorldToPixel(const View& view, double x_m, double y_m);
geom::Vec2 PixelToWorld(const View& view, double x_px, double y_px);

}  // namespace swima::render
