#include "swima/planner/survey_planner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "geom/angle.h"
#include "plan_budget.h"
#include "swima/planner/allocation.h"
#include "swima/planner/coverage.h"

namespace swima::planner {

using geom::Pose2;
using geom::Vec2;

namespace {

std::uint64_t HashSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t h = seed ^ 0x243f6a8885a308d3ULL;
  for (std::uint64_t v : {a, b, c}) {
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
  }
  return h;
}

// One lane segment as the agent sweeps it.
struct Leg {
  LaneSegment seg;
  Vec2 entry;
  Vec2 exit;
  double heading_rad = 0.0;
  double trim_entry_m = 0.0;
  double trim_exit_m = 0.0;

  Vec2 dir() const { return geom::UnitFromAngle(heading_rad); }
  double length() const { return geom::Distance(exit, entry) - trim_entry_m - trim_exit_m; }
  Pose2 EntryPose(double extra) const {
    const Vec2 p = entry + dir() * (trim_entry_m + extra);
    return {p.x, p.y, heading_rad};
  }
  Pose2 ExitPose(double extra) const {
    const Vec2 p = exit - dir() * (trim_exit_m + extra);
    return {p.x, p.y, heading_rad};
  }
};

class PathWriter {
 public:
  explicit PathWriter(std::vector<PathPoint>& path) : path_(path) {}

  void Add(const Pose2& pose, bool on_lane, std::uint32_t lane_id) {
    Add(pose, geom::WrapAngle(pose.heading_rad), on_lane, lane_id);
  }

  // The same with geom::WrapAngle(pose.heading_rad) computed by the caller (once per lane).
  void Add(const Pose2& pose, double wrapped_heading_rad, bool on_lane, std::uint32_t lane_id) {
    double s = 0.0;
    if (!path_.empty()) {
      const PathPoint& last = path_.back();
      const double d = std::hypot(pose.x_m - last.x_m, pose.y_m - last.y_m);
      if (d < 1e-9) {  // same point: the lane flag of the later piece wins
        if (on_lane) {
          path_.back().on_lane = true;
          path_.back().lane_id = lane_id;
          path_.back().heading_rad = pose.heading_rad;
        }
        return;
      }
      s = last.s_m + d;
    }
    path_.push_back(
        {pose.x_m, pose.y_m, wrapped_heading_rad, s, on_lane ? lane_id : kNoLane, on_lane});
  }

