#include "frame_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "swima/render/bitmap_font.h"
#include "swima/render/triangulate.h"

namespace swima::render::internal {
namespace {

bool Finite(const geom::Vec2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

Rgba8 WithAlpha(Rgba8 c, double alpha_scale) {
  c.a = static_cast<std::uint8_t>(std::lround(std::clamp(c.a * alpha_scale, 0.0, 255.0)));
  return c;
}

Vertex MakeVertex(const PixelPoint& p, Rgba8 colour) {
  return {static_cast<float>(p.x_px), static_cast<float>(p.y_px), colour};
}

void AppendQuad(float x0, float y0, float x1, float y1, Rgba8 c0, Rgba8 c1,
                std::vector<Vertex>& out) {
  // c0 on the left edge, c1 on the right edge (gradients along x)
  out.push_back({x0, y0, c0});
  out.push_back({x1, y0, c1});
  out.push_back({x1, y1, c1});
  out.push_back({x0, y0, c0});
  out.push_back({x1, y1, c1});
  out.push_back({x0, y1, c0});
}

void AppendRect(float x0, float y0, float x1, float y1, Rgba8 c, std::vector<Vertex>& out) {
  AppendQuad(x0, y0, x1, y1, c, c, out);
}

// Text with a one-pixel drop shadow.
void AppendShadowedText(std::string_view text, float x, float y, int scale, const Palette& pal,
                        std::vector<Vertex>& out) {
  AppendText(text, x + 1.0F, y + 1.0F, scale, pal.text_shadow, out);
  AppendText(text, x, y, scale, pal.text, out);
}

// Polyline as GL_LINES pairs, skipping non-finite points (the line breaks there).
void AppendPolyline(const Polyline& points, const View& view, Rgba8 colour, bool closed,
                    std::vector<Vertex>& out, std::uint32_t& skipped) {
  const std::size_t n = points.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const geom::Vec2& a = points[i];
    const geom::Vec2& b = points[(i + 1) % n];
    if (!Finite(a) || !Finite(b)) {
      if (!Finite(a)) ++skipped;
      continue;
    }
    out.push_back(MakeVertex(WorldToPixel(view, a.x, a.y), colour));
    out.push_back(MakeVertex(WorldToPixel(view, b.x, b.y), colour));
  }
}

// Open polyline as GL_LINES pairs in screen space, dropping points closer than min_px to the
// last kept one. The last point is always reached: when it is too close, the previous segment
// is stretched to it. llvmpipe pays per line, so at pond scale a trail sampled every couple
// of pixels costs about half as much for the same picture. With `fade` the alpha grows from a
// fifth (first point, the oldest) to all of the colour's.
void AppendDecimatedPolyline(const Polyline& points, const View& view, Rgba8 colour, bool fade,
                             double min_px, std::vector<Vertex>& out, std::uint32_t& skipped) {
  const std::size_t n = points.size();
  if (n < 2) return;
  const double min_sq = min_px * min_px;
  auto colour_at = [&](std::size_t i) {
    return fade ? WithAlpha(colour, 0.2 + 0.8 * static_cast<double>(i) / static_cast<double>(n - 1))
                : colour;
  };
  bool have_last = false;     // a kept point to continue from
  bool have_segment = false;  // a segment emitted since the last break
  Vertex last;
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Vec2& p = points[i];
    if (!Finite(p)) {
      ++skipped;
      have_last = have_segment = false;  // the line breaks here
      continue;
    }
    const Vertex v = MakeVertex(WorldToPixel(view, p.x, p.y), colour_at(i));
    if (have_last) {
      const double dx = v.x - last.x;
      const double dy = v.y - last.y;
      if (dx * dx + dy * dy < min_sq) {
        if (i + 1 < n) continue;
        if (have_segment) {
          out.back() = v;  // stretch the previous segment to the end point
          continue;
        }
      }
      out.push_back(last);
      out.push_back(v);
      have_segment = true;
    }
    last = v;
    have_last = true;
  }
}

void AppendTriangles(const std::vector<geom::Vec2>& triangles, const View& view, Rgba8 colour,
                     std::vector<Vertex>& out) {
  for (const geom::Vec2& p : triangles)
    out.push_back(MakeVertex(WorldToPixel(view, p.x, p.y), colour));
}

void TriangulateInto(const geom::Polygon& polygon, std::vector<geom::Vec2>& out) {
  geom::Polygon clean;
  clean.reserve(polygon.size());
  for (const geom::Vec2& p : polygon) {
    if (Finite(p)) clean.push_back(p);
  }
  for (const auto& tri : TriangulatePolygon(clean)) {
    for (std::uint32_t index : tri) out.push_back(clean[index]);
  }
}

// Colour range of a grid: the scene's, or the finite values' min and max.
void FieldRange(const Scene& scene, const FieldGrid& grid, float& lo, float& hi) {
  if (scene.field_max > scene.field_min) {
    lo = scene.field_min;
    hi = scene.field_max;
    return;
  }
  lo = std::numeric_limits<float>::infinity();
  hi = -std::numeric_limits<float>::infinity();
  for (float v : grid.values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) {
    lo = 0.0F;
    hi = 1.0F;
  }
  if (hi == lo) hi = lo + 1.0F;
}

void BuildField(const Scene& scene, const View& view, const RenderOptions& options,
                FieldLayer& field) {
  const FieldGrid& grid = scene.show_truth ? scene.truth : scene.field;
  const geom::GridSpec& g = grid.spec;
  field.visible = g.nx > 0 && g.ny > 0;
  if (!field.visible) return;
  field.nx = static_cast<std::uint32_t>(g.nx);
  field.ny = static_cast<std::uint32_t>(g.ny);
  FieldRange(scene, grid, field.value_min, field.value_max);
  const double span = static_cast<double>(field.value_max) - field.value_min;
  const auto alpha = static_cast<std::uint8_t>(
      std::lround(std::clamp(static_cast<double>(options.field_alpha), 0.0, 1.0) * 255.0));
  // 256-entry colour table: the map is a polynomial, cheaper to look up than to evaluate
  static const std::array<Rgba8, 256> kLut = [] {
    std::array<Rgba8, 256> lut{};
    for (int i = 0; i < 256; ++i) lut[static_cast<std::size_t>(i)] = Viridis(i / 255.0);
    return lut;
  }();
  field.texels.resize(g.size() * 4);
  std::uint8_t* texel = field.texels.data();
  for (float v : grid.values) {
    if (std::isfinite(v)) {
      const double t = std::clamp((v - field.value_min) / span, 0.0, 1.0);
      const Rgba8& c = kLut[static_cast<std::size_t>(std::lround(t * 255.0))];
      texel[0] = c.r;
      texel[1] = c.g;
      texel[2] = c.b;
      texel[3] = alpha;
    } else {
      texel[0] = texel[1] = texel[2] = texel[3] = 0;
    }
    texel += 4;
  }
  const PixelPoint lo = WorldToPixel(view, g.origin.x, g.origin.y);
  const PixelPoint hi =
      WorldToPixel(view, g.origin.x + g.nx * g.cell_m, g.origin.y + g.ny * g.cell_m);
  field.rect_px = {static_cast<float>(lo.x_px), static_cast<float>(hi.y_px),
                   static_cast<float>(hi.x_px), static_cast<float>(lo.y_px)};
}

void BuildAgents(const Scene& scene, const View& view, const RenderOptions& options,
                 FrameGeometry& out) {
  const Palette& pal = options.palette;
  const double length_px =
      std::max(kAgentLength_m * view.px_per_m, static_cast<double>(options.min_agent_length_px));
  const double width_px = length_px * (kAgentWidth_m / kAgentLength_m);
  const double outline_px = std::clamp(length_px * 0.12, 1.0, 3.0);
  const bool labels = static_cast<int>(scene.agents.size()) < options.label_agent_limit;
  const float label_h = static_cast<float>(kGlyphHeight * options.label_scale);
  out.agents.reserve(scene.agents.size() * 18);

  for (const AgentView& agent : scene.agents) {
    if (!std::isfinite(agent.x_m) || !std::isfinite(agent.y_m) || !std::isfinite(agent.psi_rad)) {
      ++out.agents_skipped_non_finite;
      continue;
    }
    ++out.agents_drawn;
    const PixelPoint centre = WorldToPixel(view, agent.x_m, agent.y_m);
    // body axes in pixels (y down): forward and right of the heading
    const double fx = std::cos(agent.psi_rad);
    const double fy = -std::sin(agent.psi_rad);
    const double rx = -fy;
    const double ry = fx;
    auto at = [&](double forward, double right) {
      return PixelPoint{centre.x_px + forward * fx + right * rx,
                        centre.y_px + forward * fy + right * ry};
    };
    // a pointed hull: nose, shoulders at 70 % forward, square stern
    auto hull = [&](double len, double wid, Rgba8 colour) {
      const PixelPoint nose = at(0.5 * len, 0.0);
      const PixelPoint shoulder_r = at(0.2 * len, 0.5 * wid);
      const PixelPoint stern_r = at(-0.5 * len, 0.5 * wid);
      const PixelPoint stern_l = at(-0.5 * len, -0.5 * wid);
      const PixelPoint shoulder_l = at(0.2 * len, -0.5 * wid);
      for (const PixelPoint& p :
           {nose, shoulder_r, stern_r, nose, stern_r, stern_l, nose, stern_l, shoulder_l}) {
        out.agents.push_back(MakeVertex(p, colour));
      }
    };
    const bool off = agent.firmware_state == AgentHealth::kOff;
    const Rgba8 edge = off ? Rgba8{50, 50, 50, 255} : AgentHealthColour(agent.firmware_state);
    const Rgba8 body =
        off ? AgentHealthColour(AgentHealth::kOff) : BatteryColour(agent.battery_soc);
    hull(length_px + 2.0 * outline_px, width_px + 2.0 * outline_px, edge);
    hull(length_px, width_px, body);

    // tails: from the stern corners, swept back and out; the firing one bright and thick
    const double tail_len = 0.45 * length_px;
    auto tail = [&](double side, bool firing) {
      const PixelPoint root = at(-0.5 * length_px, side * 0.3 * width_px);
      const PixelPoint tip = at(-0.5 * length_px - tail_len, side * 0.6 * width_px);
      std::vector<Vertex>& dst = firing ? out.tails_firing : out.tails_idle;
      const Rgba8 colour = firing ? pal.tail_firing : pal.tail_idle;
      dst.push_back(MakeVertex(root, colour));
      dst.push_back(MakeVertex(tip, colour));
    };
    tail(+1.0, agent.firing_tail == FiringTail::kRight);
    tail(-1.0, agent.firing_tail == FiringTail::kLeft);

    if (labels) {
      const std::string id = std::to_string(agent.id);
      const float x = static_cast<float>(centre.x_px + 0.5 * length_px + 2.0);
      const float y = static_cast<float>(centre.y_px - 0.5 * length_px) - label_h;
      AppendShadowedText(id, x, y, options.label_scale, pal, out.text);
      ++out.labels_drawn;
    }
  }
}

std::string FormatValue(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", static_cast<double>(v));
  return buf;
}

void BuildOverlay(const Scene& scene, const View& view, const RenderOptions& options,
                  const FieldLayer& field, FrameGeometry& out) {
  const Palette& pal = options.palette;
  const ViewMargins& m = options.margins;
  const int s = options.text_scale;
  const float text_h = static_cast<float>(kGlyphHeight * s);
  const auto w = static_cast<float>(view.width_px);
  const auto h = static_cast<float>(view.height_px);

  // header: title on the left, simulated time on the right
  const float top_y = std::round((static_cast<float>(m.top_px) - text_h) / 2.0F);
  char time_text[64];
  std::snprintf(time_text, sizeof time_text, "t = %.1f s", scene.time_s);
  const float time_x =
      w - static_cast<float>(m.right_px) - static_cast<float>(TextWidthPx(time_text, s));
  AppendShadowedText(time_text, time_x, top_y, s, pal, out.text);
  if (!scene.title.empty()) {
    // keep the title clear of the time
    const int max_chars = std::max(
        0, (static_cast<int>(time_x) - m.left_px - 2 * kGlyphAdvance * s) / (kGlyphAdvance * s));
    std::string title = scene.title;
    if (static_cast<int>(title.size()) > max_chars)
      title.resize(static_cast<std::size_t>(max_chars));
    AppendShadowedText(title, static_cast<float>(m.left_px), top_y, s, pal, out.text);
  }

  // footer: scale bar, agent count, colour bar
  const float band_top = h - static_cast<float>(m.bottom_px);
  const float text_y = band_top + std::round((static_cast<float>(m.bottom_px) - text_h) / 2.0F);
  const double bar_m = NiceLength(std::max(40.0, 0.15 * view.width_px) / view.px_per_m);
  const auto bar_px = static_cast<float>(bar_m * view.px_per_m);
  const float bar_x = static_cast<float>(m.left_px);
  const float bar_y = text_y + text_h - 3.0F;
  AppendRect(bar_x, bar_y, bar_x + bar_px, bar_y + 3.0F, pal.text, out.overlay);
  AppendRect(bar_x, bar_y - text_h + 3.0F, bar_x + 2.0F, bar_y + 3.0F, pal.text, out.overlay);
  AppendRect(bar_x + bar_px - 2.0F, bar_y - text_h + 3.0F, bar_x + bar_px, bar_y + 3.0F, pal.text,
             out.overlay);
  float x = bar_x + bar_px + static_cast<float>(3 * s);
  const std::string scale_text = ScaleLabel(bar_m);
  AppendShadowedText(scale_text, x, text_y, s, pal, out.text);
  x += static_cast<float>(TextWidthPx(scale_text, s) + 6 * kGlyphAdvance * s / 2);
  const std::string count =
      std::to_string(scene.agents.size()) + (scene.agents.size() == 1 ? " agent" : " agents");
  AppendShadowedText(count, x, text_y, s, pal, out.text);
  const float count_end = x + static_cast<float>(TextWidthPx(count, s));

  if (field.visible) {
    const std::string lo = FormatValue(field.value_min);
    const std::string hi = FormatValue(field.value_max);
    const std::string name = scene.show_truth ? "truth" : "estimate";
    const float bar_w = std::clamp(0.15F * w, 40.0F, 240.0F);
    const float gap = static_cast<float>(kGlyphAdvance * s);
    float cx = w - static_cast<float>(m.right_px) - static_cast<float>(TextWidthPx(hi, s));
    const float hi_x = cx;
    cx -= gap + bar_w;
    const float cbar_x = cx;
    cx -= gap + static_cast<float>(TextWidthPx(lo, s));
    const float lo_x = cx;
    cx -= gap + static_cast<float>(TextWidthPx(name, s));
    if (cx > count_end + gap) {
      AppendShadowedText(name, cx, text_y, s, pal, out.text);
      AppendShadowedText(lo, lo_x, text_y, s, pal, out.text);
      AppendShadowedText(hi, hi_x, text_y, s, pal, out.text);
      constexpr int kSteps = 32;
      for (int i = 0; i < kSteps; ++i) {
        const float x0 = cbar_x + bar_w * static_cast<float>(i) / kSteps;
        const float x1 = cbar_x + bar_w * static_cast<float>(i + 1) / kSteps;
        AppendQuad(x0, text_y, x1, text_y + text_h, Viridis(i / double{kSteps}),
                   Viridis((i + 1) / double{kSteps}), out.overlay);
      }
    }
  }
}

}  // namespace

