#include "swima/planner/dubins_words.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geom/angle.h"

namespace swima::planner {
using geom::Pose2;

namespace {

TEST(DubinsWords, StraightAheadIsTheDistance) {
  DubinsWord w[kMaxDubinsWords];
  ASSERT_GT(DubinsWords({0, 0, 0}, {2.0, 0, 0}, 0.1, w), 0);
  EXPECT_NEAR(w[0].length() * 0.1, 2.0, 1e-9);
}

TEST(DubinsWords, UTurnAtTwoRadiiIsASemicircle) {
  DubinsWord w[kMaxDubinsWords];
  ASSERT_GT(DubinsWords({0, 0, 0}, {0, 0.2, std::numbers::pi}, 0.1, w), 0);
  EXPECT_NEAR(w[0].length() * 0.1, std::numbers::pi * 0.1, 1e-9);
}

TEST(DubinsWords, EveryWordLandsOnItsGoalShortestFirst) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-2.0, 2.0);
  std::uniform_real_distribution<double> ang(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a{pos(rng), pos(rng), ang(rng)};
    Pose2 b{pos(rng), pos(rng), ang(rng)};
    if (i % 4 == 0) b = {a.x_m - 0.05, a.y_m, a.heading_rad};  // loops
    if (i % 4 == 1) b.heading_rad = geom::WrapAngle(a.heading_rad + std::numbers::pi);
    DubinsWord w[kMaxDubinsWords];
    const int n = DubinsWords(a, b, 0.1, w);
    ASSERT_GT(n, 0) << i;
    for (int k = 0; k < n; ++k) {
      if (k > 0) {
        ASSERT_GE(w[k].length(), w[k - 1].length());
      }
      const Pose2 end = DubinsPoseAt(a, w[k], 0.1, w[k].length() * 0.1);
      ASSERT_NEAR(end.x_m, b.x_m, 1e-6) << i << " word " << k;
      ASSERT_NEAR(end.y_m, b.y_m, 1e-6) << i << " word " << k;
      ASSERT_NEAR(geom::WrapAngle(end.heading_rad - b.heading_rad), 0.0, 1e-6);
    }
    // no word is shorter than the straight line
    ASSERT_GE(w[0].length() * 0.1, std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) - 1e-9);
  }
}

}  // namespace
}  // namespace swima::planner

namespace swima::planner {
namespace {

// The shortest-only search (max_words = 1) evaluates fewer candidates; it must give the full
// search's first word bit for bit (the RRT's nearest neighbours depend on it).
TEST(DubinsWords, ShortestOnlyIsTheFullSearchsFirstWord) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> dist(0.0, 12.0);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  int compared = 0;
  for (int i = 0; i < 200000; ++i) {
    // small distances (CCC words), exact multiples of pi/2 and zero turns (ties) included
    const double d = i % 7 == 0 ? 0.25 * (i % 17) : dist(rng);
    const double alpha = i % 5 == 0 ? std::numbers::pi / 2 * (i % 4) : angle(rng);
    const double beta = i % 3 == 0 ? alpha : angle(rng);
    DubinsWord all[kMaxDubinsWords];
    DubinsWord one[kMaxDubinsWords];
    const int n_all = DubinsWords(d, alpha, beta, all);
    const int n_one = DubinsWords(d, alpha, beta, one, 1);
    ASSERT_EQ(n_one, n_all > 0 ? 1 : 0) << d << " " << alpha << " " << beta;
    if (n_all == 0) continue;
    ASSERT_EQ(one[0].type, all[0].type) << d << " " << alpha << " " << beta;
    ASSERT_EQ(one[0].t, all[0].t);
    ASSERT_EQ(one[0].p, all[0].p);
    ASSERT_EQ(one[0].q, all[0].q);
    ++compared;
  }
  EXPECT_GT(compared, 190000);
}

}  // namespace
}  // namespace swima::planner
