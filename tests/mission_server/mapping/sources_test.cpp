#include "swima/mapping/sources.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "swima/mapping/metrics.h"
#include "test_fields.h"

namespace swima::mapping {
namespace {

FieldEstimate FromTruth(const Grid& grid, const test::PlumeField& field) {
  FieldEstimate e;
  e.mean = test::TruthOn(grid, field);
  e.variance.assign(grid.size(), 0.0);
  e.background = field.background;
  return e;
}

TEST(EstimateSources, FindsPlumeCentresBetweenCellCentres) {
  const Grid grid = test::RectGrid(2.5, 1.7);
  const test::PlumeField field = test::TwoPlumes();  // centres off the cell centres
  const std::vector<SourceEstimate> s = EstimateSources(grid, FromTruth(grid, field));
  ASSERT_EQ(s.size(), 2U);
  // strongest first; the quadratic fit does much better than the 5 cm cells
  EXPECT_NEAR(s[0].x_m, 0.70, 0.005);
  EXPECT_NEAR(s[0].y_m, 0.55, 0.005);
  EXPECT_NEAR(s[1].x_m, 1.75, 0.005);
  EXPECT_NEAR(s[1].y_m, 1.15, 0.005);
  EXPECT_NEAR(s[0].strength, 1.0, 0.02);
  EXPECT_NEAR(s[1].strength, 0.8, 0.03);  // plus the first plume's tail
  EXPECT_NEAR(s[0].spread_m, 0.18, 0.02);
  EXPECT_NEAR(s[1].spread_m, 0.25, 0.03);
}

TEST(EstimateSources, ThresholdAndSuppression) {
  const Grid grid = test::RectGrid(2.5, 1.7);
  test::PlumeField field;
  field.background = 0.0;
  field.plumes = {{0.6, 0.8, 1.0, 0.2}, {1.9, 0.8, 0.2, 0.2}, {0.85, 0.8, 0.5, 0.05}};
  FieldEstimate e = FromTruth(grid, field);
  SourceParams p;
  p.threshold_fraction = 0.3;    // the 0.2 plume is below 0.3 of the peak
  p.suppression_radius_m = 0.3;  // the narrow bump 0.25 m from the big one is suppressed
  std::vector<SourceEstimate> s = EstimateSources(grid, e, p);
  ASSERT_EQ(s.size(), 1U);
  EXPECT_NEAR(s[0].x_m, 0.6, 0.02);
  p.threshold_fraction = 0.1;
  p.suppression_radius_m = 0.1;
  s = EstimateSources(grid, e, p);
  ASSERT_EQ(s.size(), 3U);
  p.max_sources = 2;
  EXPECT_EQ(EstimateSources(grid, e, p).size(), 2U);
}

TEST(EstimateSources, FlatFieldHasNoSources) {
  const Grid grid = test::RectGrid(1.0, 1.0);
  test::PlumeField field;
  field.background = 0.2;
  field.plumes = {{0.5, 0.5, 0.02, 0.2}};  // below min_strength
  EXPECT_TRUE(EstimateSources(grid, FromTruth(grid, field)).empty());
  FieldEstimate wrong;
  wrong.mean.assign(3, 0.0);
  EXPECT_THROW(EstimateSources(grid, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace swima::mapping