const std::vector<geom::Vec2>& PolygonCache::PondTriangles(const geom::Polygon& pond) {
  if (!pond_valid_ || pond != pond_) {
    pond_ = pond;
    pond_triangles_.clear();
    TriangulateInto(pond, pond_triangles_);
    pond_valid_ = true;
  }
  return pond_triangles_;
}

const std::vector<geom::Vec2>& PolygonCache::ObstacleTriangles(
    const std::vector<geom::Polygon>& obstacles) {
  if (!obstacles_valid_ || obstacles != obstacles_) {
    obstacles_ = obstacles;
    obstacle_triangles_.clear();
    for (const geom::Polygon& obstacle : obstacles) TriangulateInto(obstacle, obstacle_triangles_);
    obstacles_valid_ = true;
  }
  return obstacle_triangles_;
}

void FrameGeometry::Clear() {
  field.visible = false;
  for (std::vector<Vertex>* layer :
       {&pond, &obstacles, &obstacle_edges, &lanes, &paths, &trails, &walls, &wall_joints,
        &tails_idle, &tails_firing, &agents, &text, &overlay}) {
    layer->clear();
  }
  agents_drawn = 0;
  agents_skipped_non_finite = 0;
  points_skipped_non_finite = 0;
  labels_drawn = 0;
}

