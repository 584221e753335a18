// The project's only OMPL adapter: Dubins state space (with the 1.5.2 validSegmentCount fix),
// a validity checker over the immutable pond snapshot, a seeded sampler, planner selection.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geom/angle.h"
#include "geom/box.h"
#include "geom/polygon.h"
#include "swima/planner/dubins_words.h"
#include "swima/planner/transit_planner.h"

namespace swima::planner {

using geom::Polygon;
using geom::Pose2;
using geom::Vec2;

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using SE2State = ob::SE2StateSpace::StateType;

// OMPL's SO(2) bounds are [-pi, pi); WrapAngle gives (-pi, pi].
double OmplYaw(double heading_rad) {
  const double yaw = geom::WrapAngle(heading_rad);
  return yaw >= std::numbers::pi ? yaw - 2.0 * std::numbers::pi : yaw;
}

// OMPL's DubinsStateSpace with two repairs for 1.5.2:
// - validSegmentCount: 1.5.2 inherits CompoundStateSpace::validSegmentCount, which counts segments
//   from the straight-line distance and the heading change, so arcs and loops are checked far too
//   sparsely. StateSpace::validSegmentCount counts from distance(), the Dubins length.
// - the word selection: the Debian build of libompl keeps its assert()s, and 1.5.2's solver aborts
//   on about one call in a million (dubins_words.cpp); AllWords() uses DubinsWords() instead and
//   OMPL's own code still interpolates along the word.
class PatchedDubinsSpace : public ob::DubinsStateSpace {
 public:
  explicit PatchedDubinsSpace(double turning_radius_m)
      : ob::DubinsStateSpace(turning_radius_m, /*isSymmetric=*/false) {}

  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    return ob::StateSpace::validSegmentCount(a, b);
  }

  DubinsPath Word(const ob::State* from, const ob::State* to) const {
    DubinsPath words[kMaxDubinsWords];
    return AllWords(from, to, words, 1) > 0 ? words[0] : DubinsPath();
  }

  // Every Dubins word from -> to, shortest first (dubins_words.h, not OMPL's asserting solver).
  int AllWords(const ob::State* from, const ob::State* to, DubinsPath (&words)[kMaxDubinsWords],
               int max_words = kMaxDubinsWords) const {
    const auto* s1 = from->as<StateType>();
    const auto* s2 = to->as<StateType>();
    const double dx = s2->getX() - s1->getX();
    const double dy = s2->getY() - s1->getY();
    const double th = std::atan2(dy, dx);
    DubinsWord found[kMaxDubinsWords];
    const int count = DubinsWords(std::sqrt(dx * dx + dy * dy) / rho_, s1->getYaw() - th,
                                  s2->getYaw() - th, found, max_words);
    for (int k = 0; k < count; ++k) {
      words[k] = DubinsPath(dubinsPathType[found[k].type], found[k].t, found[k].p, found[k].q);
    }
    return count;
  }

  double distance(const ob::State* a, const ob::State* b) const override {
    return rho_ * Word(a, b).length();
  }

  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    bool first = true;
    DubinsPath path;
    interpolate(from, to, t, first, path, state);
  }

  void interpolate(const ob::State* from, const ob::State* to, double t, bool& firstTime,
                   DubinsPath& path, ob::State* state) const override {
    if (firstTime) {
      if (t >= 1.0) {
        if (to != state) copyState(state, to);
        return;
      }
      if (from != state) copyState(state, from);
      path = Word(from, to);
      firstTime = false;
    }
    ob::DubinsStateSpace::interpolate(from, path, t, state);
  }

  double turning_radius_m() const { return rho_; }

  // The pose at fraction t of an already computed Dubins word.
  void PoseOnPath(const ob::State* from, const DubinsPath& path, double t, ob::State* out) const {
    ob::DubinsStateSpace::interpolate(from, path, t, out);
  }
};

// Same space without the fix, for the diagnostic only.
class StockDubinsSpace : public ob::DubinsStateSpace {
 public:
  explicit StockDubinsSpace(double turning_radius_m)
      : ob::DubinsStateSpace(turning_radius_m, false) {}
};

