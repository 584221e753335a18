#include "mapping_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "swima/mapping/field_mapper.h"
#include "swima/mapping/grid.h"
#include "swima/mapping/sources.h"

namespace swima::server {

geom::GridSpec MapGridSpec(const geom::Polygon& region) {
  const geom::Box box = geom::BoundingBox(region);
  return geom::GridOver(box, std::max(0.05, std::max(box.width(), box.height()) / 500.0));
}

nlohmann::json WriteMapOutputs(const mission::Mission& m, const SampleStore& samples,
                               const std::string& out_dir, unsigned threads) {
  mapping::GridDef gd;
  gd.region = m.survey.region;
  for (const auto& ob : m.pond.obstacles) gd.obstacles.push_back(ob.polygon);
  gd.cell_m = MapGridSpec(m.survey.region).cell_m;
  // the GP's length scale no finer than the cell: samples are binned per cell, so features
  // below it are not in the data (the default pond keeps 0.15 m; the 120 m pond gets 0.24 m,
  // 0.7x the basis functions per tile, a third of the work: its final map took minutes)
  mapping::MapperParams mp = mapping::MakeDefaultMapperParams();
  mp.length_scale_m = std::max(mp.length_scale_m, gd.cell_m);
  mp.threads = threads;
  mapping::FieldMapper mapper{mapping::Grid(gd), mp};
  size_t mapped = 0;
  samples.ForEach([&](uint32_t, uint32_t, const SampleStore::Entry& e) {
    if (e.located() && mapper.AddSample({e.x_m, e.y_m, e.time_s, e.reading})) ++mapped;
  });
  mapper.Update();
  const auto& est = mapper.estimate();
  const auto& grid = mapper.grid();
  const auto sources = mapping::EstimateSources(grid, est);

  std::ofstream f(out_dir + "/map_estimate.csv");
  f << "ix,iy,x_m,y_m,in_region,mean,variance\n";
  char line[160];
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto c = grid.CellCentre(i);
    std::snprintf(line, sizeof line, "%d,%d,%.4f,%.4f,%d,%.6g,%.6g\n", grid.Ix(i), grid.Iy(i), c.x,
                  c.y, grid.Masked(i) ? 1 : 0, est.mean[i], est.variance[i]);
    f << line;
  }
  nlohmann::json src = nlohmann::json::array();
  for (const auto& s : sources)
    src.push_back({{"x_m", s.x_m}, {"y_m", s.y_m}, {"strength", s.strength}});
  return {{"sources_estimated", src},
          {"samples_mapped", mapped},
          {"map_cells", grid.masked_count()},
          {"background_estimate", est.background}};
}

}  // namespace swima::server
