// Planner benchmark: OMPL planners on hard Dubins transits of the default pond, the default
// 8-agent survey with each planner as the fallback, and 100 agents on a 40 m x 30 m pond.
// Prints markdown tables. Usage: swima_planner_bench [--seeds N] [--large-only] [--no-large]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "geom/shapes.h"
#include "swima/planner/survey_planner.h"
#include "swima/planner/transit_planner.h"

namespace sp = swima::planner;
namespace geom = swima::geom;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// FNV-1a over every path point's coordinates (bit patterns): equal hashes, identical paths.
std::uint64_t PathHash(const std::vector<sp::PathPoint>& path, std::uint64_t h) {
  for (const sp::PathPoint& p : path) {
    for (double v : {p.x_m, p.y_m}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      for (int k = 0; k < 8; ++k) {
        h ^= (bits >> (8 * k)) & 0xffu;
        h *= 1099511628211ULL;
      }
    }
  }
  return h;
}

const sp::PlannerKind kKinds[] = {sp::PlannerKind::kRRT, sp::PlannerKind::kRRTConnect,
                                  sp::PlannerKind::kKPIECE1, sp::PlannerKind::kSST,
                                  sp::PlannerKind::kPRM};

const char* Directed(sp::PlannerKind k) {
  switch (k) {
    case sp::PlannerKind::kRRT:
      return "yes (tree grows forward, NN by Dubins length from tree node)";
    case sp::PlannerKind::kRRTConnect:
      return "partly (goal tree grows backwards)";
    case sp::PlannerKind::kKPIECE1:
      return "yes (no distance used to grow)";
    case sp::PlannerKind::kSST:
      return "yes (forward tree)";
    case sp::PlannerKind::kPRM:
      return "no (undirected roadmap)";
  }
  return "?";
}

std::vector<sp::AgentSpec> DefaultAgents() {
  std::vector<sp::AgentSpec> agents;
  for (int i = 0; i < 8; ++i) {
    sp::AgentSpec a;
    a.id = static_cast<std::uint32_t>(i + 1);
    a.start = {0.25, 0.45 + 0.3 * i, 0.0};
    a.range_m = 60.0 + 10.0 * (i % 4);
    a.turning_radius_m = 0.1;
    agents.push_back(a);
  }
  return agents;
}

void TransitTable(int seeds) {
  struct Query {
    const char* name;
    geom::Pose2 from;
    geom::Pose2 to;
  };
  const Query queries[] = {
      {"detour through the obstacle", {1.4, 1.5, 0.0}, {2.6, 1.5, 0.0}},
      {"U-turn facing the obstacle", {1.45, 1.45, 0.0}, {1.45, 1.6, std::numbers::pi}},
      {"corner to far corner", {0.3, 0.3, std::numbers::pi}, {3.7, 2.7, 0.0}},
      {"loop turn at the wall", {3.857, 0.401, 0.0}, {3.857, 0.493, std::numbers::pi}},
  };
  const auto pond = std::make_shared<const sp::PondSnapshot>(sp::MakeDefaultPondDef());
  std::printf("\n### Hard transits, default pond (R = 0.1 m), sampling forced, %d seeds each\n\n",
              seeds);
  std::printf(
      "| planner | directed distance | query | success | mean time (ms) | max time (ms) | "
      "mean length (m) | planner states | re-check rejections |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (sp::PlannerKind kind : kKinds) {
    sp::TransitParams params;
    params.kind = kind;
    params.time_limit_s = 1.0;
    const sp::TransitPlanner planner(pond, params, 1);
    for (const Query& q : queries) {
      int ok = 0;
      double time_sum = 0.0;
      double time_max = 0.0;
      double length_sum = 0.0;
      double states_sum = 0.0;
      unsigned rejections = 0;
      for (int s = 1; s <= seeds; ++s) {
        const auto t0 = Clock::now();
        const sp::TransitResult r = planner.Plan(q.from, q.to, 0.1, static_cast<std::uint64_t>(s),
                                                 sp::TransitMode::kSamplingOnly);
        const double dt = Seconds(t0, Clock::now());
        time_sum += dt;
        time_max = std::max(time_max, dt);
        rejections += r.recheck_failures;
        if (r.status == sp::TransitStatus::kOk) {
          ++ok;
          length_sum += r.length_m;
          states_sum += r.planner_states;
        }
      }
      std::printf("| %s | %s | %s | %d/%d | %.1f | %.1f | %s | %s | %u |\n",
                  sp::PlannerKindName(kind), Directed(kind), q.name, ok, seeds,
                  1e3 * time_sum / seeds, 1e3 * time_max,
                  ok ? std::to_string(length_sum / ok).substr(0, 5).c_str() : "-",
                  ok ? std::to_string(states_sum / ok).substr(0, 4).c_str() : "-", rejections);
    }
  }
}

