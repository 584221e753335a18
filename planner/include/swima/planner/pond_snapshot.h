// An immutable picture of the pond the planner plans in: walls, obstacles, clearance margin.
#pragma once

#include <cstdint>
#include <vector>

#include "geom/box.h"
#include "geom/ccw_polygon.h"
#include "geom/grid_spec.h"
#include "geom/interval.h"
#include "geom/polygon.h"
#include "geom/segment.h"
#include "geom/vec2.h"

namespace swima::planner {

// What a pond is made of. Vertices in metres, any orientation (the snapshot normalises them).
struct PondDef {
  geom::Polygon boundary;                // the water's edge
  std::vector<geom::Polygon> obstacles;  // islands, posts, docks
  double clearance_m = 0.03;             // Swima half-length (0.02 m) plus a safety margin
};

PondDef MakeDefaultPondDef();  // 4 m x 3 m rounded pond, 0.6 m x 0.4 m obstacle in the middle

// Immutable after construction, so every const member may be read from many threads at once.
// A uniform grid remembers which cells are plainly free or plainly blocked, so that the dense
// path checks (every few millimetres) cost a table look-up away from walls.
class PondSnapshot {
 public:
  // Throws std::invalid_argument for a degenerate boundary or a negative clearance.
  explicit PondSnapshot(PondDef def);

  const geom::CcwPolygon& boundary() const { return boundary_; }
  const std::vector<geom::CcwPolygon>& obstacles() const { return obstacles_; }
  double clearance_m() const { return clearance_m_; }
  const geom::Box& bounds() const { return bounds_; }  // the boundary's bounding box

  // True when the point is in open water, at least clearance + extra_margin from every wall and
  // obstacle edge.
  bool IsFree(const geom::Vec2& point, double extra_margin_m = 0.0) const;
  // IsFree with a free radius: negative exactly when IsFree(point, extra_margin_m) is false, else
  // a radius r >= 0 such that every point within r of `point` is free with the same margin (a
  // lower bound of the clearance left, from the grid: exact near walls, the cell's distance from
  // the nearest wall cell in open water). Dense checks skip the samples within r of a checked one.
  double FreeRadius(const geom::Vec2& point, double extra_margin_m = 0.0) const;
  // True when every one of the n + 1 evenly spaced samples a + (b - a) * i / n (n = ceil(|b - a| /
  // step_m), at least 1) is IsFree with extra_margin_m: the same answer as testing them all, from
  // the few that are not within the free radius of an earlier one.
  bool SamplesFree(const geom::Vec2& a, const geom::Vec2& b, double step_m,
                   double extra_margin_m = 0.0) const;
  // Signed distance to the nearest wall or obstacle edge: positive in water, negative inside an
  // obstacle or outside the boundary. Brute force over all edges.
  double SignedDistance(const geom::Vec2& point) const;
  // Parameter intervals of the line origin + t * dir (unit dir) that are free with the margin
  // clearance + extra_margin (exact, from capsules around every edge).
  std::vector<geom::Interval> FreeIntervals(const geom::Vec2& origin, const geom::Vec2& dir,
                                            double extra_margin_m = 0.0) const;

 private:
  enum class CellKind : std::uint8_t { kBlocked, kFree, kMixed };

  bool InWater(const geom::Vec2& point) const;
  // FreeRadius over the walls edges_[ids[0..count)], the nearest one assumed no farther than
  // far_m: -1 when one is within margin_m or the point is on land.
  double FreeRadiusAmong(const geom::Vec2& point, double margin_m, double far_m,
                         const std::uint32_t* ids, std::size_t count) const;
  bool IsFreeBruteForce(const geom::Vec2& point, double margin_m) const;
  // Finite and inside the bounding box.
  bool InBounds(geom::Vec2 point) const;
  // The grid cell holding `point` (inside the bounding box).
  std::size_t CellOf(geom::Vec2 point) const;
  void BuildGrid();
  void BuildDepth();

  geom::CcwPolygon boundary_;
  std::vector<geom::CcwPolygon> obstacles_;
  double clearance_m_;
  std::vector<geom::Segment> edges_;
  std::vector<std::uint32_t> all_edges_;  // 0 .. edges_.size() - 1
  geom::Box bounds_;
  // grid over bounds_, from bounds_.min
  double grid_margin_m_ = 0.0;  // margins up to this use the grid
  geom::GridSpec grid_;
  std::vector<CellKind> cell_kind_;
  // per free cell: Chebyshev distance in cells to the nearest cell that is not free (or to the
  // grid's border); every wall is more than grid_margin + (depth - 1) * cell from the cell
  std::vector<std::uint16_t> cell_depth_;
  std::vector<std::uint32_t> cell_edge_begin_;  // CSR offsets into cell_edges_
  std::vector<std::uint32_t> cell_edges_;
};

}  // namespace swima::planner
