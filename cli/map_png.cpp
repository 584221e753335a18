#include "map_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

#include "sim/mission_setup.h"
#include "swima/render/png_codec.h"
#include "swima/render/renderer.h"

namespace swima::cli {

void WriteMapPng(const mission::Mission& m, const std::string& out_dir, double truth_time_s) {
  struct Cell {
    int ix, iy, in;
    double x, y, mean, var;
  };
  std::vector<Cell> cells;
  std::ifstream f(out_dir + "/map_estimate.csv");
  if (!f) return;
  std::string line;
  std::getline(f, line);
  int nx = 0, ny = 0;
  double x0 = 1e300, y0 = 1e300;
  while (std::getline(f, line)) {
    Cell c{};
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%d,%lf,%lf", &c.ix, &c.iy, &c.x, &c.y, &c.in,
                    &c.mean, &c.var) != 7)
      continue;
    nx = std::max(nx, c.ix + 1);
    ny = std::max(ny, c.iy + 1);
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    cells.push_back(c);
  }
  if (cells.empty()) return;
  const double cell_m = 0.05;  // mapping_output's grid
  const world::PollutionField truth = sim::FieldFromMission(m);
  render::FieldGrid grids[3];
  for (auto& g : grids) {
    g.origin_x_m = x0 - cell_m / 2;
    g.origin_y_m = y0 - cell_m / 2;
    g.cell_m = cell_m;
    g.nx = static_cast<uint32_t>(nx);
    g.ny = static_cast<uint32_t>(ny);
    g.values.assign(static_cast<size_t>(nx) * static_cast<size_t>(ny),
                    std::numeric_limits<float>::quiet_NaN());
  }
  for (const auto& c : cells) {
    if (!c.in) continue;
    const size_t i =
        static_cast<size_t>(c.iy) * static_cast<size_t>(nx) + static_cast<size_t>(c.ix);
    grids[0].values[i] = static_cast<float>(c.mean);
    grids[1].values[i] = static_cast<float>(std::sqrt(std::max(0.0, c.var)));
    grids[2].values[i] = static_cast<float>(world::Concentration(truth, c.x, c.y, truth_time_s));
  }
  render::RenderOptions ro = render::MakeDefaultRenderOptions();
  ro.width_px = 640;
  ro.height_px = 440;
  ro.draw_trails = ro.draw_paths = ro.draw_lanes = false;
  render::Renderer renderer(ro);
  const char* titles[3] = {"estimate (GP mean)", "uncertainty (GP std)", "truth"};
  render::Image out;
  out.width_px = 3 * ro.width_px;
  out.height_px = ro.height_px;
  out.channels = 4;
  out.pixels.assign(static_cast<size_t>(out.width_px) * static_cast<size_t>(out.height_px) * 4, 0);
  for (int k = 0; k < 3; ++k) {
    render::Scene s;
    for (const auto& v : m.pond.boundary) s.pond.push_back({v.x, v.y});
    for (const auto& ob : m.pond.obstacles) {
      render::Polygon p;
      for (const auto& v : ob.polygon) p.push_back({v.x, v.y});
      s.obstacles.push_back(p);
    }
    s.field = grids[k];
    if (k != 1) {  // estimate and truth on one colour scale
      s.field_min = 0.0F;
      float hi = 0;
      for (float v : grids[2].values)
        if (std::isfinite(v)) hi = std::max(hi, v);
      s.field_max = hi;
    }
    s.title = titles[k];
    s.time_s = truth_time_s;
    const render::Image& img = renderer.Render(s);
    for (int row = 0; row < img.height_px; ++row)
      for (int col = 0; col < img.width_px; ++col) {
        const uint8_t* src = img.Pixel(col, row);
        uint8_t* dst = out.pixels.data() + (static_cast<size_t>(row) * out.RowBytes()) +
                       static_cast<size_t>(k * ro.width_px + col) * 4;
        for (int ch = 0; ch < 4; ++ch) dst[ch] = img.channels == 4 || ch < 3 ? src[ch] : 255;
      }
  }
  render::WritePng(out_dir + "/map.png", out);
}

}  // namespace swima::cli
