#include "swima/mapping/targets.h"

#include <gtest/gtest.h>

#include "geom/vec2.h"
#include "test_fields.h"

namespace swima::mapping {
namespace {

TEST(InformativeTargets, MaxVarianceGoesWhereNoOneSampledAndSpreadsOut) {
  const Grid grid = test::RectGrid(2.5, 1.7);
  FieldMapper mapper(grid);
  test::LaneSurvey survey;
  survey.max_x_m = 1.25;  // the left half surveyed
  mapper.AddSamples(test::Lanes(test::TwoPlumes(), survey));
  mapper.Update();
  TargetParams p;
  p.count = 6;
  p.min_separation_m = 0.3;
  const std::vector<Target> t = InformativeTargets(grid, mapper.estimate(), p);
  ASSERT_EQ(t.size(), 6U);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_GT(t[i].x_m, 1.4) << i;  // all in the unsurveyed half
    EXPECT_TRUE(grid.Masked(t[i].cell));
    if (i > 0) {
      EXPECT_LE(t[i].score, t[i - 1].score);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(geom::Distance({t[i].x_m, t[i].y_m}, {t[j].x_m, t[j].y_m}), 0.3);
    }
  }
}

TEST(InformativeTargets, ExpectedImprovementLooksNearThePeak) {
  // the whole region sparsely sampled (lanes 0.36 m apart): the peak is known roughly
  const Grid grid = test::RectGrid(2.5, 1.7);
  FieldMapper mapper(grid);
  test::LaneSurvey survey;
  survey.lane_spacing_m = 0.36;
  survey.step_m = 0.01;
  mapper.AddSamples(test::Lanes(test::TwoPlumes(), survey));
  mapper.Update();
  TargetParams p;
  p.count = 3;
  p.min_separation_m = 0.1;
  p.criterion = TargetCriterion::kExpectedImprovement;
  const std::vector<Target> t = InformativeTargets(grid, mapper.estimate(), p);
  ASSERT_FALSE(t.empty());
  EXPECT_LT(geom::Distance({t[0].x_m, t[0].y_m}, {0.70, 0.55}), 0.25);
  EXPECT_GT(t[0].score, 0.0);
}

}  // namespace
}  // namespace swima::mapping
