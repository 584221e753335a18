// Dubins words (Shkel & Lumelsky's six, in OMPL's order) without OMPL, so that the adapter can pick
// words without calling OMPL 1.5.2's asserting solver (see transit_planner_ompl.cpp).
#pragma once

#include <array>
#include <cstdint>

#include "geom/pose2.h"

namespace swima::planner {

enum class DubinsSegment : std::uint8_t { kLeft, kStraight, kRight };

// Word types in OMPL's DubinsStateSpace::dubinsPathType order: LSL, RSR, RSL, LSR, RLR, LRL.
constexpr int kDubinsWordTypes = 6;
constexpr int kMaxDubinsWords = 8;  // the four CSC words and both roots of each CCC word
const std::array<DubinsSegment, 3>& DubinsWordSegments(int type);

// A word's segment lengths in units of the turning radius (arcs in radians).
struct DubinsWord {
  int type = 0;
  double t = 0.0;
  double p = 0.0;
  double q = 0.0;
  double length() const { return t + p + q; }
};

// Every word from (0, 0, alpha) to (d, 0, beta) (d in turning radii) that lands on the goal when
// integrated, shortest first. Returns how many were written (at most max_words: with 1, only the
// shortest word that lands is verified).
int DubinsWords(double d, double alpha, double beta, DubinsWord (&out)[kMaxDubinsWords],
                int max_words = kMaxDubinsWords);

// The same for two poses and a turning radius (metres).
int DubinsWords(const geom::Pose2& from, const geom::Pose2& to, double turning_radius_m,
                DubinsWord (&out)[kMaxDubinsWords]);

// The pose at arc length s_m along the word from `from`.
geom::Pose2 DubinsPoseAt(const geom::Pose2& from, const DubinsWord& word, double turning_radius_m,
                         double s_m);

}  // namespace swima::planner
