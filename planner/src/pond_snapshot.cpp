#include "swima/planner/pond_snapshot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "geom/line_intervals.h"
#include "geom/shapes.h"

namespace swima::planner {

using geom::Polygon;
using geom::Vec2;

namespace {

constexpr double kGridExtraMargin_m = 0.05;  // queries with extra margin up to this use the grid
constexpr double kMaxCells = 250000.0;
// 1e-9 m of slack keeps FreeRadius a strict lower bound despite rounding
constexpr double kFreeRadiusSlack_m = 1e-9;

// Does the segment a-b touch the axis-aligned box [lo, hi]? (Liang-Barsky)
bool SegmentTouchesBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const auto at = [axis](Vec2 v) { return axis == 0 ? v.x : v.y; };
    if (std::abs(at(d)) < 1e-15) {
      if (at(a) < at(lo) || at(a) > at(hi)) return false;
      continue;
    }
    double ta = (at(lo) - at(a)) / at(d);
    double tb = (at(hi) - at(a)) / at(d);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

PondDef MakeDefaultPondDef() {
  PondDef def;
  def.boundary = geom::MakeRoundedRectangle({2.0, 1.5}, 4.0, 3.0, 0.4, 8);
  def.obstacles.push_back(geom::MakeRectangle({2.0, 1.5}, 0.6, 0.4));
  def.clearance_m = 0.03;
  return def;
}

PondSnapshot::PondSnapshot(PondDef def)
    : boundary_(std::move(def.boundary)), clearance_m_(def.clearance_m) {
  if (boundary_.size() < 3 || geom::Area(boundary_) <= 0.0) {
    throw std::invalid_argument("PondSnapshot: the boundary needs at least 3 vertices and an area");
  }
  if (!(clearance_m_ >= 0.0)) {
    throw std::invalid_argument("PondSnapshot: clearance_m must be >= 0, got " +
                                std::to_string(clearance_m_));
  }
  for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
    if (def.obstacles[i].size() < 3) {
      throw std::invalid_argument("PondSnapshot: obstacle " + std::to_string(i) +
                                  " has fewer than 3 vertices");
    }
    obstacles_.emplace_back(std::move(def.obstacles[i]));
  }
  auto add_edges = [this](const Polygon& p) {
    for (std::size_t i = 0; i < p.size(); ++i) edges_.push_back({p[i], p[(i + 1) % p.size()]});
  };
  add_edges(boundary_);
  for (const Polygon& o : obstacles_) add_edges(o);
  all_edges_.resize(edges_.size());
  std::iota(all_edges_.begin(), all_edges_.end(), 0u);
  bounds_ = geom::BoundingBox(boundary_);
  BuildGrid();
}

void PondSnapshot::BuildGrid() {
  grid_margin_m_ = clearance_m_ + kGridExtraMargin_m;
  // cells no smaller than the grid margin, and at most ~kMaxCells of them
  const double cell_m =
      std::max(grid_margin_m_, std::sqrt(bounds_.width() * bounds_.height() / kMaxCells));
  grid_ = {bounds_.min, cell_m, std::max(1, static_cast<int>(std::ceil(bounds_.width() / cell_m))),
           std::max(1, static_cast<int>(std::ceil(bounds_.height() / cell_m)))};
  const std::size_t cells = grid_.size();
  const Vec2 margin{grid_margin_m_, grid_margin_m_};
  std::vector<std::vector<std::uint32_t>> lists(cells);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const geom::Segment& edge = edges_[e];
    const geom::Box box = geom::BoundingBox({edge.a, edge.b});
    const int c0 = std::clamp(grid_.ColumnOf(box.min.x - grid_margin_m_), 0, grid_.nx - 1);
    const int c1 = std::clamp(grid_.ColumnOf(box.max.x + grid_margin_m_), 0, grid_.nx - 1);
    const int r0 = std::clamp(grid_.RowOf(box.min.y - grid_margin_m_), 0, grid_.ny - 1);
    const int r1 = std::clamp(grid_.RowOf(box.max.y + grid_margin_m_), 0, grid_.ny - 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Vec2 cell_lo = grid_.origin + Vec2{c * grid_.cell_m, r * grid_.cell_m};
        const Vec2 cell_hi = cell_lo + Vec2{grid_.cell_m, grid_.cell_m};
        if (SegmentTouchesBox(edge.a, edge.b, cell_lo - margin, cell_hi + margin)) {
          lists[grid_.Index(c, r)].push_back(static_cast<std::uint32_t>(e));
        }
      }
    }
  }
  cell_kind_.assign(cells, CellKind::kMixed);
  cell_edge_begin_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < cells; ++i) {
    cell_edge_begin_[i + 1] = cell_edge_begin_[i] + static_cast<std::uint32_t>(lists[i].size());
    if (lists[i].empty()) {
      cell_kind_[i] = InWater(grid_.CellCentre(i)) ? CellKind::kFree : CellKind::kBlocked;
    }
  }
  cell_edges_.reserve(cell_edge_begin_.back());
  for (const auto& l : lists) cell_edges_.insert(cell_edges_.end(), l.begin(), l.end());
  BuildDepth();
}

