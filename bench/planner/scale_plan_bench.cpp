// Planner-only scaling bench: plans a mission's survey for N agents exactly as the mission server
// does (with mission_server/survey_setup.h's pond, config, survey and agent specs) and prints the
// wall time of snapshot + plan, the way `timing.planning_time_ms` in report.json measures it.
//
// Usage: swima_planner_scale_bench MISSION.yaml N [N ...] [--repeat K] [--threads T]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "mission/load_mission.h"
#include "mission/placement.h"
#include "mission_server/survey_setup.h"
#include "swima/planner/survey_planner.h"

namespace sp = swima::planner;
namespace sm = swima::mission;
namespace ss = swima::server;
using Clock = std::chrono::steady_clock;

namespace {

double CpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec));
}

struct Outcome {
  double ms = 0.0;
  double cpu_ms = 0.0;
  std::size_t lanes = 0;
  std::size_t swept = 0;
  std::size_t sampled = 0;
  std::size_t direct = 0;
  double length_km = 0.0;
  std::uint64_t hash = 1469598103934665603ULL;
};

Outcome PlanOnce(const sm::Mission& m, unsigned threads) {
  const auto starts = sm::StartPoses(m);
  const auto t0 = Clock::now();
  const double cpu0 = CpuMs();
  auto pond = std::make_shared<const sp::PondSnapshot>(ss::SurveyPondDef(m));
  const sp::SurveyPlanner planner(pond, ss::SurveyPlannerConfig(m, threads));
  const sp::SurveyDef survey = ss::SurveyDefOf(m);
  const sp::SurveyPlan plan = planner.Plan(survey, ss::SurveyAgentSpecs(m, starts, *pond));
  Outcome o;
  o.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  o.cpu_ms = CpuMs() - cpu0;
  o.lanes = plan.lanes.size();
  for (const auto& a : plan.agents) {
    o.swept += a.lane_count;
    o.sampled += a.sampled_transits;
    o.direct += a.direct_transits;
    o.length_km += a.path_length_m / 1e3;
    for (const sp::PathPoint& p : a.path) {
      for (double v : {p.x_m, p.y_m}) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        for (int k = 0; k < 8; ++k) {
          o.hash ^= (bits >> (8 * k)) & 0xffu;
          o.hash *= 1099511628211ULL;
        }
      }
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mission_file;
  std::vector<std::size_t> counts;
  int repeat = 1;
  unsigned threads = 2;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      threads = static_cast<unsigned>(std::max(1, std::atoi(argv[++i])));
    } else if (mission_file.empty()) {
      mission_file = argv[i];
    } else {
      counts.push_back(static_cast<std::size_t>(std::atol(argv[i])));
    }
  }
  if (mission_file.empty() || counts.empty()) {
    std::fprintf(stderr, "usage: %s MISSION.yaml N [N ...] [--repeat K] [--threads T]\n", argv[0]);
    return 2;
  }
  const sm::Mission base = sm::LoadMission(mission_file);
  std::printf(
      "| agents | threads | plan ms (median of %d) | min ms | max ms | CPU ms (median) | lanes "
      "swept / built | "
      "sampled | direct | path km | path hash |\n",
      repeat);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t n : counts) {
    const sm::Mission m = sm::WithAgentCount(base, n);
    std::vector<double> ms;
    std::vector<double> cpu;
    Outcome last;
    for (int r = 0; r < repeat; ++r) {
      last = PlanOnce(m, threads);
      ms.push_back(last.ms);
      cpu.push_back(last.cpu_ms);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf(
        "| %zu | %u | %.0f | %.0f | %.0f | %.0f | %zu / %zu | %zu | %zu | %.2f | %016llx |\n", n,
        threads, ms[ms.size() / 2], ms.front(), ms.back(), cpu[cpu.size() / 2], last.swept,
        last.lanes, last.sampled, last.direct, last.length_km,
        static_cast<unsigned long long>(last.hash));
    std::fflush(stdout);
  }
  return 0;
}
