// The paper's Section III experiments with one simulated Swima in a Box2D pool:
// open-loop-battery (Sec. III-C), heading-hold, turn-left and turn-right (Sec. III-B).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "world/pond.h"

namespace swima::experiments {

struct ExperimentOptions {
  std::string name;  // one of ExperimentNames()
  uint64_t seed = 1;
  double capacity_mah = 0;  // <= 0: the default cell
  bool ideal_regulator = false;
  double sample_period_s = 0.05;  // time-series resolution
};

struct SeriesRow {
  double t_s, x_m, y_m, psi_rad, psi_hat_rad, psi_d_rad, u1, u2, battery_v, soc;
  AgentHealth state;
};

struct ExperimentResult {
  std::string name;
  uint64_t seed = 0;
  nlohmann::json paper;  // what the paper measured
  nlohmann::json sim;    // what the simulation measured
  std::vector<SeriesRow> series;
};

const std::vector<std::string>& ExperimentNames();

// The pool the experiments run in (a 2.5 m x 2.5 m tank; the paper does not give its size).
world::PondDef MakeExperimentPool(uint64_t seed);

// Throws std::invalid_argument for an unknown name or bad options.
ExperimentResult RunExperiment(const ExperimentOptions& opt);
ExperimentResult RunExperiment(const ExperimentOptions& opt, const AgentDef& def,
                               const world::PondDef& pool);

void WriteSeriesCsv(const ExperimentResult& r, const std::string& path);

}  // namespace swima::experiments
