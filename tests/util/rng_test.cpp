// Tests of util/rng.h: a seed gives one series, streams differ, and the deviates have the
// moments they claim (the determinism of every run rests on this generator).
#include "util/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swima::util {
namespace {

TEST(Rng, ASeedGivesOneSeriesAndReseedingRestartsIt) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    EXPECT_NE(x, c.NextU64());
  }
  const double n1 = a.Normal();  // leaves a spare normal behind
  a.Seed(42);
  b.Seed(42);
  EXPECT_EQ(a.Normal(), b.Normal());  // the spare is dropped on reseed
  (void)n1;
}

TEST(Rng, UniformIsInTheHalfOpenUnitIntervalWithMeanOneHalf) {
  Rng r(7);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
}

TEST(Rng, NormalHasZeroMeanAndUnitVariance) {
  Rng r(9);
  double sum = 0.0, sum2 = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 4 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
}

TEST(Rng, StreamSeedsDifferByAgentAndPurpose) {
  EXPECT_NE(StreamSeed(1, 0, 1), StreamSeed(1, 1, 1));
  EXPECT_NE(StreamSeed(1, 0, 1), StreamSeed(1, 0, 2));
  EXPECT_NE(StreamSeed(1, 0, 1), StreamSeed(2, 0, 1));
  EXPECT_EQ(StreamSeed(5, 3, 4), StreamSeed(5, 3, 4));
}

}  // namespace
}  // namespace swima::util