 private:
  std::vector<PathPoint>& path_;
};

PlanStatus Worse(PlanStatus a, PlanStatus b) {
  auto rank = [](PlanStatus s) {
    switch (s) {
      case PlanStatus::kOk:
        return 0;
      case PlanStatus::kPartial:
        return 1;
      case PlanStatus::kNoSolution:
        return 2;
      case PlanStatus::kInvalidStart:
        return 3;
    }
    return 3;
  };
  return rank(a) >= rank(b) ? a : b;
}

void CheckAgents(std::span<const AgentSpec> agents) {
  std::set<std::uint32_t> ids;
  for (const AgentSpec& a : agents) {
    if (!ids.insert(a.id).second) {
      throw std::invalid_argument("SurveyPlanner: agent id " + std::to_string(a.id) +
                                  " appears twice");
    }
    if (!(a.turning_radius_m > 0.0)) {
      throw std::invalid_argument("SurveyPlanner: agent " + std::to_string(a.id) +
                                  " needs turning_radius_m > 0");
    }
  }
}

// Runs job(i) for i in [0, count) on up to `threads` threads; rethrows the first exception.
template <typename Job>
void ForEachAgent(std::size_t count, unsigned threads, const Job& job) {
  const std::size_t workers = std::min<std::size_t>(std::max(1u, threads), count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto run = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++) {
      try {
        job(i);
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

PlannerConfig MakeDefaultPlannerConfig() {
  return PlannerConfig{};
}

SurveyPlanner::SurveyPlanner(std::shared_ptr<const PondSnapshot> pond, PlannerConfig config)
    : pond_(pond),
      config_(config),
      transit_(std::move(pond), config.transit, static_cast<std::uint32_t>(config.seed)) {
  if (config_.lane_extra_margin_m < 0.5 * config_.transit.check_step_m) {
    throw std::invalid_argument(
        "SurveyPlanner: lane_extra_margin_m must be >= transit.check_step_m / 2");
  }
}

SurveyPlan SurveyPlanner::Plan(const SurveyDef& survey, std::span<const AgentSpec> agents) const {
  if (!(survey.swath_m > 0.0)) throw std::invalid_argument("SurveyPlanner::Plan: swath_m <= 0");
  CheckAgents(agents);
  PlanBudget budget(config_, agents.size());
  SurveyPlan plan;
  plan.allocation = AllocateStrips(*pond_, survey, agents);
  std::map<std::uint32_t, const AgentSpec*> by_id;
  for (const AgentSpec& a : agents) by_id[a.id] = &a;

  std::uint32_t next_line = 0;
  std::uint32_t next_id = 0;
  for (const Band& band : plan.allocation.bands) {
    LaneParams lp;
    lp.turn_room_m = by_id[band.agent_id]->turning_radius_m + config_.turn_margin_m;
    lp.min_lane_length_m = config_.min_lane_length_m;
    lp.extra_margin_m = config_.lane_extra_margin_m;
    std::vector<LaneSegment> lanes =
        BuildBandLanes(*pond_, survey, plan.allocation, band, lp, next_line, next_id);
    next_line +=
        static_cast<std::uint32_t>(std::ceil((band.hi_m - band.lo_m) / survey.swath_m)) + 1;
    next_id += static_cast<std::uint32_t>(lanes.size());
    plan.lanes.insert(plan.lanes.end(), lanes.begin(), lanes.end());
    budget.Lanes(0);  // the clock, between bands
  }
  budget.SetLanesTotal(plan.lanes.size());
  plan.agents.resize(agents.size());
  std::map<std::uint32_t, std::size_t> index_of;
  for (std::size_t k = 0; k < agents.size(); ++k) index_of[agents[k].id] = k;
  std::vector<std::vector<LaneSegment>> lanes_of(agents.size());
  for (const LaneSegment& l : plan.lanes) {
    if (const auto it = index_of.find(l.agent_id); it != index_of.end()) {
      lanes_of[it->second].push_back(l);
    }
  }
  // the agents with the most lane pieces (turns, detours) first, so that neither thread is left
  // with a long agent at the end; each plan depends only on its agent, not on the order
  std::vector<std::size_t> order(agents.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return lanes_of[a].size() > lanes_of[b].size();
  });
  ForEachAgent(agents.size(), config_.threads, [&](std::size_t i) {
    const std::size_t k = order[i];
    const AgentSpec& agent = agents[k];
    const std::optional<Pose2> retrieval = agent.retrieval ? agent.retrieval : survey.retrieval;
    plan.agents[k] = PlanAgentWithin(agent, lanes_of[k], plan.allocation.along, retrieval, budget);
  });
  for (const AgentPlan& a : plan.agents) plan.status = Worse(plan.status, a.status);
  return plan;
}

SurveyPlan SurveyPlanner::Replan(const SurveyDef& survey, const SurveyPlan& previous,
                                 std::span<const std::uint32_t> done_lane_ids,
                                 std::span<const AgentSpec> agents) const {
  CheckAgents(agents);
  SurveyPlan plan;
  plan.allocation = previous.allocation;
  plan.allocation.bands.clear();
  plan.lanes =
      SplitRemainingLanes(previous.lanes, done_lane_ids, agents, previous.allocation.across);
  std::vector<std::vector<LaneSegment>> lanes_of(agents.size());
  for (std::size_t k = 0; k < agents.size(); ++k) {
    Band band{agents[k].id, std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), 0.0};
    for (const LaneSegment& l : plan.lanes) {
      if (l.agent_id != agents[k].id) continue;
      lanes_of[k].push_back(l);
      band.lo_m = std::min(band.lo_m, l.offset_m);
      band.hi_m = std::max(band.hi_m, l.offset_m);
      band.area_m2 += l.length_m() * survey.swath_m;
    }
    if (!lanes_of[k].empty()) plan.allocation.bands.push_back(band);
  }
  plan.agents.resize(agents.size());
  PlanBudget budget(config_, agents.size(), plan.lanes.size());
  ForEachAgent(agents.size(), config_.threads, [&](std::size_t k) {
    const AgentSpec& agent = agents[k];
    const std::optional<Pose2> retrieval = agent.retrieval ? agent.retrieval : survey.retrieval;
    plan.agents[k] = PlanAgentWithin(agent, lanes_of[k], plan.allocation.along, retrieval, budget);
  });
  for (const AgentPlan& a : plan.agents) plan.status = Worse(plan.status, a.status);
  return plan;
}

AgentPlan SurveyPlanner::PlanAgent(const AgentSpec& agent, std::span<const LaneSegment> lanes,
                                   const Vec2& along, const std::optional<Pose2>& retrieval) const {
  PlanBudget budget(config_, 1, lanes.size());
  return PlanAgentWithin(agent, lanes, along, retrieval, budget);
}

AgentPlan SurveyPlanner::PlanAgentWithin(const AgentSpec& agent, std::span<const LaneSegment> lanes,
                                         const Vec2& along, const std::optional<Pose2>& retrieval,
                                         PlanBudget& budget) const {
  AgentPlan out;
  out.agent_id = agent.id;
  out.range_m = agent.range_m;
  const double radius = agent.turning_radius_m;
  const TransitParams& tp = config_.transit;
  const double check_margin = 0.5 * tp.check_step_m + 1e-6;
  if (!pond_->IsFree(agent.start.position(), check_margin)) {
    out.status = PlanStatus::kInvalidStart;
    budget.AgentDone();
    return out;
  }

  // lines across the sweep, segments along each line in sweep order
  std::map<std::uint32_t, std::vector<LaneSegment>> by_line;
  for (const LaneSegment& l : lanes) by_line[l.line].push_back(l);
  std::vector<std::uint32_t> line_ids;
  std::vector<double> offsets;
  for (auto& [line, segs] : by_line) {
    std::sort(segs.begin(), segs.end(), [&](const LaneSegment& x, const LaneSegment& y) {
      return geom::Dot(along, x.a) < geom::Dot(along, y.a);
    });
    line_ids.push_back(line);
    offsets.push_back(segs.front().offset_m);
  }
  const std::vector<std::size_t> order = OrderLines(offsets, 2.0 * radius);
  budget.Lanes(0);  // the clock, after ordering the lines
  const double heading_along = std::atan2(along.y, along.x);

  // of the four ways to run the order (reversed or not, first lane forward or not) take the one
  // that starts nearest the agent and ends nearest the retrieval point
  std::vector<Leg> legs;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int variant = 0; variant < 4; ++variant) {
    const bool reversed = (variant & 1) != 0;
    const bool first_forward = (variant & 2) == 0;
    std::vector<Leg> candidate;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t line = order[reversed ? order.size() - 1 - k : k];
      const bool forward = ((k % 2) == 0) == first_forward;
      std::vector<LaneSegment> segs = by_line[line_ids[line]];
      if (!forward) std::reverse(segs.begin(), segs.end());
      for (const LaneSegment& s : segs) {
        Leg leg;
        leg.seg = s;
        leg.entry = forward ? s.a : s.b;
        leg.exit = forward ? s.b : s.a;
        leg.heading_rad =
            forward ? heading_along : geom::WrapAngle(heading_along + std::numbers::pi);
        candidate.push_back(leg);
      }
    }
    if (candidate.empty()) break;
    double cost =
        geom::Distance(candidate.front().entry, agent.start.position()) +
        radius * std::abs(geom::WrapAngle(candidate.front().heading_rad - agent.start.heading_rad));
    if (retrieval) cost += geom::Distance(candidate.back().exit, retrieval->position());
    if (cost < best_cost - 1e-12) {
      best_cost = cost;
      legs = std::move(candidate);
    }
  }

