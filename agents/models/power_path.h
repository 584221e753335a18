// The Swima's power path: cell -> (a) low-dropout regulator -> MCU + IMU, and
// (b) cell -> N-MOSFET -> SMA wire, one per tail. The MCU resets when the cell sags below
// the regulator's dropout threshold (the paper's hypothesis, Sec. III-C), and boots again
// once the supply recovers.
#pragma once

#include "battery.h"

namespace swima::models {

struct PowerPathParams {
  double regulator_v = 3.3;          // LDO output for MCU + IMU (assumed: 3.3 V part; the paper
                                     // does not name it; the LSM6DSOX tops out at 3.6 V)
  double dropout_v = 0.08;           // LDO dropout at a few mA (small-LDO datasheet class, assumed)
  double reset_hysteresis_v = 0.05;  // supply must recover this far above the threshold
  // MCU + IMU + regulator draw: PIC16F18326 at 32 MHz ~2.5 mA, LSM6DSOX gyro in high-
  // performance mode ~0.55 mA, LDO quiescent and pull-ups ~0.45 mA (datasheet-class values).
  double electronics_current_a = 3.5e-3;
  double mosfet_on_ohm = 0.25;  // small N-MOSFET Rds(on) at Vgs = 3.3 V (datasheet class)
  // Extra series resistance in tail 1's path (silver-epoxy joints, paper Fig. 2c, step 3).
  // Derived from Table I: c_1 = 2, c_2 = 1 gives equal wire energy per period only if tail 1's
  // wire power is half of tail 2's, i.e. its path resistance is sqrt(2) times larger.
  // Filled by DeriveTailPaths from the wire and cell resistances.
  double tail_extra_ohm[2] = {0.0, 0.0};
  // --ideal-regulator: circuitry that uses the whole charge (paper Sec. III-D's assumption
  // behind its 76 min prediction): a buck-boost converter holds the electronics and the SMA
  // drive at fixed rails whatever the cell voltage, so there is no brown-out reset; the
  // agent stops at the cell's cut-off voltage.
  bool ideal_regulator = false;
  double ideal_actuator_rail_v = 3.7;        // SMA drive rail at the cell's nominal voltage
  double ideal_converter_efficiency = 0.95;  // buck-boost converter at ~100 mW (datasheet class)
};

// Fills tail_extra_ohm from the wire (each SMA wire's resistance; the two are alike) and the
// cell, per the c_1 / c_2 derivation above.
void DeriveTailPaths(PowerPathParams& p, double wire_ohm, const CellParams& cell);

struct PowerPathState {
  bool mcu_powered = true;  // false while held in reset
  unsigned brownouts = 0;
  double last_terminal_v = 0;
  double last_current_a = 0;
  double last_power_w = 0;
  double wire_current_a[2] = {0, 0};
};

struct PowerStep {
  bool reset_now = false;     // MCU went into reset during this step
  bool released_now = false;  // MCU came out of reset during this step
  double wire_current_a[2] = {0, 0};
};

// Resolves one step of the power path for the requested MOSFET gates, draws the current
// from the cell and returns what the wires receive.
PowerStep StepPowerPath(const PowerPathParams& p, const CellParams& cp, double wire_ohm,
                        PowerPathState& s, CellState& cell, const bool gate[2], double dt_s);

// Battery voltage below which the MCU resets.
double ResetThresholdV(const PowerPathParams& p);

}  // namespace swima::models
