#include "map_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

#include "mission_server/mapping_output.h"
#include "sim/mission_setup.h"
#include "swima/render/png_codec.h"
#include "swima/render/renderer.h"

namespace swima::cli {

std::optional<std::array<render::FieldGrid, 3>> ReadMapFields(const mission::Mission& m,
                                                              const std::string& out_dir,
                                                              double truth_time_s) {
  std::ifstream f(out_dir + "/map_estimate.csv");
  if (!f) return std::nullopt;
  const geom::GridSpec spec = server::MapGridSpec(m.survey.region);
  std::array<render::FieldGrid, 3> grids;
  for (auto& g : grids) {
    g.spec = spec;
    g.values.assign(spec.size(), std::numeric_limits<float>::quiet_NaN());
  }
  const world::PollutionField truth = sim::FieldFromMission(m);
  std::string line;
  std::getline(f, line);  // header: ix,iy,x_m,y_m,in_region,mean,variance
  size_t cells = 0;
  while (std::getline(f, line)) {
    int ix = 0, iy = 0, in = 0;
    double x = 0, y = 0, mean = 0, var = 0;
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%d,%lf,%lf", &ix, &iy, &x, &y, &in, &mean, &var) !=
            7 ||
        ix < 0 || iy < 0 || ix >= spec.nx || iy >= spec.ny)
      continue;
    ++cells;
    if (!in) continue;
    const size_t i = spec.Index(ix, iy);
    grids[0].values[i] = static_cast<float>(mean);
    grids[1].values[i] = static_cast<float>(std::sqrt(std::max(0.0, var)));
    grids[2].values[i] = static_cast<float>(world::Concentration(truth, x, y, truth_time_s));
  }
  if (cells == 0) return std::nullopt;
  return grids;
}

void WriteMapPng(const mission::Mission& m, const std::string& out_dir, double truth_time_s) {
  const auto fields = ReadMapFields(m, out_dir, truth_time_s);
  if (!fields) return;
  const auto& grids = *fields;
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
    s.pond = m.pond.boundary;
    for (const auto& ob : m.pond.obstacles) s.obstacles.push_back(ob.polygon);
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