class PondChecker : public ob::StateValidityChecker {
 public:
  PondChecker(const ob::SpaceInformationPtr& si, const PondSnapshot& pond, double extra_margin_m)
      : ob::StateValidityChecker(si), pond_(pond), extra_margin_m_(extra_margin_m) {}

  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<SE2State>();
    return si_->satisfiesBounds(state) && pond_.IsFree({s->getX(), s->getY()}, extra_margin_m_);
  }

 private:
  const PondSnapshot& pond_;
  double extra_margin_m_;
};

// Uniform SE(2) sampling from its own seed (so a query's result does not depend on what ran
// before it), with optional goal bias.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed, const Pose2& goal,
                double goal_bias, const Vec2& lo, const Vec2& hi)
      : ob::StateSampler(space), goal_(goal), goal_bias_(goal_bias), lo_(lo), hi_(hi) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    auto* s = state->as<SE2State>();
    if (goal_bias_ > 0.0 && rng_.uniform01() < goal_bias_) {
      s->setXY(goal_.x_m, goal_.y_m);
      s->setYaw(OmplYaw(goal_.heading_rad));
      return;
    }
    // One draw per statement: the arguments of a call are unsequenced, and gcc evaluates them
    // right to left where clang goes left to right, so setXY(draw, draw) gave the two builds
    // different samples (issue #17, item 9). y before x is the order the gcc build always had.
    const double y = rng_.uniformReal(lo_.y, hi_.y);
    const double x = rng_.uniformReal(lo_.x, hi_.x);
    s->setXY(x, y);
    s->setYaw(OmplYaw(rng_.uniformReal(-std::numbers::pi, std::numbers::pi)));
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* n = near->as<SE2State>();
    auto* s = state->as<SE2State>();
    const double dy = rng_.uniformReal(-distance, distance);  // y first: see sampleUniform
    const double dx = rng_.uniformReal(-distance, distance);
    s->setXY(std::clamp(n->getX() + dx, lo_.x, hi_.x), std::clamp(n->getY() + dy, lo_.y, hi_.y));
    s->setYaw(OmplYaw(n->getYaw() + rng_.uniformReal(-distance, distance)));
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const auto* m = mean->as<SE2State>();
    auto* s = state->as<SE2State>();
    const double y = rng_.gaussian(m->getY(), std_dev);  // y first: see sampleUniform
    const double x = rng_.gaussian(m->getX(), std_dev);
    s->setXY(std::clamp(x, lo_.x, hi_.x), std::clamp(y, lo_.y, hi_.y));
    s->setYaw(OmplYaw(rng_.gaussian(m->getYaw(), std_dev)));
  }

 private:
  Pose2 goal_;
  double goal_bias_;
  Vec2 lo_;
  Vec2 hi_;
};

// Samples (spaced ds along a curve) after a checked one that lie within its free radius r.
std::size_t SkippableSamples(double r, double ds, std::size_t left) {
  if (!(r > 0.0) || !(ds > 0.0)) return 0;
  const double k = std::floor(r / ds);
  return k >= static_cast<double>(left) ? left : static_cast<std::size_t>(k);
}

// DubinsMotionValidator's checkMotion(s1, s2) answer (s2 valid and every interior state at
// validSegmentCount spacing valid), skipping the states within the free radius of a checked one:
// the pond's FreeRadius and the distance to the window's bounds (yaw is always in bounds after
// interpolation). The three-argument form (KPIECE1) is OMPL's.
class SkippingDubinsMotionValidator : public ob::DubinsMotionValidator {
 public:
  SkippingDubinsMotionValidator(const ob::SpaceInformationPtr& si, const PondSnapshot& pond,
                                double extra_margin_m, const Vec2& lo, const Vec2& hi)
      : ob::DubinsMotionValidator(si),
        space_(dynamic_cast<const PatchedDubinsSpace&>(*si->getStateSpace())),
        pond_(pond),
        extra_margin_m_(extra_margin_m),
        lo_(lo),
        hi_(hi) {}

