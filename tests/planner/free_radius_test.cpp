// PondSnapshot::FreeRadius / SamplesFree (the skipping dense checks) against brute-force
// references: same answers as checking every sample, never "free" where the walls say blocked.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "geom/shapes.h"
#include "planner_test_util.h"
#include "swima/planner/dubins_words.h"
#include "swima/planner/pond_snapshot.h"
#include "swima/planner/transit_planner.h"

namespace swima::planner {
using geom::Polygon;
using geom::Pose2;
using geom::Vec2;

namespace {

// A 40 m x 30 m pond with a rock, a slanted post and a 16-gon (grid cells larger than the margin,
// deep open water: the free radius spans many cells).
PondDef LargePondDef() {
  PondDef def;
  def.boundary = geom::MakeRoundedRectangle(geom::Vec2{20.0, 15.0}, 40.0, 30.0, 3.0, 6);
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{10.0, 8.0}, 3.0, 2.0));
  def.obstacles.push_back({{31.0, 6.0}, {34.0, 7.0}, {33.0, 9.5}, {30.5, 9.0}});
  Polygon circle;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 16.0;
    circle.push_back({25.0 + 3.0 * std::cos(a), 20.0 + 3.0 * std::sin(a)});
  }
  def.obstacles.push_back(circle);
  def.clearance_m = 0.06;
  return def;
}

struct Case {
  PondDef def;
  Vec2 lo;
  Vec2 hi;
};

std::vector<Case> Cases() {
  return {{MakeDefaultPondDef(), geom::Vec2{-0.1, -0.1}, geom::Vec2{4.1, 3.1}},
          {LargePondDef(), geom::Vec2{-0.5, -0.5}, geom::Vec2{40.5, 30.5}}};
}

const double kMargins[] = {-0.01, 0.0, 0.0025, 0.0075, 0.04, 0.2};

TEST(FreeRadius, NegativeExactlyWhereIsFreeSaysBlocked) {
  for (const Case& c : Cases()) {
    const PondSnapshot pond(c.def);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(c.lo.x, c.hi.x);
    std::uniform_real_distribution<double> uy(c.lo.y, c.hi.y);
    int free_count = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p{ux(rng), uy(rng)};
      for (double extra : kMargins) {
        const bool free = pond.IsFree(p, extra);
        ASSERT_EQ(pond.FreeRadius(p, extra) >= 0.0, free)
            << p.x << "," << p.y << " extra " << extra;
        free_count += free ? 1 : 0;
      }
    }
    EXPECT_GT(free_count, 40000);
  }
}

TEST(FreeRadius, EveryPointWithinTheRadiusKeepsTheMargin) {
  for (const Case& c : Cases()) {
    const PondSnapshot pond(c.def);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> ux(c.lo.x, c.hi.x);
    std::uniform_real_distribution<double> uy(c.lo.y, c.hi.y);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0;
    double largest = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p{ux(rng), uy(rng)};
      for (double extra : kMargins) {
        const double r = pond.FreeRadius(p, extra);
        if (r <= 0.0) continue;
        largest = std::max(largest, r);
        for (int k = 0; k < 4; ++k) {
          // on the rim (the worst case) and anywhere inside
          const double rho = k < 2 ? 0.999999 * r : r * std::sqrt(unit(rng));
          const Vec2 q = p + rho * geom::UnitFromAngle(angle(rng));
          const double clearance = test::IndependentClearance(c.def, q);
          ASSERT_GE(clearance, std::max(0.0, c.def.clearance_m + extra) - 1e-9)
              << "p " << p.x << "," << p.y << " r " << r << " q " << q.x << "," << q.y << " extra "
              << extra;
          ASSERT_TRUE(pond.IsFree(q, extra)) << q.x << "," << q.y << " extra " << extra;
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 100000);
    EXPECT_GT(largest, 0.5);  // the open water really is skipped in large steps
  }
}

TEST(FreeRadius, SamplesFreeMatchesCheckingEverySample) {
  for (const Case& c : Cases()) {
    const PondSnapshot pond(c.def);
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> ux(c.lo.x, c.hi.x);
    std::uniform_real_distribution<double> uy(c.lo.y, c.hi.y);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    const double span = geom::Length(c.hi - c.lo);
    std::uniform_real_distribution<double> length(0.0, 0.3 * span);
    int free_count = 0;
    int blocked_count = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec2 a{ux(rng), uy(rng)};
      const Vec2 b = a + length(rng) * geom::UnitFromAngle(angle(rng));
      for (double extra : {0.0, 0.0025, 0.04}) {
        for (double step : {0.005, 0.02}) {
          const auto n =
              static_cast<std::size_t>(std::max(1.0, std::ceil(geom::Length(b - a) / step)));
          bool expect = true;
          for (std::size_t k = 0; k <= n && expect; ++k) {
            expect =
                pond.IsFree(a + (b - a) * (static_cast<double>(k) / static_cast<double>(n)), extra);
          }
          ASSERT_EQ(pond.SamplesFree(a, b, step, extra), expect)
              << a.x << "," << a.y << " -> " << b.x << "," << b.y << " step " << step;
          (expect ? free_count : blocked_count) += 1;
        }
      }
    }
    EXPECT_GT(free_count, 500);
    EXPECT_GT(blocked_count, 500);
  }
}

// The direct transit (shortest free Dubins word, its dense re-check skipping samples within the
// free radius) against checking every sample of every word, shortest first.
TEST(FreeRadius, DirectTransitMatchesEverySampleReference) {
  const PondDef def = MakeDefaultPondDef();
  const auto pond = std::make_shared<const PondSnapshot>(def);
  const TransitParams params;
  const TransitPlanner planner(pond, params, 1);
  const double radius = 0.1;
  const double margin = 0.5 * params.check_step_m + 1e-6;
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> ux(0.1, 3.9);
  std::uniform_real_distribution<double> uy(0.1, 2.9);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  int ok = 0;
  int none = 0;
  for (int i = 0; i < 1500; ++i) {
    const Pose2 from{ux(rng), uy(rng), angle(rng)};
    const Pose2 to{ux(rng), uy(rng), angle(rng)};
    if (!pond->IsFree(from.position(), margin) || !pond->IsFree(to.position(), margin)) continue;
    DubinsWord words[kMaxDubinsWords];
    const int count = DubinsWords(from, to, radius, words);
    double expect_length = -1.0;
    for (int w = 0; w < count && expect_length < 0.0; ++w) {
      const double len = words[w].length() * radius;
      const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / params.check_step_m)));
      bool free = true;
      for (std::size_t k = 0; k < n && free; ++k) {
        const Pose2 p = DubinsPoseAt(from, words[w], radius,
                                     len * static_cast<double>(k) / static_cast<double>(n));
        free = pond->IsFree(p.position(), margin);
      }
      if (free) expect_length = len;
    }
    const TransitResult r = planner.Plan(from, to, radius, 0, TransitMode::kDirectOnly);
    ASSERT_EQ(r.status == TransitStatus::kOk, expect_length >= 0.0)
        << "from " << from.x_m << "," << from.y_m << "," << from.heading_rad << " to " << to.x_m
        << "," << to.y_m << "," << to.heading_rad;
    if (expect_length >= 0.0) {
      EXPECT_NEAR(r.length_m, expect_length, 1e-9);
      ++ok;
    } else {
      ++none;
    }
  }
  EXPECT_GT(ok, 200);
  EXPECT_GT(none, 50);
}

}  // namespace
}  // namespace swima::planner
