// One SMA actuator and its tail: Joule heating of the nitinol wire, cooling, the
// martensite/austenite transformation with hysteresis, the four-bar transmission's stroke and
// the soft tail's thrust.
#pragma once

namespace swima::models {

struct SmaParams {
  // Wire: Dynalloy Flexinol 90 C HT, 0.0381 mm (0.0015 in) diameter (paper Sec. II).
  double diameter_m = 38.1e-6;          // paper
  double resistance_ohm_per_m = 827.0;  // Dynalloy data: 21 ohm/in for 0.0015 in wire
  double length_m = 0.018;              // assumed actuator wire length; sets the wire
                                        // resistance (14.9 ohm), checked against 87 mW
  double density_kg_m3 = 6450.0;        // nitinol (Dynalloy data)
  double specific_heat_j_kgk = 837.0;   // nitinol, 0.2 cal/(g C) (Dynalloy data)
  double latent_heat_j_kg = 24.2e3;     // transformation heat 5.78 cal/g (Dynalloy data)
  double a_s_c = 88.0;                  // austenite start, 90 C HT alloy (Dynalloy data)
  double a_f_c = 98.0;                  // austenite finish (Dynalloy data)
  double m_s_c = 72.0;                  // martensite start (Dynalloy data)
  double m_f_c = 62.0;                  // martensite finish (Dynalloy data)
  double ambient_c = 20.0;              // lab water / air temperature (assumed)
  // Effective heat-transfer coefficient to the surroundings. Calibrated against experiments
  // turn-left / turn-right (between still air, ~300, and still water, ~7000 W/m^2K, for a
  // 38 um wire: the wire runs along the hull at the water line).
  double h_w_m2k = 1500.0;
  double burn_c = 400.0;  // above this the wire loses its training (fault)

  // Transmission and tail.
  double stroke_max_rad = 0.70;  // full-contraction stroke of the four-bar output (~40 deg,
                                 // paper Fig. 2b: "significantly larger stroke angles"; assumed)
  double tail_tau_s = 0.030;     // soft tail's lag behind the transmission in water (assumed)
  // Thrust = k * (stroke rate)^2 (reactive, Lighthill-type thrust of a flapping tail).
  // Calibrated against experiment open-loop-battery (22.4 mm/s).
  double thrust_n_per_rad2_s2 = 0.7e-6;
};

SmaParams MakeDefaultSmaParams();

double WireResistanceOhm(const SmaParams& p);
double WireHeatCapacityJk(const SmaParams& p);
double WireLatentHeatJ(const SmaParams& p);
double WireCoolingWk(const SmaParams& p);

struct SmaState {
  double temperature_c = 20.0;
  double austenite = 0.0;  // transformed fraction, 0..1
  double stroke_rad = 0.0;
  double stroke_rate_rad_s = 0.0;
  double peak_temperature_c = 20.0;
  bool burnt = false;
};

SmaState MakeSmaState(const SmaParams& p);

// Heats the wire with `current_a` for dt and returns the tail's thrust (N, along the body).
double StepSmaTail(const SmaParams& p, SmaState& s, double current_a, double dt_s);

}  // namespace swima::models