bool OverlayFits(const RenderOptions& options) {
  const ViewMargins& m = options.margins;
  return options.width_px - m.left_px - m.right_px >= options.width_px / 2 &&
         options.height_px - m.top_px - m.bottom_px >= options.height_px / 2;
}

ViewMargins EffectiveMargins(const RenderOptions& options) {
  if (OverlayFits(options)) return options.margins;
  return {2, 2, 2, 2};
}

void ValidateScene(const Scene& scene, int max_texture_side) {
  auto check = [max_texture_side](const FieldGrid& field, const char* name) {
    const geom::GridSpec& grid = field.spec;
    if (grid.nx == 0 && grid.ny == 0 && field.values.empty()) return;
    const std::string where = std::string("Renderer::Render: scene.") + name;
    if (grid.nx <= 0 || grid.ny <= 0) {
      throw std::invalid_argument(where + " is " + std::to_string(grid.nx) + " x " +
                                  std::to_string(grid.ny) + " cells but has " +
                                  std::to_string(field.values.size()) + " values");
    }
    if (!(grid.cell_m > 0.0) || !std::isfinite(grid.cell_m) || !std::isfinite(grid.origin.x) ||
        !std::isfinite(grid.origin.y)) {
      throw std::invalid_argument(where +
                                  ": cell_m must be positive and finite and the origin "
                                  "finite (cell_m = " +
                                  std::to_string(grid.cell_m) + ")");
    }
    const std::size_t want = grid.size();
    if (field.values.size() != want) {
      throw std::invalid_argument(where + " has " + std::to_string(field.values.size()) +
                                  " values, nx * ny = " + std::to_string(want));
    }
    if (grid.nx > max_texture_side || grid.ny > max_texture_side) {
      throw std::invalid_argument(where + " is " + std::to_string(grid.nx) + " x " +
                                  std::to_string(grid.ny) + " cells, above the GL texture limit " +
                                  std::to_string(max_texture_side));
    }
  };
  check(scene.field, "field");
  check(scene.truth, "truth");
}