// Chebyshev distance transform (two passes, 8 neighbours, unit steps: exact for that metric)
// seeded by every cell that is not free; cells outside the grid count as not free.
void PondSnapshot::BuildDepth() {
  const int rows = grid_.ny;
  const int cols = grid_.nx;
  const auto at = [this](int r, int c) { return grid_.Index(c, r); };
  cell_depth_.assign(cell_kind_.size(), 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (cell_kind_[at(r, c)] != CellKind::kFree) continue;
      const int border = std::min(std::min(r, c), std::min(rows - 1 - r, cols - 1 - c)) + 1;
      cell_depth_[at(r, c)] = static_cast<std::uint16_t>(std::min(border, 60000));
    }
  }
  auto relax = [&](int r, int c, int nr, int nc) {
    if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) return;
    std::uint16_t& d = cell_depth_[at(r, c)];
    const std::uint16_t n = cell_depth_[at(nr, nc)];
    if (n + 1 < d) d = static_cast<std::uint16_t>(n + 1);
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      relax(r, c, r - 1, c - 1);
      relax(r, c, r - 1, c);
      relax(r, c, r - 1, c + 1);
      relax(r, c, r, c - 1);
    }
  }
  for (int r = rows - 1; r >= 0; --r) {
    for (int c = cols - 1; c >= 0; --c) {
      relax(r, c, r + 1, c + 1);
      relax(r, c, r + 1, c);
      relax(r, c, r + 1, c - 1);
      relax(r, c, r, c + 1);
    }
  }
}

bool PondSnapshot::InWater(const Vec2& point) const {
  if (!geom::PointInPolygon(point, boundary_)) return false;
  for (const Polygon& o : obstacles_) {
    if (geom::PointInPolygon(point, o)) return false;
  }
  return true;
}

bool PondSnapshot::IsFreeBruteForce(const Vec2& point, double margin_m) const {
  for (const geom::Segment& e : edges_) {
    if (geom::DistanceToSegment(point, e.a, e.b) < margin_m) return false;
  }
  return InWater(point);
}

bool PondSnapshot::IsFree(const Vec2& point, double extra_margin_m) const {
  const double margin = clearance_m_ + extra_margin_m;
  if (!InBounds(point)) return false;
  if (margin > grid_margin_m_ || extra_margin_m < 0.0) return IsFreeBruteForce(point, margin);
  const std::size_t cell = CellOf(point);
  switch (cell_kind_[cell]) {
    case CellKind::kFree:
      return true;
    case CellKind::kBlocked:
      return false;
    case CellKind::kMixed:
      break;
  }
  for (std::uint32_t k = cell_edge_begin_[cell]; k < cell_edge_begin_[cell + 1]; ++k) {
    const geom::Segment& e = edges_[cell_edges_[k]];
    if (geom::DistanceToSegment(point, e.a, e.b) < margin) return false;
  }
  return InWater(point);
}

bool PondSnapshot::InBounds(Vec2 point) const {
  return std::isfinite(point.x) && std::isfinite(point.y) && point.x >= bounds_.min.x &&
         point.y >= bounds_.min.y && point.x <= bounds_.max.x && point.y <= bounds_.max.y;
}

