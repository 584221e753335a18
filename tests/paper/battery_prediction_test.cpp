// The paper's 30 mAh prediction (Sec. III-D: 76 min) against the ideal power path (issue #17,
// item 11). The derivation (README, "The paper's 30 mAh prediction"): the paper divides the
// cell's nominal energy by a fixed 87 mW; the simulator's ideal path also draws a fixed power,
// independent of capacity, but pays the converter, the cell's R0 and the cut-off on top.
#include <gtest/gtest.h>

#include <map>

#include "agents/agent.h"
#include "experiments/experiment.h"
#include "agents/models/sma_tail.h"

namespace swima::experiments {
namespace {

// One run per capacity, shared by the tests below (each is about an hour of simulated time).
const ExperimentResult& IdealBatteryRun(double capacity_mah) {
  static std::map<double, ExperimentResult> runs;
  auto it = runs.find(capacity_mah);
  if (it != runs.end()) return it->second;
  ExperimentOptions o;
  o.name = "open-loop-battery";
  o.ideal_regulator = true;
  o.capacity_mah = capacity_mah;
  return runs.emplace(capacity_mah, RunExperiment(o)).first->second;
}

// What the paper computed: 87 mW is half of 14 mAh x 3.7 V spent in 18 min, and 76 min is
// all of 30 mAh x 3.7 V at that power (no converter, no internal resistance, no cut-off).
TEST(BatteryPrediction, PaperArithmetic) {
  const double power_mw = 0.5 * 14.0 * 3.7 / (18.0 / 60.0);  // mWh / h
  EXPECT_NEAR(power_mw, 86.3, 0.05);
  const double runtime_min = 30.0 * 3.7 / 87.0 * 60.0;
  EXPECT_NEAR(runtime_min, 76.6, 0.05);
}

// The ideal path's draw is (V_reg I_e + d V_rail^2 (1/r_1 + 1/r_2)) / eta: fixed rails, so the
// same for any cell. 30 mAh does not raise the power; the ideal regulator does (92.4 mW against
// the LDO path's 85 mW, whose wires see the sagged, discharging cell instead of 3.7 V).
TEST(BatteryPrediction, IdealPowerIsTheRailsOverTheConverterWhateverTheCapacity) {
  const AgentDef def = MakeDefaultAgentDef();
  const models::PowerPathParams& p = def.power;
  const double wire_ohm = models::WireResistanceOhm(def.sma);
  double wire_siemens = 0;
  for (int k = 0; k < 2; ++k)
    wire_siemens += 1.0 / (wire_ohm + p.mosfet_on_ohm + p.tail_extra_ohm[k]);
  const double duty = 0.05;  // Sec. III-C: each tail 5 % of the 1 s period, alternating
  const double rail_mw =
      1e3 * (p.regulator_v * p.electronics_current_a +
             duty * p.ideal_actuator_rail_v * p.ideal_actuator_rail_v * wire_siemens);
  EXPECT_NEAR(rail_mw, 87.8, 0.1);  // the paper's 87 mW goes into the rails
  const double cell_mw = rail_mw / p.ideal_converter_efficiency;

  const double p14 = IdealBatteryRun(14).sim.at("avg_power_mw").get<double>();
  const double p30 = IdealBatteryRun(30).sim.at("avg_power_mw").get<double>();
  EXPECT_NEAR(p14, cell_mw, 0.005 * cell_mw);
  EXPECT_NEAR(p30, cell_mw, 0.005 * cell_mw);
  EXPECT_NEAR(p30, p14, 0.001 * p14);
}

// At a fixed draw and the same R0, the runtime is the capacity times a fixed usable fraction:
// 30 / 14 of the 14 mAh run. The 61.7 min is the paper's 76.6 min times the converter and
// rail factor (87 / 92.4), the charge left at the 3.0 V cut-off (0.93), the cell's R0 and
// RC losses (0.91), and the model's 3.75 V mean OCV against the 3.7 V label (1.014).
TEST(BatteryPrediction, IdealRuntimeScalesWithCapacityAndFollowsTheLossBudget) {
  const auto& r14 = IdealBatteryRun(14);
  const auto& r30 = IdealBatteryRun(30);
  const double t14 = r14.sim.at("runtime_min").get<double>();
  const double t30 = r30.sim.at("runtime_min").get<double>();
  EXPECT_NEAR(t30 / t14, 30.0 / 14.0, 0.01 * 30.0 / 14.0);
  const double used = 1.0 - r30.sim.at("energy_left_fraction").get<double>();
  EXPECT_NEAR(used, 0.93, 0.01);
  const double budget_min = 76.6 * (87.0 / 92.4) * used * 0.91 * (3.75 / 3.7);
  EXPECT_NEAR(t30, budget_min, 0.02 * budget_min);
}

}  // namespace
}  // namespace swima::experiments
