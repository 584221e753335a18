#include "swima/planner/allocation.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "geom/polygon.h"
#include "planner_test_util.h"
#include "swima/planner/coverage.h"

namespace swima::planner {
using geom::Polygon;
using geom::Vec2;

namespace {

// Area of (region \ obstacles) in each band, counted on a 1 cm grid: independent of the clipping.
std::map<std::uint32_t, double> GridAreas(const PondDef& def, const SurveyDef& survey,
                                          const Allocation& alloc) {
  std::map<std::uint32_t, double> areas;
  const double h = 0.01;
  for (double x = -0.5 * h; x < 4.0; x += h) {
    for (double y = -0.5 * h; y < 3.0; y += h) {
      const Vec2 p{x, y};
      if (!geom::PointInPolygon(p, survey.region)) continue;
      bool in_obstacle = false;
      for (const Polygon& o : def.obstacles)
        in_obstacle = in_obstacle || geom::PointInPolygon(p, o);
      if (in_obstacle) continue;
      const double c = geom::Dot(alloc.across, p);
      for (const Band& b : alloc.bands) {
        if (c >= b.lo_m && c < b.hi_m) areas[b.agent_id] += h * h;
      }
    }
  }
  return areas;
}

TEST(Allocation, AreasProportionalToRange) {
  const PondDef def = MakeDefaultPondDef();
  const PondSnapshot pond(def);
  const SurveyDef survey = MakeDefaultSurveyDef();
  const std::vector<AgentSpec> agents = test::DefaultAgents(8);
  const Allocation alloc = AllocateStrips(pond, survey, agents);
  ASSERT_EQ(alloc.bands.size(), 8u);
  EXPECT_NEAR(alloc.sweep_angle_rad, 0.0, 1e-9);  // lanes along the 4 m axis

  double total_range = 0.0;
  for (const AgentSpec& a : agents) total_range += a.range_m;
  const auto grid = GridAreas(def, survey, alloc);
  double grid_total = 0.0;
  for (const auto& [id, area] : grid) grid_total += area;
  EXPECT_NEAR(grid_total, alloc.total_area_m2, 0.01 * alloc.total_area_m2);
  for (const AgentSpec& a : agents) {
    const double want = a.range_m / total_range;
    const double got = grid.at(a.id) / grid_total;
    EXPECT_NEAR(got, want, 0.05 * want) << "agent " << a.id;
  }
  // bands follow the agents' start positions across the sweep
  for (std::size_t i = 0; i < alloc.bands.size(); ++i) {
    EXPECT_EQ(alloc.bands[i].agent_id, agents[i].id);
  }
}

TEST(Allocation, AgentsWithoutRangeGetNothing) {
  const PondSnapshot pond(MakeDefaultPondDef());
  std::vector<AgentSpec> agents = test::DefaultAgents(3);
  agents[1].range_m = 0.0;
  const Allocation alloc = AllocateStrips(pond, MakeDefaultSurveyDef(), agents);
  ASSERT_EQ(alloc.bands.size(), 2u);
  for (auto& a : agents) a.range_m = 0.0;
  EXPECT_THROW(AllocateStrips(pond, MakeDefaultSurveyDef(), agents), std::invalid_argument);
}

TEST(Allocation, ResplitCoversEveryRemainingLaneOnce) {
  const PondSnapshot pond(MakeDefaultPondDef());
  const SurveyDef survey = MakeDefaultSurveyDef();
  const std::vector<AgentSpec> agents = test::DefaultAgents(4);
  const Allocation alloc = AllocateStrips(pond, survey, agents);
  std::vector<LaneSegment> lanes;
  std::uint32_t line = 0;
  for (const Band& b : alloc.bands) {
    auto l = BuildBandLanes(pond, survey, alloc, b, LaneParams{}, line,
                            static_cast<std::uint32_t>(lanes.size()));
    line += 100;
    lanes.insert(lanes.end(), l.begin(), l.end());
  }
  // agent 101 is lost; the first three lanes of everyone's are done
  std::vector<std::uint32_t> done;
  std::map<std::uint32_t, int> seen;
  for (const LaneSegment& l : lanes) {
    if (seen[l.agent_id]++ < 3) done.push_back(l.id);
  }
  std::vector<AgentSpec> survivors = {agents[0], agents[2], agents[3]};
  survivors[1].range_m = 2.0 * survivors[0].range_m;
  survivors[2].range_m = survivors[0].range_m;
  const auto split = SplitRemainingLanes(lanes, done, survivors, alloc.across);
  const std::set<std::uint32_t> done_set(done.begin(), done.end());
  std::set<std::uint32_t> assigned;
  std::map<std::uint32_t, double> length;
  double total = 0.0;
  for (const LaneSegment& l : split) {
    EXPECT_EQ(done_set.count(l.id), 0u);
    EXPECT_TRUE(assigned.insert(l.id).second);
    length[l.agent_id] += l.length_m();
    total += l.length_m();
  }
  EXPECT_EQ(assigned.size() + done.size(), lanes.size());
  // shares follow range (1 : 2 : 1) to within one line's length (whole lines move)
  EXPECT_NEAR(length[survivors[0].id] / total, 0.25, 0.08);
  EXPECT_NEAR(length[survivors[1].id] / total, 0.50, 0.08);
  EXPECT_NEAR(length[survivors[2].id] / total, 0.25, 0.08);
}

}  // namespace
}  // namespace swima::planner
