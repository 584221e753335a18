#include "swima/planner/dubins_words.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "geom/angle.h"

namespace swima::planner {

using geom::Pose2;

// Dubins word selection without OMPL 1.5.2's assertions. The Debian build of libompl keeps its
// assert()s, and dubinsLSL/RSL/LSR check their own end point against a fixed 2e-6 tolerance after
// mod2pi() has snapped near-2pi angles to 0: on ordinary inputs about one call in a million aborts
// the process (seen at 4 m and 40 m scales, R = 0.1 m). Same six words and formulas (Shkel &
// Lumelsky), both roots of the CCC words, and each candidate is kept only if integrating it lands
// on the goal.
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Mod2Pi(double x) {
  double m = x - kTwoPi * std::floor(x / kTwoPi);
  if (m >= kTwoPi || kTwoPi - m < 1e-10) m = 0.0;  // ~2pi means no turn, not a full loop
  return m;
}

// Moves (x, y, phi) along one segment of length v on the unit circle's scale (a turn of v rad
// at radius 1, or a straight of length v): the one integration LandsOnGoal and DubinsPoseAt share.
void AdvanceUnitSegment(DubinsSegment segment, double v, double& x, double& y, double& phi) {
  switch (segment) {
    case DubinsSegment::kLeft:
      x += std::sin(phi + v) - std::sin(phi);
      y += -std::cos(phi + v) + std::cos(phi);
      phi += v;
      break;
    case DubinsSegment::kRight:
      x += -std::sin(phi - v) + std::sin(phi);
      y += std::cos(phi - v) - std::cos(phi);
      phi -= v;
      break;
    case DubinsSegment::kStraight:
      x += v * std::cos(phi);
      y += v * std::sin(phi);
      break;
  }
}

// End of a normalised word started at the origin with heading alpha.
bool LandsOnGoal(int type, const double (&len)[3], double d, double alpha, double beta) {
  double x = 0.0;
  double y = 0.0;
  double phi = alpha;
  for (int i = 0; i < 3; ++i) {
    const double v = len[i];
    AdvanceUnitSegment(DubinsWordSegments(type)[static_cast<std::size_t>(i)], v, x, y, phi);
  }
  const double tol = 1e-7 * (1.0 + d);
  const double dh = std::abs(geom::WrapAngle(phi - beta));
  return std::abs(x - d) < tol && std::abs(y) < tol && dh < 1e-7;
}

// DubinsWords(..., max_words = 1): the same word from the same expressions, evaluating a
// candidate's angles (the atan2s) only while its middle segment, a lower bound of its length, is
// not longer than the shortest word found so far (ties keep the lower candidate, as the full
// search does).
int ShortestWord(double d, double alpha, double beta, double sa, double sb, double ca, double cb,
                 double cab, DubinsWord (&out)[kMaxDubinsWords]) {
  struct Slot {
    int word = 0;
    double p = 0.0;  // middle segment: a lower bound of the word's length
    int root = 0;    // CCC: which root
    bool evaluated = false;
    bool valid = false;
    bool tried = false;
    double t = 0.0;
    double q = 0.0;
  };
  Slot slots[kMaxDubinsWords];
  int count = 0;
  auto add = [&](int word, double p, int root) {
    if (p >= 0.0) slots[count++] = Slot{word, p, root};
  };
  double lsl = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
  double rsr = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
  double rsl = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
  double lsr = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
  if (lsl >= 0.0) add(0, std::sqrt(lsl), 0);
  if (rsr >= 0.0) add(1, std::sqrt(rsr), 0);
  if (rsl >= 0.0) add(2, std::sqrt(rsl), 0);
  if (lsr >= 0.0) add(3, std::sqrt(lsr), 0);
  if (d < 4.0) {
    if (double tmp = 0.125 * (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb));
        std::abs(tmp) <= 1.0) {
      const double acos_tmp = std::acos(tmp);
      add(4, acos_tmp, 0);
      add(4, kTwoPi - acos_tmp, 1);
    }
    if (double tmp = 0.125 * (6.0 - d * d + 2.0 * cab - 2.0 * d * (sa - sb));
        std::abs(tmp) <= 1.0) {
      const double acos_tmp = std::acos(tmp);
      add(5, acos_tmp, 0);
      add(5, kTwoPi - acos_tmp, 1);
    }
  }
  bool have_left = false;
  bool have_right = false;
  double th_left = 0.0;
  double th_right = 0.0;
  auto left = [&] {
    if (!have_left) th_left = std::atan2(cb - ca, d + sa - sb);
    have_left = true;
    return th_left;
  };
  auto right = [&] {
    if (!have_right) th_right = std::atan2(ca - cb, d - sa + sb);
    have_right = true;
    return th_right;
  };
  auto evaluate = [&](Slot& c) {
    c.evaluated = true;
    const double p = c.p;
    switch (c.word) {
      case 0:
        c.t = Mod2Pi(-alpha + left());
        c.q = Mod2Pi(beta - left());
        break;
      case 1:
        c.t = Mod2Pi(alpha - right());
        c.q = Mod2Pi(-beta + right());
        break;
      case 2: {
        const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
        c.t = Mod2Pi(alpha - th);
        c.q = Mod2Pi(beta - th);
        break;
      }
      case 3: {
        const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
        c.t = Mod2Pi(-alpha + th);
        c.q = Mod2Pi(-beta + th);
        break;
      }
      case 4:
        c.t = Mod2Pi(alpha - right() + 0.5 * p);
        c.q = Mod2Pi(alpha - beta - c.t + p);
        break;
      default:
        c.t = Mod2Pi(-alpha + left() + 0.5 * p);
        c.q = Mod2Pi(beta - alpha - c.t + p);
        break;
    }
    c.valid = c.t >= 0.0 && p >= 0.0 && c.q >= 0.0 && std::isfinite(c.t + p + c.q);
  };
  for (;;) {
    int best = -1;
    for (int i = 0; i < count; ++i) {
      const Slot& c = slots[i];
      if (c.evaluated && c.valid && !c.tried &&
          (best < 0 || c.t + c.p + c.q < slots[best].t + slots[best].p + slots[best].q)) {
        best = i;
      }
    }
    // the unevaluated candidate that could still be shorter (or as short and come first)
    int next = -1;
    for (int i = 0; i < count; ++i) {
      const Slot& c = slots[i];
      if (c.evaluated) continue;
      if (best >= 0 && c.p > slots[best].t + slots[best].p + slots[best].q) continue;
      if (next < 0 || c.p < slots[next].p) next = i;
    }
    if (next >= 0) {
      evaluate(slots[next]);
      continue;
    }
    if (best < 0) return 0;
    Slot& c = slots[best];
    c.tried = true;
    const double len[3] = {c.t, c.p, c.q};
    if (LandsOnGoal(c.word, len, d, alpha, beta)) {
      out[0] = DubinsWord{c.word, c.t, c.p, c.q};
      return 1;
    }
  }
}

}  // namespace

