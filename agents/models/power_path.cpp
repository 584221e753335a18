#include "power_path.h"

#include <cmath>

namespace swima::models {

void DeriveTailPaths(PowerPathParams& p, double wire_ohm, const CellParams& cell) {
  const double tail2_path = wire_ohm + p.mosfet_on_ohm + cell.r0_ohm;
  p.tail_extra_ohm[0] = (std::sqrt(2.0) - 1.0) * tail2_path;
  p.tail_extra_ohm[1] = 0.0;
}

double ResetThresholdV(const PowerPathParams& p) {
  return p.regulator_v + p.dropout_v;
}

namespace {

// The ideal path: converters draw the rails' power from the cell, at any cell voltage.
PowerStep StepIdealPath(const PowerPathParams& p, const CellParams& cp, double wire_ohm,
                        PowerPathState& s, CellState& cell, const bool gate[2], double dt_s) {
  PowerStep out;
  double rail_w = s.mcu_powered ? p.regulator_v * p.electronics_current_a : 0.0;
  for (int k = 0; k < 2; ++k) {
    const double r = wire_ohm + p.mosfet_on_ohm + p.tail_extra_ohm[k];
    out.wire_current_a[k] = (gate[k] && s.mcu_powered) ? p.ideal_actuator_rail_v / r : 0.0;
    rail_w += p.ideal_actuator_rail_v * out.wire_current_a[k];
  }
  // constant-power load P on the cell: V = E - R0 I, V I = P / eta
  const double e = CellOcv(cp, cell.soc) - cell.v_rc_v;
  const double pw = rail_w / p.ideal_converter_efficiency;
  const double disc = e * e - 4.0 * cp.r0_ohm * pw;
  double i = disc > 0 ? (e - std::sqrt(disc)) / (2.0 * cp.r0_ohm) : e / (2.0 * cp.r0_ohm);
  double v = e - cp.r0_ohm * i;
  if (s.mcu_powered && v < cp.empty_v) {  // the protection cuts off: the agent is done
    s.mcu_powered = false;
    ++s.brownouts;
    out.reset_now = true;
    out.wire_current_a[0] = out.wire_current_a[1] = 0;
    i = 0;
    v = e;
  }
  if (!s.mcu_powered) i = 0;
  StepCell(cp, cell, i, v, dt_s);
  s.wire_current_a[0] = out.wire_current_a[0];
  s.wire_current_a[1] = out.wire_current_a[1];
  s.last_terminal_v = v;
  s.last_current_a = i;
  s.last_power_w = v * i;
  return out;
}

}  // namespace

PowerStep StepPowerPath(const PowerPathParams& p, const CellParams& cp, double wire_ohm,
                        PowerPathState& s, CellState& cell, const bool gate[2], double dt_s) {
  if (p.ideal_regulator) return StepIdealPath(p, cp, wire_ohm, s, cell, gate, dt_s);
  PowerStep out;
  const double base_a = s.mcu_powered ? p.electronics_current_a : 0.0;
  // gates are driven by the MCU: no MCU, no gate drive
  double r_path[2];
  double g = 0;
  for (int k = 0; k < 2; ++k) {
    r_path[k] = wire_ohm + p.mosfet_on_ohm + p.tail_extra_ohm[k];
    if (gate[k] && s.mcu_powered) g += 1.0 / r_path[k];
  }
  double v = CellTerminalVoltage(cp, cell, base_a, g);

  const double threshold = ResetThresholdV(p);
  if (s.mcu_powered && v < threshold) {
    // the supply collapses: the MCU resets, its pins float, the gates turn off
    s.mcu_powered = false;
    ++s.brownouts;
    out.reset_now = true;
    g = 0;
    v = CellTerminalVoltage(cp, cell, 0.0, 0.0);
  } else if (!s.mcu_powered && CellTerminalVoltage(cp, cell, p.electronics_current_a, 0.0) >
                                   threshold + p.reset_hysteresis_v) {
    s.mcu_powered = true;
    out.released_now = true;
  }

  double current = (s.mcu_powered && !out.released_now) ? p.electronics_current_a : 0.0;
  for (int k = 0; k < 2; ++k) {
    const bool on = gate[k] && s.mcu_powered && !out.reset_now && !out.released_now;
    out.wire_current_a[k] = on ? v / r_path[k] : 0.0;
    current += out.wire_current_a[k];
    s.wire_current_a[k] = out.wire_current_a[k];
  }
  StepCell(cp, cell, current, v, dt_s);
  s.last_terminal_v = v;
  s.last_current_a = current;
  s.last_power_w = v * current;
  return out;
}

}  // namespace swima::models
