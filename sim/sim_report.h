// What the pond writes to OUT/: telemetry.csv (a row per agent and step, as published or not)
// and sim_report.json at the end (counters, per-agent figures, timing).
#pragma once

#include <fstream>
#include <string>

#include "command_replay.h"
#include "command_router.h"
#include "sim_state.h"

namespace swima::sim {

// Creates out_dir and opens its telemetry.csv with the header. Throws std::runtime_error.
std::ofstream OpenTelemetryCsv(const std::string& out_dir);
void WriteTelemetryRow(std::ostream& csv, const dds::AgentTelemetry& tm, AgentHealth health);

// Start-up times of the run (wall clock), for the report's timing.
struct SimStartup {
  double discovery_s = 0;  // until the server matched
  double startup_s = 0;    // until its ready
};

// Writes out_dir/sim_report.json.
void WriteSimReport(const SimConfig& config, const SimState& state, const CommandRouter& commands,
                    const CommandReplay* replay, const SimSummary& summary,
                    const SimStartup& startup);

}  // namespace swima::sim
