// Dubins transits between two poses in the pond: straight Dubins curves where the water is open,
// an OMPL planner on a Dubins state space around obstacles. The only OMPL user in the project
// (transit_planner_ompl.cpp); this header names no OMPL type.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "geom/pose2.h"
#include "geom/vec2.h"
#include "swima/planner/pond_snapshot.h"

namespace swima::planner {

enum class PlannerKind : std::uint8_t {
  kRRT,         // forward tree; nearest neighbours by the directed Dubins length (default)
  kRRTConnect,  // two trees; the goal tree grows backwards
  kKPIECE1,     // projection-based; needs no distance to grow
  kSST,         // sparse stable RRT
  kPRM,         // undirected roadmap: its edges are checked one way only (bench contrast)
};
const char* PlannerKindName(PlannerKind kind);

struct TransitParams {
  PlannerKind kind = PlannerKind::kRRT;
  double output_step_m = 0.01;      // spacing of the returned poses
  double check_step_m = 0.005;      // dense re-check spacing of every returned curve
  double ompl_resolution_m = 0.01;  // OMPL's own motion-check spacing (validSegmentCount)
  unsigned max_iterations = 5000;   // planner iterations per window (keeps runs reproducible)
  // wall-clock cap per window (the only one for PRM), a hang guard for the others:
  // max_iterations decides, so a lockstep run gets the same transit however loaded the machine
  // (a 2 s cap could fire first under a load of 8 on 2 cores)
  double time_limit_s = 60.0;
  double window_margin_m = 0.6;        // first window: box around start and goal grown by this
  double range_factor = 6.0;           // planner step: range_factor x turning radius, or
  double range_window_fraction = 0.1;  // this fraction of the window's diagonal if longer
  double goal_bias = 0.05;
};

enum class TransitStatus : std::uint8_t { kOk, kInvalidStart, kInvalidGoal, kNoSolution };
const char* TransitStatusName(TransitStatus status);

enum class TransitMode : std::uint8_t {
  kDirectThenSampling,  // the plain Dubins curve if it is free, else the planner
  kDirectOnly,          // the plain Dubins curve or kNoSolution
  kSamplingOnly,        // always the planner (benchmarks)
};

struct TransitResult {
  TransitStatus status = TransitStatus::kNoSolution;
  std::vector<geom::Pose2> poses;  // output_step_m apart, first = from, last = to
  double length_m = 0.0;
  bool sampled = false;                // found by the OMPL planner
  std::uint32_t planner_states = 0;    // vertices of the planner's path before shortcutting
  std::uint32_t recheck_failures = 0;  // planner paths that the dense re-check rejected
  std::uint32_t windows_tried = 0;     // sampling windows tried (local, then the whole pond)
};

// How many states OMPL checks along one Dubins motion: with the 1.5.2 workaround (patched) and
// with the stock DubinsStateSpace (whose count comes from the straight-line distance).
struct SegmentCounts {
  unsigned patched = 0;
  unsigned stock = 0;
  double dubins_length_m = 0.0;
  double resolution_m = 0.0;
};

// Seeds OMPL's process-wide generator once (later calls do nothing and return false) and lowers
// OMPL's log level to errors. TransitPlanner's constructor calls it, before it creates any OMPL
// planner. Every query also seeds its own sampler from its query seed, so results do not depend
// on the order in which queries run or on threads.
bool SeedOmplOnce(std::uint32_t seed);

// Thread-safe: Plan() is const and builds its OMPL objects per call over the immutable snapshot.
class TransitPlanner {
 public:
  TransitPlanner(std::shared_ptr<const PondSnapshot> pond, TransitParams params,
                 std::uint32_t ompl_seed);
  ~TransitPlanner();
  TransitPlanner(TransitPlanner&&) noexcept;
  TransitPlanner& operator=(TransitPlanner&&) noexcept;
  TransitPlanner(const TransitPlanner&) = delete;
  TransitPlanner& operator=(const TransitPlanner&) = delete;

  // A forward-only path of curvature <= 1 / turning_radius_m from `from` to `to` whose every point
  // keeps the pond's clearance (checked every check_step_m). "No path" is a status.
  TransitResult Plan(const geom::Pose2& from, const geom::Pose2& to, double turning_radius_m,
                     std::uint64_t query_seed,
                     TransitMode mode = TransitMode::kDirectThenSampling) const;

  // Length of the shortest Dubins curve from -> to (obstacles ignored).
  double DubinsLength(const geom::Pose2& from, const geom::Pose2& to,
                      double turning_radius_m) const;
  // Diagnostic for the OMPL 1.5.2 Dubins workaround.
  SegmentCounts MotionCheckSegments(const geom::Pose2& from, const geom::Pose2& to,
                                    double turning_radius_m) const;

  const PondSnapshot& pond() const;
  const TransitParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swima::planner
