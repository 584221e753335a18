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
  const auto specs = SurveyAgentSpecs(m, starts, *pond_);
  for (const auto& a : specs) home_poses_.push_back(*a.retrieval);
  plan_ = planner_->Plan(survey_, specs);
  guidance_params_ = planner::MakeDefaultGuidanceParams(kTurningRadiusM);
  home_guidance_params_ = guidance_params_;
  home_guidance_params_.acceptance_radius_m = kHomeAcceptanceM;
  home_guidance_params_.passed_end_radius_m = kTurningRadiusM;
  guidance_.assign(n, {});
  plan_index_.assign(n, -1);
  for (size_t k = 0; k < plan_.agents.size(); ++k)
    if (plan_.agents[k].agent_id < n) plan_index_[plan_.agents[k].agent_id] = static_cast<int>(k);
  lost_.assign(n, 0);
  recalled_.assign(n, 0);
  finished_.assign(n, 0);
  home_.assign(n, 0);
  recall_retry_s_.assign(n, 0.0);
  current_lane_.assign(n, planner::kNoLane);
  recall_paths_.assign(n, {});
  adaptive_paths_.assign(n, {});
  adaptive_done_.assign(n, m.survey.adaptive ? 0 : 1);
  energy_prior_ = EnergyPriorOf(m);
  energy_.assign(n, {});
  swimming_.assign(n, 0);
  home_length_m_.assign(n, -1.0);
  home_check_s_.assign(n, 0.0);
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
  for (size_t i = 0; i < lost_.size(); ++i)
    if (!lost_[i] && !home_[i] && plan_index_[i] >= 0) return false;  // sampling or homing
  return true;
}

bool Survey::Ended(double t_s) const {
  return all_home_since_s_ >= 0.0 && t_s - all_home_since_s_ >= kParkSettleS;
}

void Survey::Recall(size_t i, const SurveyAgentInput& a) {
  recalled_[i] = 1;
  guidance_[i] = {};
  const geom::Pose2 pose{a.x_m, a.y_m, a.psi_rad};
  const geom::Pose2& home = home_poses_[i];
  auto& rp = recall_paths_[i];
  rp.clear();
  // a few seeds before giving up: a sampling planner can miss on one and find on the next
  for (uint64_t attempt = 0; attempt < 3 && rp.size() < 2; ++attempt) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto transit = planner_->transit().Plan(pose, home, kTurningRadiusM,
                                                  m_.seed * 1000003ull + i + 7777ull * attempt);
    planning_wall_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    rp = TransitPath(transit);
  }
  if (rp.size() >= 2) return;
  const int k = plan_index_[i];
  if (k >= 0 && !finished_[i]) {
    // the rest of the planned path also ends at home, clear of obstacles; but it may be most
    // of the agent's lanes still: take it only when it is no longer than a way home may be
    // (EnergyLow's bound), or a recall on low energy swims on until the brown-out
    const auto& plan_path = plan_.agents[static_cast<size_t>(k)].path;
    const size_t from = std::min(guidance_[i].progress_index, plan_path.size() - 1);
    const double rest_m = plan_path.back().s_m - plan_path[from].s_m;
    if (rest_m <= HomeBoundM(i, a)) {
      rp.assign(plan_path.begin() + static_cast<std::ptrdiff_t>(from), plan_path.end());
    }
  }
  // else no path home from this pose (facing an obstacle within a turning radius): Step turns
  // it away from the nearest wall and plans again
}

double Survey::AwayFromWalls(const SurveyAgentInput& a) const {
  // the direction in which the distance to the nearest wall grows fastest (central
  // differences a centimetre apart, well under the 6 cm clearance)
  constexpr double kStepM = 0.01;
  const double gx = pond_->SignedDistance({a.x_m + kStepM, a.y_m}) -
                    pond_->SignedDistance({a.x_m - kStepM, a.y_m});
  const double gy = pond_->SignedDistance({a.x_m, a.y_m + kStepM}) -
                    pond_->SignedDistance({a.x_m, a.y_m - kStepM});
  return gx == 0.0 && gy == 0.0 ? a.psi_rad : std::atan2(gy, gx);
}

