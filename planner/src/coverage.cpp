#include "swima/planner/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "geom/line_intervals.h"

namespace swima::planner {

using geom::Interval;
using geom::Vec2;

std::vector<LaneSegment> BuildBandLanes(const PondSnapshot& pond, const SurveyDef& survey,
                                        const Allocation& alloc, const Band& band,
                                        const LaneParams& params, std::uint32_t first_line,
                                        std::uint32_t first_id) {
  std::vector<LaneSegment> lanes;
  const double width = band.hi_m - band.lo_m;
  if (width <= 0.0 || survey.swath_m <= 0.0) return lanes;
  const auto count =
      static_cast<std::uint32_t>(std::max(1.0, std::ceil(width / survey.swath_m - 1e-9)));
  const double spacing = width / count;
  std::uint32_t id = first_id;
  for (std::uint32_t j = 0; j < count; ++j) {
    const double offset = band.lo_m + spacing * (j + 0.5);
    const Vec2 origin = alloc.across * offset;
    // free water along the whole line (for turn room) and the surveyable part of it
    const std::vector<Interval> free =
        pond.FreeIntervals(origin, alloc.along, params.extra_margin_m);
    const std::vector<Interval> lane = geom::IntersectIntervals(
        geom::LinePolygonIntervals(survey.region, origin, alloc.along), free);
    for (const Interval& piece : lane) {
      const auto host = std::find_if(free.begin(), free.end(), [&](const Interval& f) {
        return f.lo <= piece.lo + 1e-9 && piece.hi <= f.hi + 1e-9;
      });
      if (host == free.end()) continue;
      const double lo = std::max(piece.lo, host->lo + params.turn_room_m);
      const double hi = std::min(piece.hi, host->hi - params.turn_room_m);
      if (hi - lo < params.min_lane_length_m) continue;
      LaneSegment seg;
      seg.id = id++;
      seg.line = first_line + j;
      seg.agent_id = band.agent_id;
      seg.offset_m = offset;
      seg.a = origin + alloc.along * lo;
      seg.b = origin + alloc.along * hi;
      lanes.push_back(seg);
    }
  }
  return lanes;
}

namespace {

struct OrderCost {
  std::span<const double> offsets;
  double min_jump;
  double Step(std::size_t i, std::size_t j) const {
    const double w = std::abs(offsets[i] - offsets[j]);
    return w >= min_jump - 1e-9 ? w : w + 2.0 * min_jump;  // a loop turn costs about 4R more
  }
  double Total(std::span<const std::size_t> order) const {
    double c = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k) c += Step(order[k - 1], order[k]);
    return c;
  }
};

std::vector<std::size_t> GreedyPasses(std::span<const double> offsets, double min_jump) {
  std::vector<std::size_t> by_offset(offsets.size());
  std::iota(by_offset.begin(), by_offset.end(), std::size_t{0});
  std::stable_sort(by_offset.begin(), by_offset.end(),
                   [&](std::size_t a, std::size_t b) { return offsets[a] < offsets[b]; });
  std::vector<bool> used(offsets.size(), false);
  std::vector<std::size_t> order;
  while (order.size() < offsets.size()) {
    // start a pass: the lowest unused line a turn away from the last one, else the lowest unused
    std::size_t start = offsets.size();
    for (std::size_t k : by_offset) {
      if (used[k]) continue;
      if (start == offsets.size()) start = k;
      if (order.empty() || std::abs(offsets[k] - offsets[order.back()]) >= min_jump - 1e-9) {
        start = k;
        break;
      }
    }
    used[start] = true;
    order.push_back(start);
    for (std::size_t k : by_offset) {
      if (!used[k] && offsets[k] >= offsets[order.back()] + min_jump - 1e-9) {
        used[k] = true;
        order.push_back(k);
      }
    }
  }
  return order;
}

void Search(const OrderCost& cost, std::vector<std::size_t>& current, std::vector<bool>& used,
            double so_far, double& best_cost, std::vector<std::size_t>& best) {
  const std::size_t n = used.size();
  if (current.size() == n) {
    if (so_far < best_cost - 1e-12) {
      best_cost = so_far;
      best = current;
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (used[k]) continue;
    const double c = current.empty() ? 0.0 : so_far + cost.Step(current.back(), k);
    if (c >= best_cost - 1e-12) continue;
    used[k] = true;
    current.push_back(k);
    Search(cost, current, used, c, best_cost, best);
    current.pop_back();
    used[k] = false;
  }
}

}  // namespace

std::vector<std::size_t> OrderLines(std::span<const double> offsets, double min_jump_m) {
  const OrderCost cost{offsets, min_jump_m};
  std::vector<std::size_t> best = GreedyPasses(offsets, min_jump_m);
  if (offsets.size() <= 9 && offsets.size() > 2) {
    double best_cost = cost.Total(best);
    std::vector<std::size_t> current;
    std::vector<bool> used(offsets.size(), false);
    Search(cost, current, used, 0.0, best_cost, best);
  }
  return best;
}

std::size_t CountLoopTurns(std::span<const double> offsets, std::span<const std::size_t> order,
                           double min_jump_m) {
  std::size_t loops = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (std::abs(offsets[order[k]] - offsets[order[k - 1]]) < min_jump_m - 1e-9) ++loops;
  }
  return loops;
}

}  // namespace swima::planner
