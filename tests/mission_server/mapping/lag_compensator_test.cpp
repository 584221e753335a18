#include "swima/mapping/lag_compensator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "swima/mapping/field_mapper.h"
#include "swima/mapping/metrics.h"
#include "swima/mapping/sources.h"
#include "test_fields.h"

namespace swima::mapping {
namespace {

TEST(LagCompensator, MovesReadingsBackAlongTheTrack) {
  LagCompensator lag(0.5);
  // 0.02 m/s along x, a fix every 0.1 s
  Sample s;
  for (int k = 0; k <= 20; ++k) {
    s = {0.02 * 0.1 * k, 1.0, 0.1 * k, 0.0};
    const Sample out = lag.Push(s);
    const double expected_x = k < 5 ? 0.0 : 0.02 * (0.1 * k - 0.5);
    EXPECT_NEAR(out.x_m, expected_x, 1e-12) << k;
    EXPECT_DOUBLE_EQ(out.y_m, 1.0);
    EXPECT_DOUBLE_EQ(out.time_s, s.time_s);
  }
  // between fixes: interpolated
  const Sample out = lag.Push({0.02 * 2.05, 1.0, 2.05, 0.0});
  EXPECT_NEAR(out.x_m, 0.02 * 1.55, 1e-12);
  // out of order: unchanged, counted
  const Sample late = lag.Push({5.0, 5.0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(late.x_m, 5.0);
  EXPECT_EQ(lag.out_of_order(), 1U);
  EXPECT_THROW(LagCompensator(-1.0), std::invalid_argument);
}

TEST(LagCompensator, ImprovesTheMapOfALaggedSurvey) {
  test::LaneSurvey survey;
  survey.lag_s = 0.5;
  const test::PlumeField field = test::TwoPlumes();
  const Grid grid = test::RectGrid(2.5, 1.7);
  const std::vector<Sample> samples = test::Lanes(field, survey);
  FieldMapper raw(grid), compensated(grid);
  LagCompensator lag(0.5);
  for (const Sample& s : samples) {
    raw.AddSample(s);
    compensated.AddSample(lag.Push(s));
  }
  raw.Update();
  compensated.Update();
  const std::vector<double> truth = test::TruthOn(grid, field);
  const std::vector<geom::Vec2> sources = field.Sources();
  const double rmse_raw = Rmse(grid, raw.estimate().mean, truth);
  const double rmse_comp = Rmse(grid, compensated.estimate().mean, truth);
  const std::vector<double> e_raw = SourceErrors(sources, EstimateSources(grid, raw.estimate()));
  const std::vector<double> e_comp =
      SourceErrors(sources, EstimateSources(grid, compensated.estimate()));
  std::printf(
      "[mapping] lag 0.5 s: rmse %.4f raw, %.4f compensated; source errors %.4f / %.4f m "
      "raw, %.4f / %.4f m compensated\n",
      rmse_raw, rmse_comp, e_raw[0], e_raw[1], e_comp[0], e_comp[1]);
  EXPECT_LT(rmse_comp, 0.5 * rmse_raw);
  EXPECT_LT(e_comp[0] + e_comp[1], e_raw[0] + e_raw[1]);
}

}  // namespace
}  // namespace swima::mapping
