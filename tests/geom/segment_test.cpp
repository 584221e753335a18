#include "geom/segment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swima::geom {
namespace {

TEST(Segment, Intersection) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));       // crossing
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 0}, {1, 0}, {2, 5}));       // touching at an end
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));       // collinear overlap
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));      // collinear, apart
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));      // parallel
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 1}, {2, 0}, {1.6, 0.5}));  // would meet if extended
  EXPECT_TRUE(SegmentsCrossProperly({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(SegmentsCrossProperly({0, 0}, {1, 0}, {1, 0}, {2, 5}));
  EXPECT_FALSE(SegmentsCrossProperly({0, 0}, {2, 0}, {1, 0}, {3, 0}));
}

TEST(Segment, Distance) {
  EXPECT_DOUBLE_EQ(DistanceToSegment({0.5, 1}, {0, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({2, 0}, {0, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({3, 4}, {0, 0}, {0, 0}), 5.0);
}

}  // namespace
}  // namespace swima::geom
