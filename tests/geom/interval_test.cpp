#include "geom/interval.h"

#include <gtest/gtest.h>

namespace swima::geom {
namespace {

TEST(Interval, UnionSortsMergesAndDropsEmpty) {
  const auto u = UnionIntervals({{5, 6}, {0, 2}, {1, 3}, {4, 3.5}});
  ASSERT_EQ(u.size(), 2u);
  EXPECT_DOUBLE_EQ(u[0].lo, 0);
  EXPECT_DOUBLE_EQ(u[0].hi, 3);
  EXPECT_DOUBLE_EQ(u[1].lo, 5);
  EXPECT_DOUBLE_EQ(u[1].length(), 1);
}

TEST(Interval, SubtractAndIntersect) {
  const auto diff = SubtractIntervals({{0, 10}}, {{2, 3}, {2.5, 4}, {8, 12}});
  ASSERT_EQ(diff.size(), 2u);
  EXPECT_DOUBLE_EQ(diff[0].lo, 0);
  EXPECT_DOUBLE_EQ(diff[0].hi, 2);
  EXPECT_DOUBLE_EQ(diff[1].lo, 4);
  EXPECT_DOUBLE_EQ(diff[1].hi, 8);
  const auto both = IntersectIntervals({{0, 5}, {6, 9}}, {{4, 7}});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_DOUBLE_EQ(both[0].lo, 4);
  EXPECT_DOUBLE_EQ(both[0].hi, 5);
  EXPECT_DOUBLE_EQ(both[1].lo, 6);
  EXPECT_DOUBLE_EQ(both[1].hi, 7);
  EXPECT_TRUE(IntersectIntervals({{0, 1}}, {{2, 3}}).empty());
}

}  // namespace
}  // namespace swima::geom
