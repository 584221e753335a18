#include "power_path.h"

#include <cmath>

namespace swima::models {

void DeriveTailPaths(PowerPathParams& p, double wire_ohm, const CellParams& cell) {
  const double tail2_path = wire_ohm + p.mosfet_on_ohm + cell.r0_ohm;
  p.tail_extra_ohm[0] = (std::sqrt(2.0) - 1.0) * tail2_path;
  p.tail_extra_ohm[1] = 0.0;
}

double ResetThresholdV(const PowerPathParams& p) { return p.regulator_v + p.dropout_v; }

PowerStep StepPowerPath(const PowerPathParams& p, const CellParams& cp, double wire_ohm,
                        PowerPathState& s, CellState& cell, const bool gate[2], double dt_s) {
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

  const double threshold = p.ideal_regulator ? cp.empty_v : ResetThresholdV(p);
  if (s.mcu_powered && v < threshold) {
    // the supply collapses: the MCU resets, its pins float, the gates turn off
    s.mcu_powered = false;
    ++s.brownouts;
    out.reset_now = true;
    g = 0;
    v = CellTerminalVoltage(cp, cell, 0.0, 0.0);
  } else if (!s.mcu_powered && !p.ideal_regulator &&
             CellTerminalVoltage(cp, cell, p.electronics_current_a, 0.0) >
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