  // walk: transit to each leg (trimming lane ends where a turn needs more room), then the lane
  double lanes_m = 0.0;
  for (const Leg& leg : legs) lanes_m += geom::Distance(leg.exit, leg.entry);
  out.path.reserve(static_cast<std::size_t>(1.25 * lanes_m / tp.output_step_m) + 16 * legs.size() +
                   64);  // lanes plus turns: one allocation for long paths
  PathWriter writer(out.path);
  writer.Add(agent.start, false, kNoLane);
  const double max_trim = config_.max_trim_factor * radius;
  int prev = -1;  // last leg reached, not yet written
  unsigned failures = 0;
  auto write_leg = [&](const Leg& leg) {
    // evenly spaced poses (<= output_step apart, both ends), written as they are made
    const Pose2 a = leg.EntryPose(0.0);
    const Pose2 b = leg.ExitPose(0.0);
    const Vec2 pa = a.position();
    const Vec2 pb = b.position();
    const auto n = static_cast<std::size_t>(
        std::max(1.0, std::ceil(geom::Distance(pb, pa) / tp.output_step_m)));
    const double wrapped = geom::WrapAngle(a.heading_rad);
    for (std::size_t k = 0; k <= n; ++k) {
      const Vec2 p = pa + (pb - pa) * (static_cast<double>(k) / static_cast<double>(n));
      writer.Add({p.x, p.y, a.heading_rad}, wrapped, true, leg.seg.id);
    }
    out.lane_ids.push_back(leg.seg.id);
    out.lane_length_m += leg.length();
    ++out.lane_count;
  };
  // every lane sample (<= check_step apart, both ends) is free
  auto lane_free = [&](const Leg& leg) {
    return pond_->SamplesFree(leg.EntryPose(0.0).position(), leg.ExitPose(0.0).position(),
                              tp.check_step_m, check_margin);
  };