const std::array<DubinsSegment, 3>& DubinsWordSegments(int type) {
  using S = DubinsSegment;
  static constexpr std::array<std::array<S, 3>, kDubinsWordTypes> kTable = {{
      {S::kLeft, S::kStraight, S::kLeft},
      {S::kRight, S::kStraight, S::kRight},
      {S::kRight, S::kStraight, S::kLeft},
      {S::kLeft, S::kStraight, S::kRight},
      {S::kRight, S::kLeft, S::kRight},
      {S::kLeft, S::kRight, S::kLeft},
  }};
  return kTable.at(static_cast<std::size_t>(type));
}

int DubinsWords(double d, double alpha, double beta, DubinsWord (&out)[kMaxDubinsWords],
                int max_words) {
  alpha = Mod2Pi(alpha);
  beta = Mod2Pi(beta);
  if (d < 1e-9 && std::abs(geom::WrapAngle(alpha - beta)) < 1e-9) {
    out[0] = DubinsWord{0, 0.0, d, 0.0};
    return 1;
  }
  const double sa = std::sin(alpha);
  const double sb = std::sin(beta);
  const double ca = std::cos(alpha);
  const double cb = std::cos(beta);
  const double cab = std::cos(alpha - beta);
  if (max_words == 1) return ShortestWord(d, alpha, beta, sa, sb, ca, cb, cab, out);
  struct Candidate {
    int word;
    double t, p, q;
  };
  Candidate candidates[kMaxDubinsWords];
  int count = 0;
  auto consider = [&](int k, double t, double p, double q) {
    if (t >= 0.0 && p >= 0.0 && q >= 0.0 && std::isfinite(t + p + q)) {
      candidates[count++] = {k, t, p, q};
    }
  };
  // LSL and LRL share one angle, RSR and RLR another (the same expressions, computed once)
  const double th_left = std::atan2(cb - ca, d + sa - sb);
  const double th_right = std::atan2(ca - cb, d - sa + sb);
  // LSL
  if (double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb); tmp >= 0.0) {
    const double th = th_left;
    consider(0, Mod2Pi(-alpha + th), std::sqrt(tmp), Mod2Pi(beta - th));
  }
  // RSR
  if (double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa); tmp >= 0.0) {
    const double th = th_right;
    consider(1, Mod2Pi(alpha - th), std::sqrt(tmp), Mod2Pi(-beta + th));
  }
  // RSL
  if (double tmp = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb); tmp >= 0.0) {
    const double p = std::sqrt(tmp);
    const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    consider(2, Mod2Pi(alpha - th), p, Mod2Pi(beta - th));
  }
  // LSR
  if (double tmp = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb); tmp >= 0.0) {
    const double p = std::sqrt(tmp);
    const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    consider(3, Mod2Pi(-alpha + th), p, Mod2Pi(-beta + th));
  }
  // RLR and LRL exist only for d < 4: both roots of the middle arc
  if (d < 4.0) {
    if (double tmp = 0.125 * (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb));
        std::abs(tmp) <= 1.0) {
      const double th = th_right;
      const double acos_tmp = std::acos(tmp);
      for (double p : {acos_tmp, kTwoPi - acos_tmp}) {
        const double t = Mod2Pi(alpha - th + 0.5 * p);
        consider(4, t, p, Mod2Pi(alpha - beta - t + p));
      }
    }
    if (double tmp = 0.125 * (6.0 - d * d + 2.0 * cab - 2.0 * d * (sa - sb));
        std::abs(tmp) <= 1.0) {
      const double th = th_left;  // atan2(-ca + cb, ...): -ca + cb == cb - ca exactly
      const double acos_tmp = std::acos(tmp);
      for (double p : {acos_tmp, kTwoPi - acos_tmp}) {
        const double t = Mod2Pi(-alpha + th + 0.5 * p);
        consider(5, t, p, Mod2Pi(beta - alpha - t + p));
      }
    }
  }
  // shortest first, keeping those that land on the goal
  bool tried[kMaxDubinsWords] = {};
  int found = 0;
  for (int round = 0; round < count && found < max_words; ++round) {
    int k = -1;
    for (int i = 0; i < count; ++i) {
      if (!tried[i] && (k < 0 || candidates[i].t + candidates[i].p + candidates[i].q <
                                     candidates[k].t + candidates[k].p + candidates[k].q)) {
        k = i;
      }
    }
    tried[k] = true;
    const Candidate& c = candidates[k];
    const double len[3] = {c.t, c.p, c.q};
    if (LandsOnGoal(c.word, len, d, alpha, beta)) out[found++] = DubinsWord{c.word, c.t, c.p, c.q};
  }
  return found;
}

int DubinsWords(const Pose2& from, const Pose2& to, double turning_radius_m,
                DubinsWord (&out)[kMaxDubinsWords]) {
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double th = std::atan2(dy, dx);
  return DubinsWords(std::hypot(dx, dy) / turning_radius_m, from.heading_rad - th,
                     to.heading_rad - th, out);
}

Pose2 DubinsPoseAt(const Pose2& from, const DubinsWord& word, double turning_radius_m, double s_m) {
  double left = s_m / turning_radius_m;
  double x = 0.0;
  double y = 0.0;
  double phi = from.heading_rad;
  const double len[3] = {word.t, word.p, word.q};
  for (std::size_t i = 0; i < 3 && left > 0.0; ++i) {
    const double v = std::min(left, len[i]);
    left -= v;
    AdvanceUnitSegment(DubinsWordSegments(word.type)[i], v, x, y, phi);
  }
  return {from.x_m + turning_radius_m * x, from.y_m + turning_radius_m * y, geom::WrapAngle(phi)};
}

}  // namespace swima::planner