  using ob::DubinsMotionValidator::checkMotion;
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) return false;
    const unsigned nd = space_.validSegmentCount(s1, s2);
    if (nd < 2) return true;
    const auto path = space_.Word(s1, s2);
    const double ds = path.length() * space_.turning_radius_m() / nd;
    ob::State* test = si_->allocState();
    bool ok = true;
    for (unsigned i = 1; i < nd;) {
      space_.PoseOnPath(s1, path, static_cast<double>(i) / static_cast<double>(nd), test);
      if (!si_->isValid(test)) {
        ok = false;
        break;
      }
      const auto* st = test->as<SE2State>();
      const double x = st->getX();
      const double y = st->getY();
      const double box = std::min(std::min(x - lo_.x, hi_.x - x), std::min(y - lo_.y, hi_.y - y));
      const double r = std::min(pond_.FreeRadius({x, y}, extra_margin_m_), box - 1e-9);
      i += 1 + static_cast<unsigned>(SkippableSamples(r, ds, nd - 1 - i));
    }
    si_->freeState(test);
    return ok;
  }

 private:
  const PatchedDubinsSpace& space_;
  const PondSnapshot& pond_;
  double extra_margin_m_;
  Vec2 lo_;
  Vec2 hi_;
};

std::uint32_t MixSeed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const auto s = static_cast<std::uint32_t>(z & 0xffffffffULL);
  return s == 0 ? 1u : s;
}

void SetPose(ob::State* state, const Pose2& pose) {
  auto* s = state->as<SE2State>();
  s->setXY(pose.x_m, pose.y_m);
  s->setYaw(OmplYaw(pose.heading_rad));
}

Pose2 GetPose(const ob::State* state) {
  const auto* s = state->as<SE2State>();
  return {s->getX(), s->getY(), s->getYaw()};
}

}  // namespace

const char* PlannerKindName(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kRRT:
      return "RRT";
    case PlannerKind::kRRTConnect:
      return "RRTConnect";
    case PlannerKind::kKPIECE1:
      return "KPIECE1";
    case PlannerKind::kSST:
      return "SST";
    case PlannerKind::kPRM:
      return "PRM";
  }
  return "?";
}

const char* TransitStatusName(TransitStatus status) {
  switch (status) {
    case TransitStatus::kOk:
      return "ok";
    case TransitStatus::kInvalidStart:
      return "invalid_start";
    case TransitStatus::kInvalidGoal:
      return "invalid_goal";
    case TransitStatus::kNoSolution:
      return "no_solution";
  }
  return "?";
}

bool SeedOmplOnce(std::uint32_t seed) {
  static std::once_flag once;  // OMPL's generator is process-wide; so is this flag
  bool seeded = false;
  std::call_once(once, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed == 0 ? 1u : seed);
    seeded = true;
  });
  return seeded;
}

struct TransitPlanner::Impl {
  std::shared_ptr<const PondSnapshot> pond;
  TransitParams params;

  // Extra margin for the dense re-check: any point of a curve is within half a step of a checked
  // sample, and clearance is 1-Lipschitz, so checked samples at clearance + step / 2 guarantee the
  // clearance everywhere along the curve.
  double RecheckMargin() const { return 0.5 * params.check_step_m + 1e-6; }
  // OMPL checks motions every ompl_resolution_m; its states keep this margin so that the curves it
  // accepts also pass the dense re-check.
  double PlannerMargin() const { return RecheckMargin() + 0.5 * params.ompl_resolution_m; }

  using Word = ob::DubinsStateSpace::DubinsPath;

  Word ShortestWord(const PatchedDubinsSpace& space, const Pose2& a, const Pose2& b) const {
    ob::State* sa = space.allocState();
    ob::State* sb = space.allocState();
    SetPose(sa, a);
    SetPose(sb, b);
    const Word w = space.Word(sa, sb);
    space.freeState(sb);
    space.freeState(sa);
    return w;
  }

