// `swarm sweep FILE --collect`: OUT/sweep.csv (one row per run: axis values, state, pass,
// the collected report.json figures, then the timing column run_wall_s) and a self-contained
// OUT/sweep.html with plots (sweep_html.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep_file.h"
#include "sweep_runner.h"

namespace swima::cli {

// A report.json figure by path; a path through a list sums the numbers of its items
// ("agents.energy_j"). Null when absent.
nlohmann::json Figure(const nlohmann::json& report, const std::string& path);

// The table as JSON rows (what the CSV and the page show).
nlohmann::json CollectRows(const SweepPaths& p, const Sweep& sweep,
                           const std::vector<SweepRun>& runs);

// Writes OUT/sweep.csv and OUT/sweep.html; returns the number of runs not done.
std::size_t WriteCollection(const SweepPaths& p, const Sweep& sweep,
                            const std::vector<SweepRun>& runs);

// The page: every row, plots drawn by its own inline script (no network).
std::string SweepHtml(const Sweep& sweep, const nlohmann::json& rows);

}  // namespace swima::cli