std::size_t PondSnapshot::CellOf(Vec2 point) const {
  // the box's far edges belong to the last column and row
  return grid_.Index(std::min(grid_.ColumnOf(point.x), grid_.nx - 1),
                     std::min(grid_.RowOf(point.y), grid_.ny - 1));
}

double PondSnapshot::FreeRadius(const Vec2& point, double extra_margin_m) const {
  const double margin = clearance_m_ + extra_margin_m;
  if (!InBounds(point)) return -1.0;
  // distance to every wall >= d and in water: all points within d - max(margin, 0) keep margin
  if (margin > grid_margin_m_ || extra_margin_m < 0.0) {
    return FreeRadiusAmong(point, margin, std::numeric_limits<double>::infinity(),
                           all_edges_.data(), all_edges_.size());
  }
  const std::size_t cell = CellOf(point);
  switch (cell_kind_[cell]) {
    case CellKind::kFree:
      // every wall is more than grid_margin + (depth - 1) * cell away (see BuildDepth)
      return std::max(0.0, grid_margin_m_ + (cell_depth_[cell] - 1) * grid_.cell_m -
                               std::max(margin, 0.0) - kFreeRadiusSlack_m);
    case CellKind::kBlocked:
      return -1.0;
    case CellKind::kMixed:
      break;
  }
  // walls not listed for the cell are more than grid_margin from it
  const std::uint32_t first = cell_edge_begin_[cell];
  return FreeRadiusAmong(point, margin, grid_margin_m_, cell_edges_.data() + first,
                         cell_edge_begin_[cell + 1] - first);
}

double PondSnapshot::FreeRadiusAmong(const Vec2& point, double margin_m, double far_m,
                                     const std::uint32_t* ids, std::size_t count) const {
  double d = far_m;
  for (std::size_t k = 0; k < count; ++k) {
    const geom::Segment& e = edges_[ids[k]];
    const double de = geom::DistanceToSegment(point, e.a, e.b);
    if (de < margin_m) return -1.0;
    d = std::min(d, de);
  }
  if (!InWater(point)) return -1.0;
  return std::max(0.0, d - std::max(margin_m, 0.0) - kFreeRadiusSlack_m);
}

bool PondSnapshot::SamplesFree(const Vec2& a, const Vec2& b, double step_m,
                               double extra_margin_m) const {
  const double len = geom::Length(b - a);
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / step_m)));
  const double ds = len / static_cast<double>(n);
  for (std::size_t i = 0; i <= n;) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / static_cast<double>(n));
    const double r = FreeRadius(p, extra_margin_m);
    if (r < 0.0) return false;
    // samples i + 1 .. i + k lie within k * ds <= r of this one
    const double k = ds > 0.0 ? std::floor(r / ds) : 0.0;
    i += 1 + (k >= static_cast<double>(n - i) ? n - i : static_cast<std::size_t>(k));
  }
  return true;
}

double PondSnapshot::SignedDistance(const Vec2& point) const {
  double d = std::numeric_limits<double>::infinity();
  for (const geom::Segment& e : edges_) d = std::min(d, geom::DistanceToSegment(point, e.a, e.b));
  return InWater(point) ? d : -d;
}

std::vector<geom::Interval> PondSnapshot::FreeIntervals(const Vec2& origin, const Vec2& dir,
                                                        double extra_margin_m) const {
  const double margin = clearance_m_ + extra_margin_m;
  std::vector<geom::Interval> water = geom::LinePolygonIntervals(boundary_, origin, dir);
  std::vector<geom::Interval> blocked;
  for (const Polygon& o : obstacles_) {
    const auto inside = geom::LinePolygonIntervals(o, origin, dir);
    blocked.insert(blocked.end(), inside.begin(), inside.end());
  }
  if (margin > 0.0) {
    for (const geom::Segment& e : edges_) {
      if (auto iv = geom::LineCapsuleInterval(origin, dir, e.a, e.b, margin))
        blocked.push_back(*iv);
    }
  }
  return geom::SubtractIntervals(water, blocked);
}

}  // namespace swima::planner
