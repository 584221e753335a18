#include "mapping_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "mission/geometry.h"
#include "swima/mapping/field_mapper.h"
#include "swima/mapping/grid.h"
#include "swima/mapping/sources.h"

namespace swima::server {
namespace {

mapping::Polygon ToMapping(const geom::Polygon& p) {
  mapping::Polygon out;
  for (const auto& v : p) out.push_back({v.x, v.y});
  return out;
}

// Linear interpolation of a track (sorted by stamp) at t; false outside it.
bool PoseAt(const std::vector<TrackPoint>& track, double t, double& x, double& y) {
  if (track.empty() || t < track.front().stamp_s || t > track.back().stamp_s) return false;
  auto it = std::lower_bound(track.begin(), track.end(), t,
                             [](const TrackPoint& p, double v) { return p.stamp_s < v; });
  if (it == track.begin()) {
    x = it->x_m;
    y = it->y_m;
    return true;
  }
  const TrackPoint& b = *it;
  const TrackPoint& a = *(it - 1);
  const double w = b.stamp_s > a.stamp_s ? (t - a.stamp_s) / (b.stamp_s - a.stamp_s) : 0.0;
  x = a.x_m + w * (b.x_m - a.x_m);
  y = a.y_m + w * (b.y_m - a.y_m);
  return true;
}

}  // namespace

nlohmann::json WriteMapOutputs(const mission::Mission& m, const std::vector<MapSample>& samples,
                               const std::vector<std::vector<TrackPoint>>& tracks,
                               const std::string& out_dir) {
  mapping::GridDef gd;
  gd.region = ToMapping(m.survey.region);
  for (const auto& ob : m.pond.obstacles) gd.obstacles.push_back(ToMapping(ob.polygon));
  // 5 cm cells (a fifth of the sensor's 0.24 m footprint on the default pond), but at most
  // ~500 cells along the region's longer side: a 120 m pond gets 0.24 m cells, not 2,400^2
  const geom::Box box = geom::BoundingBox(m.survey.region);
  gd.cell_m = std::max(0.05, std::max(box.max.x - box.min.x, box.max.y - box.min.y) / 500.0);
  mapping::FieldMapper mapper{mapping::Grid(gd)};
  const double lag_s = m.pollution.sensor.response_time_s;
  size_t mapped = 0;
  for (const auto& s : samples) {
    if (s.agent_id >= tracks.size()) continue;
    double x = 0, y = 0;
    if (!PoseAt(tracks[s.agent_id], s.time_s - lag_s, x, y)) continue;
    if (mapper.AddSample({x, y, s.time_s, s.reading})) ++mapped;
  }
  mapper.Update();
  const auto& est = mapper.estimate();
  const auto& grid = mapper.grid();
  const auto sources = mapping::EstimateSources(grid, est);

  std::ofstream f(out_dir + "/map_estimate.csv");
  f << "ix,iy,x_m,y_m,in_region,mean,variance\n";
  char line[160];
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto c = grid.CellCentre(i);
    std::snprintf(line, sizeof line, "%d,%d,%.4f,%.4f,%d,%.6g,%.6g\n", grid.Ix(i), grid.Iy(i),
                  c.x_m, c.y_m, grid.Masked(i) ? 1 : 0, est.mean[i], est.variance[i]);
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
