#include "survey.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "survey_setup.h"

namespace swima::server {
namespace {

// A transit's poses as a guidance path (arc length along it; transit, not lane).
std::vector<planner::PathPoint> TransitPath(const planner::TransitResult& transit) {
  std::vector<planner::PathPoint> path;
  path.reserve(transit.poses.size());
  double s_m = 0;
  for (size_t j = 0; j < transit.poses.size(); ++j) {
    const auto& q = transit.poses[j];
    if (j > 0)
      s_m += std::hypot(q.x_m - transit.poses[j - 1].x_m, q.y_m - transit.poses[j - 1].y_m);
    planner::PathPoint pp;
    pp.x_m = q.x_m;
    pp.y_m = q.y_m;
    pp.heading_rad = q.heading_rad;
    pp.s_m = s_m;
    path.push_back(pp);
  }
  return path;
}

}  // namespace

Survey::Survey(const mission::Mission& m, const std::vector<mission::StartPose>& starts,
               std::function<void(const planner::PlanProgress&)> on_progress, unsigned threads)
    : m_(m) {
  const auto t0 = std::chrono::steady_clock::now();
  pond_ = std::make_shared<const planner::PondSnapshot>(SurveyPondDef(m));
  planner::PlannerConfig cfg = SurveyPlannerConfig(m, threads);
  cfg.on_progress = std::move(on_progress);
  planner_ = std::make_unique<planner::SurveyPlanner>(pond_, cfg);
  survey_ = SurveyDefOf(m);
  const size_t n = starts.size();
  plan_ = planner_->Plan(survey_, SurveyAgentSpecs(m, starts, survey_));
  guidance_params_ = planner::MakeDefaultGuidanceParams(kTurningRadiusM);
  guidance_.assign(n, {});
  plan_index_.assign(n, -1);
  for (size_t k = 0; k < plan_.agents.size(); ++k)
    if (plan_.agents[k].agent_id < n) plan_index_[plan_.agents[k].agent_id] = static_cast<int>(k);
  lost_.assign(n, 0);
  recalled_.assign(n, 0);
  finished_.assign(n, 0);
  current_lane_.assign(n, planner::kNoLane);
  recall_paths_.assign(n, {});
  adaptive_paths_.assign(n, {});
  adaptive_done_.assign(n, m.survey.adaptive ? 0 : 1);
  recall_soc_ = kEmptySoc + m.survey.reserve_fraction * (1.0 - kEmptySoc);
  planning_wall_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  // coverage grid over the region (cells of a quarter swath)
  grid_ = geom::GridOver(geom::BoundingBox(m.survey.region), m.survey.swath_m / 4);
  const int nx = grid_.nx;
  const double x0 = grid_.origin.x, cell_m = grid_.cell_m;
  in_region_.assign(grid_.size(), 0);
  unreachable_.assign(in_region_.size(), 0);
  covered_.assign(in_region_.size(), 0);
  // scanline fill: per row, the x-crossings of the region's and the obstacles' edges
  auto crossings = [](const geom::Polygon& poly, double y) {
    std::vector<double> xs;
    for (size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++) {
      const geom::Vec2& a = poly[k];
      const geom::Vec2& b = poly[j];
      if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    return xs;
  };
  for (int iy = 0; iy < grid_.ny; ++iy) {
    const double y = grid_.CellCentre(0, iy).y;
    std::vector<int8_t> row(static_cast<size_t>(nx), 0);
    auto fill = [&](const geom::Polygon& poly, int8_t value) {
      const auto xs = crossings(poly, y);
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        const int a = std::max(0, static_cast<int>(std::ceil((xs[k] - x0) / cell_m - 0.5)));
        const int b =
            std::min(nx - 1, static_cast<int>(std::floor((xs[k + 1] - x0) / cell_m - 0.5)));
        for (int ix = a; ix <= b; ++ix) row[static_cast<size_t>(ix)] = value;
      }
    };
    fill(m.survey.region, 1);
    for (const auto& ob : m.pond.obstacles) fill(ob.polygon, 0);
    for (int ix = 0; ix < nx; ++ix)
      if (row[static_cast<size_t>(ix)]) {
        in_region_[grid_.Index(ix, iy)] = 1;
        ++region_cells_;
      }
  }
}

void Survey::MarkCoverage(double x, double y) {
  const double r = m_.survey.swath_m / 2;
  // cells whose centre lies within r; below the origin ColumnOf floors where a cast would
  // truncate, which only adds cells farther than r
  const int ix0 = std::max(0, grid_.ColumnOf(x - r));
  const int ix1 = std::min(grid_.nx - 1, grid_.ColumnOf(x + r));
  const int iy0 = std::max(0, grid_.RowOf(y - r));
  const int iy1 = std::min(grid_.ny - 1, grid_.RowOf(y + r));
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const size_t i = grid_.Index(ix, iy);
      if (!in_region_[i] || covered_[i]) continue;
      if (geom::Distance(grid_.CellCentre(ix, iy), {x, y}) <= r) {
        covered_[i] = 1;
        ++covered_cells_;
      }
    }
}

