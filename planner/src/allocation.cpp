#include "swima/planner/allocation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "geom/clip.h"
#include "geom/convex.h"

namespace swima::planner {

using geom::Polygon;
using geom::Vec2;

namespace {

// Area of (polygon \cap {lo <= across . p <= hi}).
double SlabArea(const Polygon& polygon, const Vec2& across, double lo_m, double hi_m) {
  Polygon p = geom::ClipHalfPlane(polygon, across, hi_m);
  p = geom::ClipHalfPlane(p, -across, -lo_m);
  return p.size() < 3 ? 0.0 : geom::Area(p);
}

// Indices of agents with range, sorted by start position across the sweep (then by id).
std::vector<std::size_t> AgentsAcross(std::span<const AgentSpec> agents, const Vec2& across) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (agents[i].range_m > 0.0) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double pa = geom::Dot(across, agents[a].start.position());
    const double pb = geom::Dot(across, agents[b].start.position());
    if (pa != pb) return pa < pb;
    return agents[a].id < agents[b].id;
  });
  return order;
}

std::vector<Polygon> ObstacleParts(const PondSnapshot& pond, const geom::CcwPolygon& region) {
  std::vector<Polygon> parts;
  const bool region_convex = geom::IsConvex(region);
  for (const Polygon& obstacle : pond.obstacles()) {
    Polygon part;
    if (geom::IsConvex(obstacle)) {
      part = geom::ClipConvex(region, obstacle);
    } else if (region_convex) {
      part = geom::ClipConvex(obstacle, region);
    } else {
      part = obstacle;  // neither convex: assume the obstacle lies inside the region
    }
    if (part.size() >= 3) parts.push_back(std::move(part));
  }
  return parts;
}

double BandAreaWithParts(const Polygon& region, const std::vector<Polygon>& parts,
                         const Vec2& across, double lo_m, double hi_m) {
  if (hi_m <= lo_m) return 0.0;
  double area = SlabArea(region, across, lo_m, hi_m);
  for (const Polygon& part : parts) area -= SlabArea(part, across, lo_m, hi_m);
  return std::max(area, 0.0);
}

}  // namespace

double BandArea(const PondSnapshot& pond, const geom::CcwPolygon& region, const Vec2& across,
                double lo_m, double hi_m) {
  return BandAreaWithParts(region, ObstacleParts(pond, region), across, lo_m, hi_m);
}

Allocation AllocateStrips(const PondSnapshot& pond, const SurveyDef& survey,
                          std::span<const AgentSpec> agents) {
  if (survey.region.size() < 3 || geom::Area(survey.region) <= 0.0) {
    throw std::invalid_argument("AllocateStrips: the survey region needs 3 vertices and an area");
  }
  Allocation alloc;
  alloc.sweep_angle_rad =
      survey.sweep_angle_rad ? *survey.sweep_angle_rad : geom::MinWidthSweepAngle(survey.region);
  alloc.along = geom::UnitFromAngle(alloc.sweep_angle_rad);
  alloc.across = Vec2{-alloc.along.y, alloc.along.x};
  const std::vector<std::size_t> order = AgentsAcross(agents, alloc.across);
  if (order.empty()) throw std::invalid_argument("AllocateStrips: no agent has range_m > 0");

  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec2& v : survey.region) {
    lo = std::min(lo, geom::Dot(alloc.across, v));
    hi = std::max(hi, geom::Dot(alloc.across, v));
  }
  const geom::CcwPolygon& region = survey.region;
  const std::vector<Polygon> parts = ObstacleParts(pond, region);
  auto band_area = [&](double a, double b) {
    return BandAreaWithParts(region, parts, alloc.across, a, b);
  };
  alloc.total_area_m2 = band_area(lo, hi);
  double total_range = 0.0;
  for (std::size_t i : order) total_range += agents[i].range_m;

  // cut k sits where the area below it is the share of the first k agents (bisection)
  double cut = lo;
  double cumulative_range = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const AgentSpec& agent = agents[order[k]];
    cumulative_range += agent.range_m;
    double next = hi;
    if (k + 1 < order.size()) {
      const double target = alloc.total_area_m2 * cumulative_range / total_range;
      double a = cut;
      double b = hi;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        if (band_area(lo, m) < target) {
          a = m;
        } else {
          b = m;
        }
      }
      next = 0.5 * (a + b);
    }
    alloc.bands.push_back({agent.id, cut, next, band_area(cut, next)});
    cut = next;
  }
  return alloc;
}

std::vector<LaneSegment> SplitRemainingLanes(std::span<const LaneSegment> lanes,
                                             std::span<const std::uint32_t> done_lane_ids,
                                             std::span<const AgentSpec> agents,
                                             const Vec2& across) {
  const std::vector<std::size_t> order = AgentsAcross(agents, across);
  if (order.empty()) throw std::invalid_argument("SplitRemainingLanes: no agent has range_m > 0");
  const std::set<std::uint32_t> done(done_lane_ids.begin(), done_lane_ids.end());

  // remaining lanes grouped by line, lines sorted across the sweep
  std::map<std::uint32_t, std::vector<LaneSegment>> by_line;
  std::map<std::uint32_t, double> line_offset;
  for (const LaneSegment& lane : lanes) {
    if (done.count(lane.id) != 0) continue;
    by_line[lane.line].push_back(lane);
    line_offset[lane.line] = lane.offset_m;
  }
  std::vector<std::uint32_t> lines;
  for (const auto& [line, segs] : by_line) lines.push_back(line);
  std::stable_sort(lines.begin(), lines.end(), [&](std::uint32_t a, std::uint32_t b) {
    return line_offset[a] < line_offset[b];
  });
  std::vector<double> line_length;
  double total_length = 0.0;
  for (std::uint32_t line : lines) {
    double len = 0.0;
    for (const LaneSegment& s : by_line[line]) len += s.length_m();
    line_length.push_back(len);
    total_length += len;
  }
  double total_range = 0.0;
  for (std::size_t i : order) total_range += agents[i].range_m;

  // whole lines go to the agent whose cumulative share their midpoint falls in
  std::vector<LaneSegment> out;
  double before = 0.0;
  std::size_t k = 0;
  double share_end = total_length * agents[order[0]].range_m / total_range;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double mid = before + 0.5 * line_length[i];
    while (k + 1 < order.size() && mid > share_end) {
      ++k;
      share_end += total_length * agents[order[k]].range_m / total_range;
    }
    for (LaneSegment s : by_line[lines[i]]) {
      s.agent_id = agents[order[k]].id;
      out.push_back(s);
    }
    before += line_length[i];
  }
  return out;
}

}  // namespace swima::planner