  // Samples the word from a every <= step (both ends included; the last sample is b).
  void SampleCurve(const PatchedDubinsSpace& space, const Pose2& a, const Pose2& b,
                   const Word& word, double step, std::vector<Pose2>& out, bool skip_first) const {
    ob::State* sa = space.allocState();
    ob::State* s = space.allocState();
    SetPose(sa, a);
    const double len = word.length() * space.turning_radius_m();
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / step)));
    for (std::size_t i = skip_first ? 1 : 0; i <= n; ++i) {
      if (i == n) {
        out.push_back(b);
        break;
      }
      space.PoseOnPath(sa, word, static_cast<double>(i) / static_cast<double>(n), s);
      out.push_back(GetPose(s));
    }
    space.freeState(s);
    space.freeState(sa);
  }

  // Dense re-check of one word from a to b, stopping at the first blocked sample. Samples within
  // the free radius of a checked one (PondSnapshot::FreeRadius: every point that close is free;
  // arc length bounds the distance) are free without a look, so the answer is the one of checking
  // every sample, from far fewer poses.
  bool CurveFree(const PatchedDubinsSpace& space, const Pose2& a, const Pose2& b,
                 const Word& word) const {
    const double len = word.length() * space.turning_radius_m();
    const double margin = RecheckMargin();
    if (!std::isfinite(len) || !pond->IsFree(b.position(), margin)) return false;
    ob::State* sa = space.allocState();
    ob::State* s = space.allocState();
    SetPose(sa, a);
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / params.check_step_m)));
    const double ds = len / static_cast<double>(n);
    bool free = true;
    for (std::size_t i = 0; i < n && free;) {  // i = 0 is `a` itself
      space.PoseOnPath(sa, word, static_cast<double>(i) / static_cast<double>(n), s);
      const auto* st = s->as<SE2State>();
      const double r = pond->FreeRadius({st->getX(), st->getY()}, margin);
      free = r >= 0.0;
      i += 1 + SkippableSamples(r, ds, n - i);
    }
    space.freeState(s);
    space.freeState(sa);
    return free;
  }

  bool CurveFree(const PatchedDubinsSpace& space, const Pose2& a, const Pose2& b) const {
    return CurveFree(space, a, b, ShortestWord(space, a, b));
  }

  bool ChainFree(const PatchedDubinsSpace& space, const std::vector<Pose2>& v) const {
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (!CurveFree(space, v[i - 1], v[i])) return false;
    }
    return true;
  }

  // Dense poses of a chain of shortest words through `vertices`.
  void Output(const PatchedDubinsSpace& space, const std::vector<Pose2>& vertices,
              TransitResult& result) const {
    result.poses.clear();
    result.length_m = 0.0;
    for (std::size_t i = 1; i < vertices.size(); ++i) {
      const Word w = ShortestWord(space, vertices[i - 1], vertices[i]);
      SampleCurve(space, vertices[i - 1], vertices[i], w, params.output_step_m, result.poses,
                  i > 1);
      result.length_m += w.length() * space.turning_radius_m();
    }
  }

  // The shortest Dubins word from -> to whose curve is free (the fast path).
  bool Direct(const PatchedDubinsSpace& space, const Pose2& from, const Pose2& to,
              TransitResult& result) const {
    ob::State* sa = space.allocState();
    ob::State* sb = space.allocState();
    SetPose(sa, from);
    SetPose(sb, to);
    Word words[kMaxDubinsWords];
    const int count = space.AllWords(sa, sb, words);
    space.freeState(sb);
    space.freeState(sa);
    for (int k = 0; k < count; ++k) {
      if (CurveFree(space, from, to, words[k])) {
        result.poses.clear();
        SampleCurve(space, from, to, words[k], params.output_step_m, result.poses, false);
        result.length_m = words[k].length() * space.turning_radius_m();
        return true;
      }
    }
    return false;
  }

  static double DubinsLen(const PatchedDubinsSpace& space, const Pose2& a, const Pose2& b) {
    ob::State* sa = space.allocState();
    ob::State* sb = space.allocState();
    SetPose(sa, a);
    SetPose(sb, b);
    const double d = space.distance(sa, sb);
    space.freeState(sb);
    space.freeState(sa);
    return d;
  }

  // Greedy shortcut: from each kept vertex jump to the farthest later one the plain Dubins curve
  // reaches freely. Deterministic (no random shortcutting).
  std::vector<Pose2> Shortcut(const PatchedDubinsSpace& space, const std::vector<Pose2>& v) const {
    std::vector<Pose2> out{v.front()};
    std::size_t i = 0;
    while (i + 1 < v.size()) {
      std::size_t next = i + 1;
      for (std::size_t j = std::min(v.size() - 1, i + 64); j > i + 1; --j) {
        if (CurveFree(space, v[i], v[j])) {
          next = j;
          break;
        }
      }
      out.push_back(v[next]);
      i = next;
    }
    return out;
  }

  ob::PlannerPtr MakePlanner(const ob::SpaceInformationPtr& si, double range_m) const {
    switch (params.kind) {
      case PlannerKind::kRRT: {
        auto p = std::make_shared<og::RRT>(si);
        p->setGoalBias(0.0);  // the seeded sampler does the goal bias
        p->setRange(range_m);
        return p;
      }
      case PlannerKind::kRRTConnect: {
        auto p = std::make_shared<og::RRTConnect>(si);
        p->setRange(range_m);
        return p;
      }
      case PlannerKind::kKPIECE1: {
        auto p = std::make_shared<og::KPIECE1>(si);
        p->setRange(range_m);
        p->setGoalBias(params.goal_bias);
        return p;
      }
      case PlannerKind::kSST: {
        auto p = std::make_shared<og::SST>(si);
        p->setRange(range_m);
        p->setGoalBias(params.goal_bias);
        p->setSelectionRadius(0.5 * range_m);
        p->setPruningRadius(0.25 * range_m);
        return p;
      }
      case PlannerKind::kPRM:
        return std::make_shared<og::PRM>(si);
    }
    throw std::invalid_argument("TransitPlanner: unknown planner kind");
  }

  // One sampling-based attempt inside the box [lo, hi]; fills `result` on success.
  bool Sample(const Pose2& from, const Pose2& to, double radius, std::uint32_t seed, const Vec2& lo,
              const Vec2& hi, TransitResult& result) const {
    auto space = std::make_shared<PatchedDubinsSpace>(radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, lo.x);
    bounds.setLow(1, lo.y);
    bounds.setHigh(0, hi.x);
    bounds.setHigh(1, hi.y);
    space->setBounds(bounds);
    const bool rrt = params.kind == PlannerKind::kRRT;
    const double bias = rrt ? params.goal_bias : 0.0;
    space->setStateSamplerAllocator([seed, to, bias, lo, hi](const ob::StateSpace* s) {
      return std::make_shared<SeededSampler>(s, seed, to, bias, lo, hi);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<PondChecker>(si, *pond, PlannerMargin()));
    si->setMotionValidator(
        std::make_shared<SkippingDubinsMotionValidator>(si, *pond, PlannerMargin(), lo, hi));
    si->setStateValidityCheckingResolution(params.ompl_resolution_m / space->getMaximumExtent());
    si->setup();

    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    SetPose(start.get(), from);
    SetPose(goal.get(), to);
    if (!si->isValid(start.get()) || !si->isValid(goal.get())) return false;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, 1e-6);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));  // first path
    pdef->setOptimizationObjective(objective);

    const double range_m = std::max(params.range_factor * radius,
                                    params.range_window_fraction * geom::Distance(hi, lo));
    ob::PlannerPtr planner = MakePlanner(si, range_m);
    planner->setProblemDefinition(pdef);
    planner->setup();
    ob::IterationTerminationCondition iterations(params.max_iterations);
    const ob::PlannerTerminationCondition ptc =
        params.kind == PlannerKind::kPRM  // PRM evaluates the condition from two threads
            ? ob::timedPlannerTerminationCondition(params.time_limit_s)
            : ob::plannerOrTerminationCondition(
                  iterations, ob::timedPlannerTerminationCondition(params.time_limit_s));
    const ob::PlannerStatus status = planner->solve(ptc);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return false;
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Pose2> vertices;
    for (unsigned i = 0; i < static_cast<unsigned>(path->getStateCount()); ++i) {
      vertices.push_back(GetPose(path->getState(i)));
    }
    if (vertices.size() < 2) return false;
    vertices.front() = from;
    vertices.back() = to;
    result.planner_states = static_cast<std::uint32_t>(vertices.size());
    // the dense re-check decides; the planner's own path is the fallback of the shortcut
    std::vector<Pose2> shortened = Shortcut(*space, vertices);
    if (ChainFree(*space, shortened)) {
      Output(*space, shortened, result);
      return true;
    }
    if (ChainFree(*space, vertices)) {
      Output(*space, vertices, result);
      return true;
    }
    ++result.recheck_failures;
    return false;
  }
};

