// Internal: the CPU half of a frame. Turns a Scene and a View into batched vertex arrays in
// pixel coordinates (one array per layer), which the GL half draws with one call each.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "swima/render/colour.h"
#include "swima/render/renderer.h"
#include "swima/render/scene.h"
#include "swima/render/view.h"

namespace swima::render::internal {

struct Vertex {
  float x = 0.0F;  // pixels, 0 at the left
  float y = 0.0F;  // pixels, 0 at the top
  Rgba8 colour;
};
static_assert(sizeof(Vertex) == 12, "Vertex is packed as two floats and four bytes");

// Triangulations of the pond and obstacles, redone only when the polygons change.
class PolygonCache {
 public:
  // World-space triangles (three points each) of the pond and of all obstacles.
  const std::vector<geom::Vec2>& PondTriangles(const geom::Polygon& pond);
  const std::vector<geom::Vec2>& ObstacleTriangles(const std::vector<geom::Polygon>& obstacles);

 private:
  geom::Polygon pond_;
  std::vector<geom::Vec2> pond_triangles_;
  bool pond_valid_ = false;
  std::vector<geom::Polygon> obstacles_;
  std::vector<geom::Vec2> obstacle_triangles_;
  bool obstacles_valid_ = false;
};

// The field layer: a texture of nx x ny RGBA texels drawn over a world rectangle.
struct FieldLayer {
  bool visible = false;
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
  std::vector<std::uint8_t> texels;  // RGBA, row 0 = iy 0 (the lowest row)
  std::array<float, 4> rect_px{};    // left, top, right, bottom in pixels
  float value_min = 0.0F;
  float value_max = 0.0F;
};

struct FrameGeometry {
  FieldLayer field;
  std::vector<Vertex> pond;            // triangles: water, also the stencil for the field
  std::vector<Vertex> obstacles;       // triangles
  std::vector<Vertex> obstacle_edges;  // lines
  std::vector<Vertex> lanes;           // lines
  std::vector<Vertex> paths;           // lines
  std::vector<Vertex> trails;          // lines
  std::vector<Vertex> walls;           // lines (thick)
  std::vector<Vertex> wall_joints;     // points (thick), hide gaps at wide-line corners
  std::vector<Vertex> tails_idle;      // lines
  std::vector<Vertex> tails_firing;    // lines (thick)
  std::vector<Vertex> agents;          // triangles: outline hull, then body
  std::vector<Vertex> text;            // triangles: labels and overlay text with shadows
  std::vector<Vertex> overlay;         // triangles: scale bar, colour bar
  std::uint32_t agents_drawn = 0;
  std::uint32_t agents_skipped_non_finite = 0;
  std::uint32_t points_skipped_non_finite = 0;
  std::uint32_t labels_drawn = 0;

  void Clear();
};

// Whether the options' margins fit the frame; when they do not (tiny frames) the renderer
// uses thin margins and leaves out the overlay text and bars.
bool OverlayFits(const RenderOptions& options);
ViewMargins EffectiveMargins(const RenderOptions& options);

// Checks the scene's grids; throws std::invalid_argument naming the bad part.
void ValidateScene(const Scene& scene, int max_texture_side);

// Fills `out` (cleared first) from the scene.
void BuildFrameGeometry(const Scene& scene, const View& view, const RenderOptions& options,
                        PolygonCache& polygons, FrameGeometry& out);

// Appends the quads of `text` at (x, y) (top left, pixels) to `out`.
void AppendText(std::string_view text, float x, float y, int scale, Rgba8 colour,
                std::vector<Vertex>& out);

// Formats the scale bar's label for a length in metres: "1 m", "50 cm", "2 km", "5 mm".
std::string ScaleLabel(double length_m);
// The longest 1/2/5 x 10^k length in metres that is at most max_length_m.
double NiceLength(double max_length_m);

}  // namespace swima::render::internal
