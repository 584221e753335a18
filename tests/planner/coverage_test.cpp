#include "swima/planner/coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "geom/polygon.h"
#include "geom/segment.h"
#include "planner_test_util.h"
#include "swima/planner/allocation.h"

namespace swima::planner {
using geom::Vec2;

namespace {

TEST(OrderLines, SkipPatternKeepsEveryJumpAtLeastTwoRadii) {
  for (std::size_t n : {4u, 5u, 6u, 7u, 9u, 10u, 17u, 40u}) {
    std::vector<double> offsets(n);
    for (std::size_t i = 0; i < n; ++i) offsets[i] = 0.12 * static_cast<double>(i);
    const auto order = OrderLines(offsets, 0.2);  // spacing 0.12 < 2R = 0.2
    ASSERT_EQ(order.size(), n);
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
    EXPECT_EQ(CountLoopTurns(offsets, order, 0.2), 0u) << n << " lines";
  }
}

TEST(OrderLines, FewLinesNeedLoopTurns) {
  const std::vector<double> three = {0.0, 0.1, 0.2};
  EXPECT_EQ(CountLoopTurns(three, OrderLines(three, 0.2), 0.2), 1u);  // no order avoids one
  const std::vector<double> wide = {0.0, 0.25, 0.5};
  const auto order = OrderLines(wide, 0.2);
  EXPECT_EQ(CountLoopTurns(wide, order, 0.2), 0u);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2}));  // plain boustrophedon when wide enough
}

TEST(Coverage, LanesCoverTheRegionLessObstacles) {
  const PondDef def = MakeDefaultPondDef();
  const PondSnapshot pond(def);
  const SurveyDef survey = MakeDefaultSurveyDef();
  const auto agents = test::DefaultAgents(8);
  const Allocation alloc = AllocateStrips(pond, survey, agents);
  std::vector<LaneSegment> lanes;
  for (const Band& b : alloc.bands) {
    const auto l = BuildBandLanes(pond, survey, alloc, b, LaneParams{}, 1000u * b.agent_id,
                                  static_cast<std::uint32_t>(lanes.size()));
    lanes.insert(lanes.end(), l.begin(), l.end());
  }
  // every lane keeps the clearance
  for (const LaneSegment& l : lanes) {
    EXPECT_GE(test::MinClearanceAlong(def, {l.a, l.b}, 0.002), def.clearance_m) << l.id;
  }
  // sample the region less obstacles on a 1 cm grid
  int inside = 0;
  int covered = 0;
  for (double x = 0.005; x < 4.0; x += 0.01) {
    for (double y = 0.005; y < 3.0; y += 0.01) {
      const Vec2 p{x, y};
      if (!geom::PointInPolygon(p, survey.region) || geom::PointInPolygon(p, def.obstacles[0]))
        continue;
      ++inside;
      for (const LaneSegment& l : lanes) {
        if (geom::DistanceToSegment(p, l.a, l.b) <= 0.5 * survey.swath_m) {
          ++covered;
          break;
        }
      }
    }
  }
  const double fraction = static_cast<double>(covered) / inside;
  std::printf("lane coverage of the region less obstacles: %.2f %% (%zu lanes)\n", 100 * fraction,
              lanes.size());
  EXPECT_GE(fraction, 0.97);
}

}  // namespace
}  // namespace swima::planner