TransitPlanner::TransitPlanner(std::shared_ptr<const PondSnapshot> pond, TransitParams params,
                               std::uint32_t ompl_seed)
    : impl_(std::make_unique<Impl>()) {
  if (!pond) throw std::invalid_argument("TransitPlanner: null pond snapshot");
  if (!(params.output_step_m > 0.0) || !(params.check_step_m > 0.0) ||
      !(params.ompl_resolution_m > 0.0)) {
    throw std::invalid_argument("TransitPlanner: output, check and OMPL steps must be > 0");
  }
  if (params.check_step_m > 0.04 || params.ompl_resolution_m > 0.06) {
    throw std::invalid_argument(
        "TransitPlanner: check_step_m must be <= 0.04 and ompl_resolution_m <= 0.06 (the "
        "snapshot's grid covers clearance + 0.05 m)");
  }
  // the word types of dubins_words.h must be OMPL's, in OMPL's order
  for (int k = 0; k < kDubinsWordTypes; ++k) {
    for (std::size_t i = 0; i < 3; ++i) {
      const auto ours = DubinsWordSegments(k)[i];
      const auto theirs = ob::DubinsStateSpace::dubinsPathType[k][i];
      const bool same =
          (ours == DubinsSegment::kLeft && theirs == ob::DubinsStateSpace::DUBINS_LEFT) ||
          (ours == DubinsSegment::kRight && theirs == ob::DubinsStateSpace::DUBINS_RIGHT) ||
          (ours == DubinsSegment::kStraight && theirs == ob::DubinsStateSpace::DUBINS_STRAIGHT);
      if (!same)
        throw std::logic_error("TransitPlanner: OMPL's Dubins word table differs from ours");
    }
  }
  SeedOmplOnce(ompl_seed);
  impl_->pond = std::move(pond);
  impl_->params = params;
}

