#include "coupled_swimmer.h"

#include <cmath>

#include "mission/load_mission.h"
#include "mission/placement.h"
#include "sim/mission_setup.h"

namespace swima::testing {

namespace {
constexpr int kPhysicsPerStep = 10;  // 0.1 s pond steps of world::kPhysicsStepS (0.01 s)
}

CoupledSwimmers::CoupledSwimmers(const mission::Mission& m)
    : def_(sim::AgentDefFromMission(m)),
      pond_(std::make_unique<world::Pond>(sim::PondDefFromMission(m))),
      ticks_per_physics_(coupling::TicksPerPhysicsStep(def_)) {
  const auto starts = mission::StartPoses(m);
  for (size_t i = 0; i < starts.size(); ++i) {
    bodies_.push_back(
        pond_->AddSwimmer(starts[i].position_m.x, starts[i].position_m.y, starts[i].heading_rad));
    agents_.push_back(MakeAgentState(def_, m.seed, AgentId{static_cast<uint32_t>(i)}));
  }
  coupling_.resize(starts.size());
  views_.resize(starts.size());
}

void CoupledSwimmers::Step(const std::vector<server::SurveyCommand>& decisions) {
  std::vector<firmware::CommandMailbox> boxes(agents_.size());
  for (size_t i = 0; i < agents_.size() && i < decisions.size(); ++i) {
    const dds::HeadingCommand c =
        server::MakeCommand(static_cast<uint32_t>(i), views_[i], decisions[i], step_ + 1);
    boxes[i] = {true, c.seq, c.heading_rad, c.enable};
  }
  for (int k = 0; k < kPhysicsPerStep; ++k) {
    for (size_t i = 0; i < agents_.size(); ++i)
      coupling::TickThroughPhysicsStep(def_, ticks_per_physics_, agents_[i], coupling_[i], boxes[i],
                                       *pond_, bodies_[i]);
    pond_->Step(world::kPhysicsStepS);
  }
  ++step_;
  t_s_ = static_cast<double>(step_) * kPhysicsPerStep * world::kPhysicsStepS;
  for (size_t i = 0; i < agents_.size(); ++i) {
    const world::BodyState b = pond_->State(bodies_[i]);
    const auto seq = static_cast<uint32_t>(step_);
    server::ApplyPose({static_cast<uint32_t>(i), seq, t_s_, b.x_m, b.y_m, b.psi_rad}, views_);
    const auto fw = firmware::FirmwareReport(agents_[i].fw);
    dds::AgentTelemetry tm{};
    tm.agent_id = static_cast<uint32_t>(i);
    tm.seq = seq;
    tm.time_s = t_s_;
    tm.psi_hat_rad = fw.psi_hat_rad;
    tm.psi_d_rad = fw.psi_d_rad;
    tm.battery_v = agents_[i].power.last_terminal_v;
    tm.soc = agents_[i].cell.soc;
    tm.firmware_state = dds::ToWireFirmwareState(AgentHealthOf(agents_[i]));
    tm.brownouts = agents_[i].counters.brownouts;
    server::ApplyTelemetry(tm, views_);
  }
}

std::vector<server::SurveyAgentInput> CoupledSwimmers::Inputs() const {
  return server::SurveyInputs(views_, step_);
}

mission::Mission OneSwimaTank(double capacity_mah, double x_m, double y_m,
                              const std::string& survey_yaml) {
  return mission::ParseMission(
      "name: energy_tank\nseed: 3\npond:\n"
      "  boundary: [[0, 0], [2.5, 0], [2.5, 2.5], [0, 2.5]]\n"
      "agents:\n  count: 1\n  battery_capacity_mah: " +
          std::to_string(capacity_mah) + "\n  placement: {rule: explicit, poses: [[" +
          std::to_string(x_m) + ", " + std::to_string(y_m) + ", 0]]}\n" + survey_yaml,
      "energy_tank.yaml");
}

server::SurveyCommand CircleCommand(const world::BodyState& b, geom::Vec2 centre_m) {
  constexpr double kRadiusM = 0.5, kLeadRad = 0.6;
  const double a = std::atan2(b.y_m - centre_m.y, b.x_m - centre_m.x) + kLeadRad;
  return {true, std::atan2(centre_m.y + kRadiusM * std::sin(a) - b.y_m,
                           centre_m.x + kRadiusM * std::cos(a) - b.x_m)};
}

}  // namespace swima::testing
