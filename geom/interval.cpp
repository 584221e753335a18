#include "geom/interval.h"

#include <algorithm>

namespace swima::geom {

std::vector<Interval> UnionIntervals(std::vector<Interval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> out;
  for (const Interval& iv : intervals) {
    if (iv.hi < iv.lo) continue;
    if (!out.empty() && iv.lo <= out.back().hi) {
      out.back().hi = std::max(out.back().hi, iv.hi);
    } else {
      out.push_back(iv);
    }
  }
  return out;
}

std::vector<Interval> SubtractIntervals(const std::vector<Interval>& keep,
                                        const std::vector<Interval>& remove) {
  const std::vector<Interval> cut = UnionIntervals(remove);
  std::vector<Interval> out;
  for (const Interval& k : UnionIntervals(keep)) {
    double lo = k.lo;
    for (const Interval& c : cut) {
      if (c.hi <= lo || c.lo >= k.hi) continue;
      if (c.lo > lo) out.push_back({lo, c.lo});
      lo = std::max(lo, c.hi);
      if (lo >= k.hi) break;
    }
    if (lo < k.hi) out.push_back({lo, k.hi});
  }
  return out;
}

std::vector<Interval> IntersectIntervals(const std::vector<Interval>& a,
                                         const std::vector<Interval>& b) {
  const std::vector<Interval> ua = UnionIntervals(a);
  const std::vector<Interval> ub = UnionIntervals(b);
  std::vector<Interval> out;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < ua.size() && j < ub.size()) {
    const double lo = std::max(ua[i].lo, ub[j].lo);
    const double hi = std::min(ua[i].hi, ub[j].hi);
    if (lo < hi) out.push_back({lo, hi});
    if (ua[i].hi < ub[j].hi) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

}  // namespace swima::geom
