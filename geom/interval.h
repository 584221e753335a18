// Closed intervals [lo, hi] of a line parameter and their set algebra over sorted unions.
// Functions never throw; an interval with hi < lo is empty.
#pragma once

#include <vector>

namespace swima::geom {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

// Sorted, merged union of intervals (empty ones dropped).
std::vector<Interval> UnionIntervals(std::vector<Interval> intervals);
// The parts of `keep` not covered by `remove` (neither need be sorted).
std::vector<Interval> SubtractIntervals(const std::vector<Interval>& keep,
                                        const std::vector<Interval>& remove);
// The parts covered by both (neither need be sorted).
std::vector<Interval> IntersectIntervals(const std::vector<Interval>& a,
                                         const std::vector<Interval>& b);

}  // namespace swima::geom