TransitPlanner::~TransitPlanner() = default;
TransitPlanner::TransitPlanner(TransitPlanner&&) noexcept = default;
TransitPlanner& TransitPlanner::operator=(TransitPlanner&&) noexcept = default;

const PondSnapshot& TransitPlanner::pond() const {
  return *impl_->pond;
}
const TransitParams& TransitPlanner::params() const {
  return impl_->params;
}

TransitResult TransitPlanner::Plan(const Pose2& from_in, const Pose2& to_in,
                                   double turning_radius_m, std::uint64_t query_seed,
                                   TransitMode mode) const {
  // OMPL's SE(2) bounds the yaw to [-pi, pi]: a tracker heading that has wound up past it
  // (a robot that has turned twice round) would be an invalid state to every sampler
  const Pose2 from{from_in.x_m, from_in.y_m, geom::WrapAngle(from_in.heading_rad)};
  const Pose2 to{to_in.x_m, to_in.y_m, geom::WrapAngle(to_in.heading_rad)};
  if (!(turning_radius_m > 0.0)) {
    throw std::invalid_argument("TransitPlanner::Plan: turning_radius_m must be > 0, got " +
                                std::to_string(turning_radius_m));
  }
  const Impl& m = *impl_;
  TransitResult result;
  const double margin = m.RecheckMargin();
  if (!m.pond->IsFree(from.position(), margin)) {
    result.status = TransitStatus::kInvalidStart;
    return result;
  }
  if (!m.pond->IsFree(to.position(), margin)) {
    result.status = TransitStatus::kInvalidGoal;
    return result;
  }
  const PatchedDubinsSpace space(turning_radius_m);

  // fast path: a single Dubins word (the shortest one that is free)
  if (mode != TransitMode::kSamplingOnly && m.Direct(space, from, to, result)) {
    result.status = TransitStatus::kOk;
    return result;
  }
  if (mode == TransitMode::kDirectOnly) return result;

  // sampling windows: the box around both poses grown by a margin and by every obstacle it
  // touches (so a detour around the obstacle fits), that box grown four times more, the pond
  const geom::Box pond_box = m.pond->bounds();
  const double grow = std::max(m.params.window_margin_m, 4.0 * turning_radius_m);
  geom::Box box = geom::GrowBox(geom::BoundingBox({from.position(), to.position()}), grow);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Polygon& o : m.pond->obstacles()) {
      const geom::Box obstacle = geom::BoundingBox(o);
      const geom::Box merged = geom::BoxUnion(box, geom::GrowBox(obstacle, grow));
      if (geom::BoxesOverlap(obstacle, box) && (merged.min != box.min || merged.max != box.max)) {
        box = merged;
        changed = true;
      }
    }
  }
  std::vector<geom::Box> windows;
  auto add_window = [&](const geom::Box& b) {
    const geom::Box w = geom::BoxIntersection(b, pond_box);
    if (!windows.empty() && geom::Distance(windows.back().min, w.min) < 1e-9 &&
        geom::Distance(windows.back().max, w.max) < 1e-9) {
      return;
    }
    windows.push_back(w);
  };
  add_window(box);
  add_window(geom::GrowBox(box, 4.0 * grow));
  add_window(pond_box);
  for (std::size_t w = 0; w < windows.size(); ++w) {
    ++result.windows_tried;
    const std::uint32_t seed = MixSeed(query_seed * 2654435761ULL + w);
    if (m.Sample(from, to, turning_radius_m, seed, windows[w].min, windows[w].max, result)) {
      result.sampled = true;
      result.status = TransitStatus::kOk;
      return result;
    }
  }
  result.status = TransitStatus::kNoSolution;
  return result;
}

