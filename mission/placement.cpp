#include "mission/placement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "mission/detail/format.h"
#include "mission/mission_error.h"

namespace swima::mission {

using namespace std::string_literals;
namespace {

using detail::FormatNumber;
using detail::FormatPoint;

// grid placement never looks at more lattice points than this.
constexpr double kMaxGridCandidates = 4e6;

bool NearBox(const geom::Box& box, geom::Vec2 p, double margin) {
  return p.x >= box.min.x - margin && p.x <= box.max.x + margin && p.y >= box.min.y - margin &&
         p.y <= box.max.y + margin;
}

struct GridResult {
  std::vector<geom::Vec2> positions;  // valid lattice points, row by row from the bottom
};

// the valid points of a square lattice of `spacing` centred in the area's bounding box.
GridResult GridCandidates(const PondConfig& pond, const geom::Polygon& area,
                          const Placement& placement, double spacing) {
  const geom::Box box = geom::BoundingBox(area);
  const double width = box.max.x - box.min.x;
  const double height = box.max.y - box.min.y;
  // a hair of slack so that a side of exactly k spacings gets k + 1 points.
  const double nx = std::floor(width / spacing + 1e-9) + 1.0;
  const double ny = std::floor(height / spacing + 1e-9) + 1.0;
  if (nx * ny > kMaxGridCandidates) {
    throw std::invalid_argument("grid spacing "s + FormatNumber(spacing) +
                                " m is too fine for the placement area (over " +
                                FormatNumber(kMaxGridCandidates) + " lattice points)");
  }
  const double x0 = box.min.x + 0.5 * (width - (nx - 1.0) * spacing);
  const double y0 = box.min.y + 0.5 * (height - (ny - 1.0) * spacing);
  const auto cols = static_cast<std::size_t>(nx);
  const auto rows = static_cast<std::size_t>(ny);
  GridResult out;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const geom::Vec2 p{x0 + static_cast<double>(c) * spacing,
                         y0 + static_cast<double>(r) * spacing};
      if (!geom::PointInOrOnPolygon(p, area)) continue;
      if (WhyPositionBlocked(pond, p, placement.clearance_m)) continue;
      out.positions.push_back(p);
    }
  }
  return out;
}

std::vector<StartPose> WithHeading(const std::vector<geom::Vec2>& positions, std::size_t n,
                                   double heading_rad) {
  std::vector<StartPose> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back({positions[i], heading_rad});
  return out;
}

std::vector<StartPose> ExpandGrid(const PondConfig& pond, const Placement& placement,
                                  std::size_t n) {
  const geom::Polygon& area = placement.area    ? *placement.area
                              : pond.start_area ? *pond.start_area
                                                : pond.boundary;
  const std::string area_name = placement.area    ? "agents.placement.area"
                                : pond.start_area ? "pond.start_area"
                                                  : "the pond";
  const double min_spacing = placement.min_spacing_m;
  const std::string limits = FormatNumber(min_spacing) + " m apart and " +
                             FormatNumber(placement.clearance_m) + " m from walls and obstacles";

  // a fixed spacing: the first n valid lattice points.
  if (placement.spacing_m) {
    const double spacing = *placement.spacing_m;
    if (spacing < min_spacing) {
      throw std::invalid_argument("grid spacing "s + FormatNumber(spacing) +
                                  " m is below min_spacing_m " + FormatNumber(min_spacing) + " m");
    }
    const GridResult grid = GridCandidates(pond, area, placement, spacing);
    if (grid.positions.size() < n) {
      throw std::invalid_argument("cannot place "s + std::to_string(n) + " agents on a " +
                                  FormatNumber(spacing) + " m grid in " + area_name + ": only " +
                                  std::to_string(grid.positions.size()) + " positions fit " +
                                  limits);
    }
    return WithHeading(grid.positions, n, placement.heading_rad);
  }

  // the largest spacing that fits n: start from area / n and shrink towards the minimum.
  const double area_m2 = geom::Area(area);
  double spacing = std::max(min_spacing, std::sqrt(area_m2 / static_cast<double>(n)));
  std::size_t best_count = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const GridResult grid = GridCandidates(pond, area, placement, spacing);
    best_count = std::max(best_count, grid.positions.size());
    if (grid.positions.size() >= n) return WithHeading(grid.positions, n, placement.heading_rad);
    if (spacing <= min_spacing) break;
    // shrink by the shortfall, at least 2 % and at most half.
    const double ratio = static_cast<double>(grid.positions.size()) / static_cast<double>(n);
    const double factor = std::clamp(std::sqrt(ratio) * 0.99, 0.5, 0.98);
    spacing = std::max(min_spacing, spacing * factor);
  }
  throw std::invalid_argument("cannot place "s + std::to_string(n) + " agents in " + area_name +
                              ": at most " + std::to_string(best_count) + " positions fit " +
                              limits);
}

std::vector<StartPose> ExpandLine(const PondConfig& pond, const Placement& placement,
                                  std::size_t n) {
  const geom::Vec2 from = placement.line_from_m;
  const geom::Vec2 to = placement.line_to_m;
  const double length = geom::Distance(from, to);
  if (n > 1) {
    const double gap = length / static_cast<double>(n - 1);
    if (gap < placement.min_spacing_m) {
      const auto fit = static_cast<std::size_t>(std::floor(length / placement.min_spacing_m)) + 1;
      throw std::invalid_argument("cannot place "s + std::to_string(n) + " agents on a " +
                                  FormatNumber(length) + " m line " + FormatPoint(from) + " to " +
                                  FormatPoint(to) + ": at most " + std::to_string(fit) + " fit " +
                                  FormatNumber(placement.min_spacing_m) + " m apart");
    }
  }
  std::vector<StartPose> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.5 : static_cast<double>(i) / static_cast<double>(n - 1);
    const geom::Vec2 p = from + (to - from) * t;
    if (const auto why = WhyPositionBlocked(pond, p, placement.clearance_m)) {
      throw std::invalid_argument("cannot place "s + std::to_string(n) +
                                  " agents on the line: agent " + std::to_string(i) + " at " +
                                  FormatPoint(p) + " is " + *why);
    }
    out.push_back({p, placement.heading_rad});
  }
  return out;
}

