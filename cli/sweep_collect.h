// `swarm sweep FILE --collect`: OUT/sweep.csv (one row per run: axis values, state, pass,
// the collected report.json figures, why it did not pass, then the timing column run_wall_s),
// OUT/pass_rates.csv (per axis value) and a self-contained OUT/sweep.html with plots
// (sweep_html.cpp).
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

// Every axis value's runs, passed runs and pass rate (a suite's first axis: the missions).
nlohmann::json PassRates(const Sweep& sweep, const nlohmann::json& rows);

// Prints every run that did not pass with its reasons, then the pass rate per value of the
// first axis and overall.
void PrintFailures(const Sweep& sweep, const nlohmann::json& rows);

// Writes OUT/sweep.csv, OUT/pass_rates.csv and OUT/sweep.html; returns the rows.
nlohmann::json WriteCollection(const SweepPaths& p, const Sweep& sweep,
                               const std::vector<SweepRun>& runs);

// The page: every row, plots drawn by its own inline script (no network).
std::string SweepHtml(const Sweep& sweep, const nlohmann::json& rows);

}  // namespace swima::cli