void BuildFrameGeometry(const Scene& scene, const View& view, const RenderOptions& options,
                        PolygonCache& polygons, FrameGeometry& out) {
  out.Clear();
  const Palette& pal = options.palette;

  // water, field, obstacles
  AppendTriangles(polygons.PondTriangles(scene.pond), view, pal.water, out.pond);
  BuildField(scene, view, options, out.field);
  AppendTriangles(polygons.ObstacleTriangles(scene.obstacles), view, pal.obstacle, out.obstacles);
  for (const geom::Polygon& obstacle : scene.obstacles) {
    AppendPolyline(obstacle, view, pal.obstacle_edge, true, out.obstacle_edges,
                   out.points_skipped_non_finite);
  }

  // lanes, planned paths, trails
  if (options.draw_lanes) {
    out.lanes.reserve(scene.lanes.size() * 2);
    for (const geom::Segment& lane : scene.lanes) {
      if (!Finite(lane.a) || !Finite(lane.b)) {
        ++out.points_skipped_non_finite;
        continue;
      }
      out.lanes.push_back(MakeVertex(WorldToPixel(view, lane.a.x, lane.a.y), pal.lane));
      out.lanes.push_back(MakeVertex(WorldToPixel(view, lane.b.x, lane.b.y), pal.lane));
    }
  }
  const double min_px = options.polyline_min_segment_px;
  if (options.draw_paths) {
    for (const PlannedPath& path : scene.paths) {
      AppendDecimatedPolyline(path.points, view, pal.path, false, min_px, out.paths,
                              out.points_skipped_non_finite);
    }
  }
  if (options.draw_trails) {
    for (const AgentView& agent : scene.agents) {
      AppendDecimatedPolyline(agent.trail, view, pal.trail, true, min_px, out.trails,
                              out.points_skipped_non_finite);
    }
  }

  // walls
  AppendPolyline(scene.pond, view, pal.wall, true, out.walls, out.points_skipped_non_finite);
  for (const geom::Vec2& p : scene.pond) {
    if (Finite(p)) out.wall_joints.push_back(MakeVertex(WorldToPixel(view, p.x, p.y), pal.wall));
  }

  BuildAgents(scene, view, options, out);
  if (OverlayFits(options)) BuildOverlay(scene, view, options, out.field, out);
}