std::vector<StartPose> ExpandExplicit(const PondConfig& pond, const Placement& placement,
                                      std::size_t n) {
  if (n > placement.poses.size()) {
    throw std::invalid_argument("cannot place "s + std::to_string(n) +
                                " agents: the explicit placement lists only " +
                                std::to_string(placement.poses.size()) + " poses");
  }
  std::vector<StartPose> out(placement.poses.begin(),
                             placement.poses.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<geom::Vec2> positions;
  positions.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto why = WhyPositionBlocked(pond, out[i].position_m, placement.clearance_m)) {
      throw std::invalid_argument("pose "s + std::to_string(i) + " at " +
                                  FormatPoint(out[i].position_m) + " is " + *why);
    }
    positions.push_back(out[i].position_m);
  }
  if (const auto pair = FindTooClosePair(positions, placement.min_spacing_m)) {
    throw std::invalid_argument(
        "poses "s + std::to_string(pair->first) + " and " + std::to_string(pair->second) + " are " +
        FormatNumber(geom::Distance(positions[pair->first], positions[pair->second])) +
        " m apart (min_spacing_m " + FormatNumber(placement.min_spacing_m) + ")");
  }
  return out;
}

}  // namespace

std::optional<std::string> WhyPositionBlocked(const PondConfig& pond, geom::Vec2 position,
                                              double clearance_m) {
  if (!geom::PointInPolygon(position, pond.boundary)) return "outside the pond";
  for (const Obstacle& obstacle : pond.obstacles) {
    if (geom::PointInPolygon(position, obstacle.polygon)) {
      return "inside obstacle '"s + obstacle.name + "'";
    }
  }
  const double wall_m = geom::DistanceToBoundary(position, pond.boundary);
  if (wall_m < clearance_m) {
    return "only "s + FormatNumber(wall_m) + " m from the pond wall (clearance_m " +
           FormatNumber(clearance_m) + ")";
  }
  for (const Obstacle& obstacle : pond.obstacles) {
    if (!NearBox(geom::BoundingBox(obstacle.polygon), position, clearance_m)) continue;
    const double d = geom::DistanceToBoundary(position, obstacle.polygon);
    if (d < clearance_m) {
      return "only "s + FormatNumber(d) + " m from obstacle '" + obstacle.name + "' (clearance_m " +
             FormatNumber(clearance_m) + ")";
    }
  }
  return std::nullopt;
}

std::optional<std::pair<std::size_t, std::size_t>> FindTooClosePair(
    const std::vector<geom::Vec2>& positions, double min_spacing_m) {
  if (!(min_spacing_m > 0.0) || positions.size() < 2) return std::nullopt;
  struct CellHash {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& c) const {
      return std::hash<std::int64_t>()(c.first * 73856093LL) ^
             std::hash<std::int64_t>()(c.second * 19349663LL);
    }
  };
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>, CellHash>
      cells;
  cells.reserve(positions.size());
  const auto cell_of = [min_spacing_m](geom::Vec2 p) {
    return std::make_pair(static_cast<std::int64_t>(std::floor(p.x / min_spacing_m)),
                          static_cast<std::int64_t>(std::floor(p.y / min_spacing_m)));
  };
  for (std::size_t j = 0; j < positions.size(); ++j) {
    const auto [cx, cy] = cell_of(positions[j]);
    std::optional<std::size_t> closest_earlier;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (std::size_t i : it->second) {
          if (geom::Distance(positions[i], positions[j]) < min_spacing_m &&
              (!closest_earlier || i < *closest_earlier)) {
            closest_earlier = i;
          }
        }
      }
    }
    if (closest_earlier) return std::make_pair(*closest_earlier, j);
    cells[{cx, cy}].push_back(j);
  }
  return std::nullopt;
}

std::vector<StartPose> ExpandPlacement(const PondConfig& pond, const Placement& placement,
                                       std::size_t agent_count) {
  if (agent_count == 0) throw std::invalid_argument("the agent count must be at least 1");
  switch (placement.rule) {
    case PlacementRule::kGrid:
      return ExpandGrid(pond, placement, agent_count);
    case PlacementRule::kLine:
      return ExpandLine(pond, placement, agent_count);
    case PlacementRule::kExplicit:
      return ExpandExplicit(pond, placement, agent_count);
  }
  throw std::invalid_argument("unknown placement rule");
}

std::vector<StartPose> StartPoses(const Mission& mission, std::size_t agent_count) {
  try {
    return ExpandPlacement(mission.pond, mission.agents.placement, agent_count);
  } catch (const std::invalid_argument& e) {
    const SourceMark& m = mission.agents.placement.mark;
    throw MissionError(mission.source_file.string(), m.line, m.column, "agents.count", e.what());
  }
}

std::vector<StartPose> StartPoses(const Mission& mission) {
  return StartPoses(mission, mission.agents.count);
}

}  // namespace swima::mission