  for (std::size_t i = 0; i <= legs.size(); ++i) {
    budget.Lanes(i > 0 ? 1 : 0);  // leg i - 1 done (swept or skipped); the clock
    const bool to_lane = i < legs.size();
    if (!to_lane && !retrieval) break;
    if (to_lane && !lane_free(legs[i])) {
      out.skipped_lane_ids.push_back(legs[i].seg.id);
      continue;
    }
    const bool from_lane = prev >= 0;
    Leg* from_leg = from_lane ? &legs[static_cast<std::size_t>(prev)] : nullptr;
    Leg* to_leg = to_lane ? &legs[i] : nullptr;
    auto from_pose = [&](double t) { return from_leg ? from_leg->ExitPose(t) : agent.start; };
    auto to_pose = [&](double t) { return to_leg ? to_leg->EntryPose(t) : *retrieval; };
    auto trim_fits = [&](double t_from, double t_to) {
      return (!from_leg || from_leg->length() - t_from >= config_.min_lane_length_m) &&
             (!to_leg || to_leg->length() - t_to >= config_.min_lane_length_m);
    };

    // lane to lane: single Dubins words first, shortening the lane ends (least total trim first)
    // where a turn needs more room than the lanes leave; then the sampling planner, untrimmed,
    // then trimmed by R at both ends. Detours (two pieces of one line): no trim search. From the
    // start or to the retrieval point: a single word, then the sampling planner untrimmed, and
    // only then trims.
    std::vector<std::pair<double, double>> trims;
    const bool detour = from_leg && to_leg && from_leg->seg.line == to_leg->seg.line;
    const int steps =
        detour ? 0 : static_cast<int>(std::floor(max_trim / config_.trim_step_m + 1e-9));
    for (int a = 0; a <= (from_leg ? steps : 0); ++a) {
      for (int b = 0; b <= (to_leg ? steps : 0); ++b) {
        trims.emplace_back(a * config_.trim_step_m, b * config_.trim_step_m);
      }
    }
    std::stable_sort(trims.begin(), trims.end(), [](const auto& x, const auto& y) {
      return x.first + x.second < y.first + y.second;
    });
    TransitResult found;
    std::pair<double, double> used{0.0, 0.0};
    bool sampled_untrimmed = false;
    if (!from_leg || !to_leg) {
      // from the start pose or to the retrieval point: plan around rather than shorten the lane
      found = transit_.Plan(from_pose(0.0), to_pose(0.0), radius,
                            HashSeed(config_.seed, agent.id, i, 0));
      sampled_untrimmed = true;
    }
    for (const auto& [t_from, t_to] : trims) {
      if (found.status == TransitStatus::kOk) break;
      if (!trim_fits(t_from, t_to)) continue;
      found = transit_.Plan(from_pose(t_from), to_pose(t_to), radius, 0, TransitMode::kDirectOnly);
      if (found.status == TransitStatus::kOk) {
        used = {t_from, t_to};
        break;
      }
      if (found.status != TransitStatus::kNoSolution) break;  // invalid start or goal
    }
    for (int attempt = sampled_untrimmed ? 1 : 0; attempt < 2 && found.status != TransitStatus::kOk;
         ++attempt) {
      const double t = attempt == 0 ? 0.0 : radius;
      if (!trim_fits(from_leg ? t : 0.0, to_leg ? t : 0.0)) continue;
      const std::uint64_t seed =
          HashSeed(config_.seed, agent.id, i, static_cast<std::uint64_t>(attempt));
      found = transit_.Plan(from_pose(t), to_pose(t), radius, seed, TransitMode::kSamplingOnly);
      used = {from_leg ? t : 0.0, to_leg ? t : 0.0};
    }
    if (found.status != TransitStatus::kOk) {
      if (to_lane) {
        out.skipped_lane_ids.push_back(legs[i].seg.id);
        if (++failures >= config_.max_failed_transits) {
          for (std::size_t k = i + 1; k < legs.size(); ++k) {
            out.skipped_lane_ids.push_back(legs[k].seg.id);
          }
          break;
        }
      }
      continue;
    }
    failures = 0;
    if (from_leg) {
      from_leg->trim_exit_m += used.first;
      write_leg(*from_leg);
      if (to_leg) {
        if (to_leg->seg.line == from_leg->seg.line) {
          ++out.detour_count;
        } else {
          ++out.turn_count;
        }
      }
    }
    if (to_leg) to_leg->trim_entry_m += used.second;
    for (const Pose2& p : found.poses) writer.Add(p, false, kNoLane);
    if (found.sampled) {
      ++out.sampled_transits;
    } else {
      ++out.direct_transits;
    }
    if (to_lane) {
      prev = static_cast<int>(i);
    } else {
      out.reaches_retrieval = true;
      prev = -2;  // written
    }
  }
  if (prev >= 0) write_leg(legs[static_cast<std::size_t>(prev)]);

  budget.AgentDone();
  out.path_length_m = out.path.empty() ? 0.0 : out.path.back().s_m;
  out.transit_length_m = out.path_length_m - out.lane_length_m;
  out.within_range = out.path_length_m <= agent.range_m;
  if (!legs.empty() && out.lane_count == 0) {
    out.status = PlanStatus::kNoSolution;
  } else if (!out.skipped_lane_ids.empty() || (retrieval && !out.reaches_retrieval)) {
    out.status = PlanStatus::kPartial;
  } else {
    out.status = PlanStatus::kOk;
  }
  return out;
}

}  // namespace swima::planner