void AppendText(std::string_view text, float x, float y, int scale, Rgba8 colour,
                std::vector<Vertex>& out) {
  const auto s = static_cast<float>(scale);
  float pen_x = x;
  for (char c : text) {
    for (int col = 0; col < kGlyphWidth; ++col) {
      // merge vertical runs of lit pixels into one quad
      int row = 0;
      while (row < kGlyphHeight) {
        if (!GlyphPixel(c, col, row)) {
          ++row;
          continue;
        }
        int end = row;
        while (end < kGlyphHeight && GlyphPixel(c, col, end)) ++end;
        const float x0 = pen_x + static_cast<float>(col) * s;
        AppendRect(x0, y + static_cast<float>(row) * s, x0 + s, y + static_cast<float>(end) * s,
                   colour, out);
        row = end;
      }
    }
    pen_x += static_cast<float>(kGlyphAdvance) * s;
  }
}

double NiceLength(double max_length_m) {
  if (!(max_length_m > 0.0) || !std::isfinite(max_length_m)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_length_m)));
  for (double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= max_length_m * (1.0 + 1e-9)) return step * decade;
  }
  return decade;
}

std::string ScaleLabel(double length_m) {
  char buf[48];
  if (length_m >= 1000.0) {
    std::snprintf(buf, sizeof buf, "%g km", length_m / 1000.0);
  } else if (length_m >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g m", length_m);
  } else if (length_m >= 0.01) {
    std::snprintf(buf, sizeof buf, "%g cm", std::round(length_m * 1000.0) / 10.0);
  } else {
    std::snprintf(buf, sizeof buf, "%g mm", std::round(length_m * 1e6) / 1000.0);
  }
  return buf;
}

}  // namespace swima::render::internal