void SurveyTable(int seeds) {
  const auto pond = std::make_shared<const sp::PondSnapshot>(sp::MakeDefaultPondDef());
  sp::SurveyDef survey = sp::MakeDefaultSurveyDef();
  survey.retrieval = geom::Pose2{0.3, 1.5, std::numbers::pi};
  const auto agents = DefaultAgents();
  std::printf(
      "\n### Default survey: 4 m x 3 m pond, 0.6 m x 0.4 m obstacle, 8 agents, R = 0.1 m, "
      "swath 0.12 m, %d seeds\n\n",
      seeds);
  std::printf(
      "| fallback planner | agents ok | lanes swept / built | turns | sampled transits | "
      "direct transits | total length (m) | mean plan time (ms) | max plan time (ms) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (sp::PlannerKind kind : kKinds) {
    int agents_ok = 0;
    int lanes = 0;
    int built = 0;
    int turns = 0;
    int sampled = 0;
    int direct = 0;
    double length = 0.0;
    double time_sum = 0.0;
    double time_max = 0.0;
    for (int s = 1; s <= seeds; ++s) {
      sp::PlannerConfig config;
      config.seed = static_cast<std::uint64_t>(s);
      config.transit.kind = kind;
      config.transit.time_limit_s = 1.0;
      const sp::SurveyPlanner planner(pond, config);
      const auto t0 = Clock::now();
      const sp::SurveyPlan plan = planner.Plan(survey, agents);
      const double dt = Seconds(t0, Clock::now());
      time_sum += dt;
      time_max = std::max(time_max, dt);
      built += static_cast<int>(plan.lanes.size());
      for (const auto& a : plan.agents) {
        agents_ok += a.status == sp::PlanStatus::kOk ? 1 : 0;
        lanes += static_cast<int>(a.lane_count);
        turns += static_cast<int>(a.turn_count);
        sampled += static_cast<int>(a.sampled_transits);
        direct += static_cast<int>(a.direct_transits);
        length += a.path_length_m;
      }
    }
    std::printf("| %s | %.1f/8 | %.1f/%.1f | %.1f | %.1f | %.1f | %.2f | %.1f | %.1f |\n",
                sp::PlannerKindName(kind), static_cast<double>(agents_ok) / seeds,
                static_cast<double>(lanes) / seeds, static_cast<double>(built) / seeds,
                static_cast<double>(turns) / seeds, static_cast<double>(sampled) / seeds,
                static_cast<double>(direct) / seeds, length / seeds, 1e3 * time_sum / seeds,
                1e3 * time_max);
  }
}

void LargeTable(int seeds) {
  sp::PondDef def;
  def.boundary = geom::MakeRoundedRectangle(geom::Vec2{20.0, 15.0}, 40.0, 30.0, 2.0, 12);
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{10.0, 8.0}, 3.0, 2.0));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{28.0, 21.0}, 2.0, 4.0));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{20.0, 15.0}, 4.0, 1.5));
  def.obstacles.push_back({{31.0, 6.0}, {34.0, 7.0}, {33.0, 9.5}, {30.5, 9.0}});
  def.clearance_m = 0.03;
  const auto t_pond0 = Clock::now();
  const auto pond = std::make_shared<const sp::PondSnapshot>(def);
  const double pond_s = Seconds(t_pond0, Clock::now());
  sp::SurveyDef survey;
  survey.region =
      geom::CcwPolygon(geom::MakeRoundedRectangle(geom::Vec2{20.0, 15.0}, 39.0, 29.0, 1.5, 12));
  survey.swath_m = 0.12;
  std::vector<sp::AgentSpec> agents;
  for (int i = 0; i < 100; ++i) {
    sp::AgentSpec a;
    a.id = static_cast<std::uint32_t>(i + 1);
    a.start = {0.5, 2.5 + 25.0 * i / 99.0, 0.0};
    a.range_m = 90.0 + 10.0 * (i % 7);
    a.turning_radius_m = 0.1;
    a.retrieval = geom::Pose2{0.5, a.start.y_m, std::numbers::pi};
    agents.push_back(a);
  }
  std::printf(
      "\n### 100 agents, 40 m x 30 m pond, 4 obstacles, R = 0.1 m, swath 0.12 m, RRT "
      "fallback (snapshot built in %.1f ms)\n\n",
      1e3 * pond_s);
  std::printf(
      "| seed | threads | plan time (s) | agents ok | lanes swept / built | turns | detours | "
      "sampled transits | direct transits | total length (km) | path points | path hash |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int run = 0; run < 2 * seeds; ++run) {
    const int s = 1 + run / 2;
    const unsigned threads = run % 2 == 0 ? 1u : 2u;
    sp::PlannerConfig config;
    config.seed = static_cast<std::uint64_t>(s);
    config.threads = threads;
    const sp::SurveyPlanner planner(pond, config);
    const auto t0 = Clock::now();
    const sp::SurveyPlan plan = planner.Plan(survey, agents);
    const double dt = Seconds(t0, Clock::now());
    int ok = 0;
    int lanes = 0;
    int turns = 0;
    int detours = 0;
    int sampled = 0;
    int direct = 0;
    double length = 0.0;
    std::size_t points = 0;
    std::uint64_t hash = 1469598103934665603ULL;
    for (const auto& a : plan.agents) {
      ok += a.status == sp::PlanStatus::kOk ? 1 : 0;
      lanes += static_cast<int>(a.lane_count);
      turns += static_cast<int>(a.turn_count);
      detours += static_cast<int>(a.detour_count);
      sampled += static_cast<int>(a.sampled_transits);
      direct += static_cast<int>(a.direct_transits);
      length += a.path_length_m;
      points += a.path.size();
      hash = PathHash(a.path, hash);
    }
    std::printf("| %d | %u | %.3f | %d/100 | %d/%zu | %d | %d | %d | %d | %.2f | %zu | %016llx |\n",
                s, threads, dt, ok, lanes, plan.lanes.size(), turns, detours, sampled, direct,
                length / 1e3, points, static_cast<unsigned long long>(hash));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  bool large = true;
  bool small = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
      seeds = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--large-only") == 0) {
      small = false;
    } else if (std::strcmp(argv[i], "--no-large") == 0) {
      large = false;
    } else {
      std::fprintf(stderr, "usage: %s [--seeds N] [--large-only] [--no-large]\n", argv[0]);
      return 2;
    }
  }
  std::printf("## swima_planner benchmark (OMPL 1.5.2; one thread unless stated)\n");
  if (small) {
    TransitTable(seeds);
    SurveyTable(std::max(1, seeds / 2));
  }
  if (large) LargeTable(std::max(1, seeds / 5));
  return 0;
}