double TransitPlanner::DubinsLength(const Pose2& from, const Pose2& to,
                                    double turning_radius_m) const {
  const PatchedDubinsSpace space(turning_radius_m);
  return Impl::DubinsLen(space, from, to);
}

SegmentCounts TransitPlanner::MotionCheckSegments(const Pose2& from, const Pose2& to,
                                                  double turning_radius_m) const {
  SegmentCounts counts;
  auto count_for = [&](const std::shared_ptr<ob::DubinsStateSpace>& space) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, impl_->pond->bounds().min.x);
    bounds.setLow(1, impl_->pond->bounds().min.y);
    bounds.setHigh(0, impl_->pond->bounds().max.x);
    bounds.setHigh(1, impl_->pond->bounds().max.y);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setStateValidityCheckingResolution(impl_->params.ompl_resolution_m /
                                           space->getMaximumExtent());
    si->setup();
    ob::ScopedState<> a(space);
    ob::ScopedState<> b(space);
    SetPose(a.get(), from);
    SetPose(b.get(), to);
    counts.resolution_m = space->getLongestValidSegmentLength();
    return space->validSegmentCount(a.get(), b.get());  // the stock count never calls dubins()
  };
  counts.dubins_length_m = DubinsLength(from, to, turning_radius_m);
  counts.patched = count_for(std::make_shared<PatchedDubinsSpace>(turning_radius_m));
  counts.stock = count_for(std::make_shared<StockDubinsSpace>(turning_radius_m));
  return counts;
}

}  // namespace swima::planner
