// A single Li-ion cell: OCV(state of charge), ohmic resistance, one RC polarisation pair and
// coulomb counting. Terminal voltage under a load current comes from StepCell.
#pragma once

#include <array>

namespace swima::models {

struct CellParams {
  // Capacity. The paper says 11 mAh (abstract, Fig. 2) and 14 mAh (Sec. I). 14 mAh is the
  // one consistent with its own arithmetic: 87 mW for 18 min is 94 J, half of
  // 14 mAh x 3.7 V = 186 J, matching "about half the energy unused" (11 mAh would give 68 mW).
  double capacity_mah = 14.0;
  // OCV vs SOC at 0, 0.05, 0.1, 0.2, ..., 1.0: the shape of a LiCoO2 polymer cell's rest curve,
  // 4.2 V full (paper: charged to 4.2 V), 3.0 V empty; its charge-weighted mean is 3.75 V,
  // close to the cell's 3.7 V nominal label (Powerstream GM301014H, paper Fig. 2).
  std::array<double, 12> ocv_v = {3.00, 3.40, 3.55, 3.63, 3.67, 3.70,
                                  3.73, 3.78, 3.84, 3.92, 4.03, 4.20};
  // Ohmic resistance. Calibrated against experiment open-loop-battery (runtime 18 min).
  double r0_ohm = 1.50;
  // Polarisation pair: 0.3 ohm, 20 s; typical small Li-ion RC-pair values (assumed). It
  // shapes the recovery after load is removed (resting voltage).
  double r1_ohm = 0.30;
  double tau1_s = 20.0;
  double empty_v = 3.0;  // protection cut-off (terminal voltage), typical Li-ion
};

CellParams MakeDefaultCellParams();

struct CellState {
  double soc = 1.0;          // state of charge, 0..1
  double v_rc_v = 0.0;       // voltage across the RC pair
  double charge_used_c = 0;  // coulomb counter
  double energy_out_j = 0;   // energy delivered at the terminals
};

double CellOcv(const CellParams& p, double soc);

// Energy (J) stored between soc_low and soc_high, integrating OCV over charge.
double CellEnergyJ(const CellParams& p, double soc_low, double soc_high);

// Terminal voltage for a load of `base_current_a` plus a resistive load `load_siemens`
// (SMA wires), before the step is applied.
double CellTerminalVoltage(const CellParams& p, const CellState& s, double base_current_a,
                           double load_siemens);

// Draws `current_a` for dt: updates SOC, the RC pair and the counters.
void StepCell(const CellParams& p, CellState& s, double current_a, double terminal_v, double dt_s);

}  // namespace swima::models
