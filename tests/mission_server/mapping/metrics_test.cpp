#include "swima/mapping/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_fields.h"

namespace swima::mapping {
namespace {

TEST(Metrics, ByHandOnATinyGrid) {
  // 3 x 2 cells of 0.1 m, the cell (2, 1) under a rock: five masked cells
  GridDef def;
  def.region = test::Rectangle(0.0, 0.0, 0.3, 0.2);
  def.obstacles = {test::Rectangle(0.2, 0.1, 0.3, 0.2)};
  def.cell_m = 0.1;
  const Grid grid(def);
  ASSERT_EQ(grid.size(), 6U);
  ASSERT_EQ(grid.masked_count(), 5U);
  const std::vector<double> truth = {0.0, 1.0, 2.0, 3.0, 4.0, 100.0};
  const std::vector<double> estimate = {1.0, 1.0, 0.0, 3.0, 5.0, 0.0};
  // errors over the masked cells: 1, 0, -2, 0, 1 -> mean square 6 / 5; truth range 4
  EXPECT_DOUBLE_EQ(Rmse(grid, estimate, truth), std::sqrt(6.0 / 5.0));
  EXPECT_DOUBLE_EQ(NormalisedRmse(grid, estimate, truth), std::sqrt(6.0 / 5.0) / 4.0);
  EXPECT_DOUBLE_EQ(Rmse(grid, truth, truth), 0.0);

  // coverage: a point at (0.05, 0.05) with swath 0.1 reaches only its own centre; with 0.3
  // (radius 0.15 > 0.1414) its three neighbours too
  const std::vector<geom::Vec2> one = {{0.05, 0.05}};
  EXPECT_DOUBLE_EQ(CoverageFraction(grid, one, 0.1), 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(CoverageFraction(grid, one, 0.3), 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(CoverageFraction(grid, std::vector<geom::Vec2>{}, 0.3), 0.0);

  // source errors: nearest estimate per true source
  const std::vector<geom::Vec2> sources = {{0.0, 0.0}, {1.0, 1.0}};
  std::vector<SourceEstimate> estimates(2);
  estimates[0].x_m = 0.3;
  estimates[0].y_m = 0.4;
  estimates[1].x_m = 1.0;
  estimates[1].y_m = 0.9;
  const std::vector<double> e = SourceErrors(sources, estimates);
  ASSERT_EQ(e.size(), 2U);
  EXPECT_DOUBLE_EQ(e[0], 0.5);
  EXPECT_NEAR(e[1], 0.1, 1e-12);
  EXPECT_TRUE(std::isinf(SourceErrors(sources, {})[0]));

  CoverageMap coverage(grid, 0.3);
  coverage.Add({0.05, 0.05});
  const MapMetrics m = ComputeMetrics(grid, estimate, truth, coverage, sources, estimates);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(6.0 / 5.0));
  EXPECT_DOUBLE_EQ(m.coverage_fraction, 0.8);
  EXPECT_EQ(m.source_errors_m.size(), 2U);
}

TEST(Metrics, RejectsMismatchedGrids) {
  const Grid grid = test::RectGrid(1.0, 1.0, 0.1);
  const std::vector<double> small(5, 0.0), full(grid.size(), 0.0);
  EXPECT_THROW(Rmse(grid, small, full), std::invalid_argument);
  EXPECT_THROW(NormalisedRmse(grid, full, small), std::invalid_argument);
  EXPECT_TRUE(std::isnan(NormalisedRmse(grid, full, full)));  // flat truth
  EXPECT_THROW(CoverageMap(grid, -1.0), std::invalid_argument);
}

TEST(Metrics, CoverageOfDenseLanesAndOfHalfTheRegion) {
  const Grid grid = test::RectGrid(2.5, 1.7);
  test::LaneSurvey survey;  // lanes 0.12 m apart, swath = lane spacing
  const std::vector<Sample> all = test::Lanes(test::TwoPlumes(), survey);
  const double full = CoverageFraction(grid, all, 0.12);
  survey.max_x_m = 1.25;
  const std::vector<Sample> half = test::Lanes(test::TwoPlumes(), survey);
  const double halved = CoverageFraction(grid, half, 0.12);
  std::printf("[mapping] coverage: dense lanes %.4f, half the region %.4f; swath 0.06: %.4f\n",
              full, halved, CoverageFraction(grid, all, 0.06));
  EXPECT_DOUBLE_EQ(full, 1.0);
  EXPECT_NEAR(halved, 0.5, 0.03);
  EXPECT_LT(CoverageFraction(grid, all, 0.06), 0.9);  // a narrow swath leaves gaps
}

}  // namespace
}  // namespace swima::mapping
