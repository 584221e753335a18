#include "swima/mapping/sample_bins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "test_fields.h"

namespace swima::mapping {
namespace {

TEST(SampleBins, BinningIsExact) {
  const Grid grid = test::RectGrid(2.5, 1.7);
  SampleBins bins(grid);
  test::LaneSurvey survey;
  survey.tracker_noise_m = 0.002;
  const std::vector<Sample> samples = test::Lanes(test::TwoPlumes(), survey);
  // the same binning by hand
  std::map<std::size_t, CellStats> expected;
  std::size_t inside = 0;
  for (const Sample& s : samples) {
    const bool in = s.x_m >= 0 && s.y_m >= 0 && s.x_m < 2.5 && s.y_m < 1.7;
    EXPECT_EQ(bins.Add(s), in);
    if (!in) continue;
    ++inside;
    const std::size_t i = static_cast<std::size_t>(std::floor(s.y_m / 0.05)) * 50 +
                          static_cast<std::size_t>(std::floor(s.x_m / 0.05));
    CellStats& c = expected[i];
    ++c.count;
    c.sum += s.value;
    c.sum_sq += s.value * s.value;
  }
  EXPECT_GT(samples.size(), 10000U);
  EXPECT_EQ(bins.accepted(), inside);
  EXPECT_EQ(bins.rejected_outside(), samples.size() - inside);
  std::uint64_t total = 0;
  for (const CellStats& c : bins.cells()) total += c.count;
  EXPECT_EQ(total, inside);
  EXPECT_EQ(bins.visited().size(), expected.size());
  for (const auto& [i, c] : expected) {
    EXPECT_EQ(bins.cell(i).count, c.count);
    EXPECT_NEAR(bins.cell(i).sum, c.sum, 1e-9);
    EXPECT_NEAR(bins.cell(i).sum_sq, c.sum_sq, 1e-9);
  }
}

TEST(SampleBins, KeepsMeanVarianceAndCentroid) {
  const Grid grid = test::RectGrid(1.0, 1.0, 0.1);
  SampleBins bins(grid);
  EXPECT_TRUE(bins.Add({0.12, 0.31, 0.0, 1.0}));
  EXPECT_TRUE(bins.Add({0.18, 0.33, 0.1, 3.0}));
  const CellStats& c = bins.cell(grid.Index(1, 3));
  EXPECT_EQ(c.count, 2U);
  EXPECT_DOUBLE_EQ(c.Mean(), 2.0);
  EXPECT_DOUBLE_EQ(c.Variance(), 1.0);
  EXPECT_NEAR(c.Centroid().x, 0.15, 1e-12);
  EXPECT_NEAR(c.Centroid().y, 0.32, 1e-12);
  EXPECT_EQ(bins.visited().size(), 1U);
}

TEST(SampleBins, CountsRejectedSamples) {
  const Grid grid = test::RectGrid(1.0, 1.0, 0.1);
  SampleBins bins(grid);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(bins.Add({nan, 0.5, 0.0, 1.0}));
  EXPECT_FALSE(bins.Add({0.5, 0.5, 0.0, INFINITY}));
  EXPECT_FALSE(bins.Add({1.5, 0.5, 0.0, 1.0}));
  EXPECT_FALSE(bins.Add({0.5, -0.01, 0.0, 1.0}));
  EXPECT_EQ(bins.rejected_non_finite(), 2U);
  EXPECT_EQ(bins.rejected_outside(), 2U);
  EXPECT_EQ(bins.accepted(), 0U);
  EXPECT_TRUE(bins.visited().empty());
  bins.Add({0.5, 0.5, 0.0, 1.0});
  bins.Clear();
  EXPECT_EQ(bins.accepted(), 0U);
  EXPECT_EQ(bins.cell(grid.Index(5, 5)).count, 0U);
}

}  // namespace
}  // namespace swima::mapping