void Survey::Replan(const std::vector<SurveyAgentInput>& agents) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<planner::AgentSpec> specs;
  for (size_t i = 0; i < agents.size(); ++i) {
    if (lost_[i] || recalled_[i] || !agents[i].have_pose) continue;
    planner::AgentSpec a;
    a.id = static_cast<uint32_t>(i);
    a.start = {agents[i].x_m, agents[i].y_m, agents[i].psi_rad};
    const EnergyPrediction p = Prediction(i);
    a.range_m = p.range_m - m_.survey.reserve_fraction * p.full_range_m;
    a.turning_radius_m = kTurningRadiusM;
    a.retrieval = home_poses_[i];
    if (a.range_m > 0) specs.push_back(a);  // down to its reserve: nothing to give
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

std::vector<SurveyCommand> Survey::Step(double t_s, const std::vector<SurveyAgentInput>& agents) {
  const size_t n = agents.size();
  // the energy estimate: what each agent swam and used since the last step
  for (size_t i = 0; i < n; ++i) {
    const SurveyAgentInput& a = agents[i];
    if (!a.have_pose) continue;
    EnergyObservePose(energy_[i], t_s, a.x_m, a.y_m, a.psi_rad, swimming_[i]);
    EnergyObserveTelemetry(energy_[i], t_s, a.soc, a.health, a.brownouts, swimming_[i]);
  }
  bool replan = false;
  for (size_t i = 0; i < n; ++i)
    if (agents[i].lost && !lost_[i]) {
      lost_[i] = 1;  // tails off from now on: no reset loop out in the water
      replan = true;
    }
  if (replan) Replan(agents);
  // the region is covered: every agent still out comes home
  const bool complete = Complete();

  std::vector<SurveyCommand> out(n);
  for (size_t i = 0; i < n; ++i) {
    const SurveyAgentInput& a = agents[i];
    if (!a.have_pose || lost_[i] || home_[i]) continue;
    MarkCoverage(a.x_m, a.y_m);  // the sensor samples wherever the agent swims
    const int k = plan_index_[i];
    if (k < 0) continue;
    // energy-aware recall (the predicted range down to the reserve, the way home and a margin)
    // and the end of the survey: a transit home
    const bool low = !recalled_[i] && !complete && EnergyLow(i, a, t_s);
    if (!recalled_[i] && (low || complete)) {
      energy_recalls_ += low ? 1u : 0u;
      Recall(i, a);
      recall_retry_s_[i] = t_s + kRecallRetryS;
    }
    if (home_[i]) continue;
    if (recalled_[i] && recall_paths_[i].size() < 2) {
      // no transit home yet: swim away from the nearest wall, and plan again every second
      if (t_s >= recall_retry_s_[i]) {
        recall_retry_s_[i] = t_s + kRecallRetryS;
        Recall(i, a);
      }
      if (recall_paths_[i].size() < 2) {
        out[i] = {true, AwayFromWalls(a)};
        continue;
      }
    }
    if (recalled_[i]) {
      const planner::GuidanceOutput g = planner::Guide(recall_paths_[i], {a.x_m, a.y_m, a.psi_rad},
                                                       home_guidance_params_, guidance_[i]);
      guidance_[i] = g.next;
      if (g.finished) {
        home_[i] = 1;
        continue;
      }
      out[i] = {true, g.heading_ref_rad};
      continue;
    }
    if (finished_[i]) continue;  // the adaptive phase below
    const auto& plan_path = plan_.agents[static_cast<size_t>(k)].path;
    if (plan_path.empty()) {  // nothing it can reach: it stays where it is
      finished_[i] = home_[i] = 1;
      continue;
    }
    const planner::GuidanceOutput g =
        planner::Guide(plan_path, {a.x_m, a.y_m, a.psi_rad}, guidance_params_, guidance_[i]);
    guidance_[i] = g.next;
    const auto& pp = plan_path[std::min(g.next.progress_index, plan_path.size() - 1)];
    if (g.on_lane && pp.lane_id != current_lane_[i]) {
      if (current_lane_[i] != planner::kNoLane) done_lanes_.push_back(current_lane_[i]);
      current_lane_[i] = pp.lane_id;
    }
    if (g.finished) {
      finished_[i] = 1;
      // the planned path ends at home: without an adaptive phase the agent is there
      if (adaptive_done_[i]) recalled_[i] = home_[i] = 1;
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
      Recall(i, a);  // nothing left to sample: home
      recall_retry_s_[i] = t_s + kRecallRetryS;
    }
  }
  for (size_t i = 0; i < n; ++i) swimming_[i] = out[i].active ? 1 : 0;
  if (!AllDone()) {
    all_home_since_s_ = -1.0;
  } else if (all_home_since_s_ < 0.0) {
    all_home_since_s_ = t_s;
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
  // what the server measured of each agent's energy, and predicted, at the end
  nlohmann::json energy = nlohmann::json::array();
  for (size_t i = 0; i < energy_.size(); ++i) {
    const EnergyPrediction p = Prediction(i);
    energy.push_back({{"id", i},
                      {"speed_m_s", p.speed_m_s},
                      {"turn_rate_rad_s", p.turn_rate_rad_s},
                      {"discharge_soc_per_s", p.discharge_soc_per_s},
                      {"discharge_soc_per_m", p.discharge_soc_per_m},
                      {"time_to_brownout_s", p.time_to_brownout_s},
                      {"range_m", p.range_m},
                      {"browned_out", energy_[i].browned_out}});
  }
  uint32_t lost = 0;
  nlohmann::json lost_ids = nlohmann::json::array();
  for (size_t i = 0; i < recalled_.size(); ++i) {
    lost += lost_[i];
    if (lost_[i]) lost_ids.push_back(i);
  }
  return {{"coverage_fraction", CoverageFraction()},
          {"lanes", lanes},
          {"turns", turns},
          {"plan_status", planner::PlanStatusName(plan_.status)},
          {"replans", replans_},
          {"agents_recalled", energy_recalls_},
          {"agents_lost", lost},
          {"agents_lost_ids", lost_ids},
          {"adaptive_legs", adaptive_legs_},
          {"energy", energy},
          {"plan", per_agent}};
}

}  // namespace swima::server