double Survey::CoverageFraction() const {
  return region_cells_ ? static_cast<double>(covered_cells_) / static_cast<double>(region_cells_)
                       : 0.0;
}

bool Survey::Complete() const {
  return CoverageFraction() >= 0.999;
}

bool Survey::AllDone() const {
  for (size_t i = 0; i < lost_.size(); ++i) {
    if (!lost_[i] && !finished_[i] && plan_index_[i] >= 0) return false;  // still on its way
    if (!lost_[i] && !recalled_[i] && !adaptive_done_[i]) return false;   // still sampling
  }
  return true;
}

void Survey::Replan(const std::vector<SurveyAgentInput>& agents) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<planner::AgentSpec> specs;
  for (size_t i = 0; i < agents.size(); ++i) {
    if (lost_[i] || recalled_[i] || !agents[i].have_pose) continue;
    planner::AgentSpec a;
    a.id = static_cast<uint32_t>(i);
    a.start = {agents[i].x_m, agents[i].y_m, agents[i].psi_rad};
    const double usable = std::max(0.0, agents[i].soc - recall_soc_) / (1.0 - kEmptySoc);
    a.range_m = usable * kClosedLoopEnduranceS * kSpeedMS;
    a.turning_radius_m = kTurningRadiusM;
    if (!survey_.retrieval) a.retrieval = a.start;
    if (a.range_m > 0) specs.push_back(a);  // at or below the recall charge: nothing to give
  }
  if (specs.empty()) return;  // nobody can take the lost agent's lanes: they stay undone
  plan_ = planner_->Replan(survey_, plan_, done_lanes_, specs);
  ++replans_;
  for (auto& p : plan_index_) p = -1;
  for (size_t k = 0; k < plan_.agents.size(); ++k) {
    const uint32_t id = plan_.agents[k].agent_id;
    plan_index_[id] = static_cast<int>(k);
    guidance_[id] = {};
    finished_[id] = 0;
  }
  planning_wall_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool Survey::PlanAdaptiveLeg(size_t i, const SurveyAgentInput& a) {
  // the nearest unsampled cell in free water that no other agent is heading for
  for (int attempt = 0; attempt < 4; ++attempt) {
    double best = 1e300;
    size_t best_cell = 0;
    for (int iy = 0; iy < grid_.ny; ++iy)
      for (int ix = 0; ix < grid_.nx; ++ix) {
        const size_t c = grid_.Index(ix, iy);
        if (!in_region_[c] || covered_[c] || unreachable_[c]) continue;
        const auto [cx, cy] = grid_.CellCentre(ix, iy);
        bool taken = false;
        for (size_t j = 0; j < adaptive_paths_.size() && !taken; ++j)
          if (j != i && !adaptive_paths_[j].empty())
            taken = std::hypot(adaptive_paths_[j].back().x_m - cx,
                               adaptive_paths_[j].back().y_m - cy) < m_.survey.swath_m;
        const double d = std::hypot(cx - a.x_m, cy - a.y_m);
        if (!taken && d < best) {
          best = d;
          best_cell = c;
        }
      }
    if (best > 1e299) return false;
    const auto [cx, cy] = grid_.CellCentre(best_cell);
    const geom::Vec2 goal{cx, cy};
    if (!pond_->IsFree(goal)) {
      unreachable_[best_cell] = 1;
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto transit = planner_->transit().Plan(
        {a.x_m, a.y_m, a.psi_rad}, {cx, cy, std::atan2(cy - a.y_m, cx - a.x_m)}, kTurningRadiusM,
        m_.seed * 7919ull + adaptive_legs_);
    planning_wall_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (transit.status != planner::TransitStatus::kOk || transit.poses.size() < 2) {
      unreachable_[best_cell] = 1;
      continue;
    }
    adaptive_paths_[i] = TransitPath(transit);
    guidance_[i] = {};
    ++adaptive_legs_;
    return true;
  }
  return false;
}

std::vector<SurveyCommand> Survey::Step(double, const std::vector<SurveyAgentInput>& agents) {
  const size_t n = agents.size();
  bool replan = false;
  for (size_t i = 0; i < n; ++i)
    if (agents[i].lost && !lost_[i]) {
      lost_[i] = 1;
      replan = true;
    }
  if (replan) Replan(agents);

  std::vector<SurveyCommand> out(n);
  for (size_t i = 0; i < n; ++i) {
    const SurveyAgentInput& a = agents[i];
    if (!a.have_pose || lost_[i]) continue;
    MarkCoverage(a.x_m, a.y_m);  // the sensor samples wherever the agent swims
    const int k = plan_index_[i];
    if (k < 0 || finished_[i]) continue;
    const auto& plan_path = plan_.agents[static_cast<size_t>(k)].path;
    if (plan_path.empty()) {  // nothing it can reach: it stays where it is
      finished_[i] = 1;
      continue;
    }
    const geom::Pose2 pose{a.x_m, a.y_m, a.psi_rad};
    // energy-aware recall: below the reserve, a planned transit home (around obstacles)
    if (!recalled_[i] && a.soc < recall_soc_) {
      recalled_[i] = 1;
      const planner::PathPoint& home = plan_path.back();
      const auto t0 = std::chrono::steady_clock::now();
      const auto transit = planner_->transit().Plan(pose, {home.x_m, home.y_m, home.heading_rad},
                                                    kTurningRadiusM, m_.seed * 1000003ull + i);
      planning_wall_ms_ +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      auto& rp = recall_paths_[i];
      rp = TransitPath(transit);
      if (rp.size() < 2) {
        // no transit found: the rest of the planned path also ends at home, clear of obstacles
        rp.assign(plan_path.begin() + static_cast<std::ptrdiff_t>(std::min(
                                          guidance_[i].progress_index, plan_path.size() - 1)),
                  plan_path.end());
      }
      guidance_[i] = {};
    }
    const auto& path = recalled_[i] ? recall_paths_[i] : plan_path;
    const planner::GuidanceOutput g = planner::Guide(path, pose, guidance_params_, guidance_[i]);
    guidance_[i] = g.next;
    const auto& pp = path[std::min(g.next.progress_index, path.size() - 1)];
    if (g.on_lane) {
      if (pp.lane_id != current_lane_[i]) {
        if (current_lane_[i] != planner::kNoLane) done_lanes_.push_back(current_lane_[i]);
        current_lane_[i] = pp.lane_id;
      }
    }
    if (g.finished) {
      finished_[i] = 1;
      continue;
    }
    out[i] = {true, g.heading_ref_rad};
  }
  // adaptive phase: agents done with their lanes, and not yet recalled, go to unsampled water
  for (size_t i = 0; i < n; ++i) {
    const SurveyAgentInput& a = agents[i];
    if (!a.have_pose || lost_[i] || recalled_[i] || !finished_[i] || adaptive_done_[i]) continue;
    auto& path = adaptive_paths_[i];
    bool leg_done = path.empty();
    if (!path.empty()) {
      const planner::GuidanceOutput g =
          planner::Guide(path, {a.x_m, a.y_m, a.psi_rad}, guidance_params_, guidance_[i]);
      guidance_[i] = g.next;
      if (g.finished) {
        leg_done = true;
      } else {
        out[i] = {true, g.heading_ref_rad};
      }
    }
    if (leg_done && !PlanAdaptiveLeg(i, a)) {
      adaptive_done_[i] = 1;
      path.clear();
    }
  }
  return out;
}

nlohmann::json Survey::Report() const {
  nlohmann::json per_agent = nlohmann::json::array();
  uint32_t lanes = 0, turns = 0;
  for (const auto& a : plan_.agents) {
    lanes += a.lane_count;
    turns += a.turn_count;
    per_agent.push_back({{"id", a.agent_id},
                         {"status", planner::PlanStatusName(a.status)},
                         {"lanes", a.lane_count},
                         {"turns", a.turn_count},
                         {"path_length_m", a.path_length_m},
                         {"within_range", a.within_range}});
  }
  uint32_t recalled = 0, lost = 0;
  nlohmann::json lost_ids = nlohmann::json::array();
  for (size_t i = 0; i < recalled_.size(); ++i) {
    recalled += recalled_[i];
    lost += lost_[i];
    if (lost_[i]) lost_ids.push_back(i);
  }
  return {{"coverage_fraction", CoverageFraction()},
          {"lanes", lanes},
          {"turns", turns},
          {"plan_status", planner::PlanStatusName(plan_.status)},
          {"replans", replans_},
          {"agents_recalled", recalled},
          {"agents_lost", lost},
          {"agents_lost_ids", lost_ids},
          {"adaptive_legs", adaptive_legs_},
          {"plan", per_agent}};
}

}  // namespace swima::server
