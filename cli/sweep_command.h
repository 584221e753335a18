// `swarm sweep FILE`: a mission over seeds, agent counts and any mission key (docs/sweeps.md):
// run locally side by side, as a Slurm job array, or collect the results into a table and page.
#pragma once

#include <CLI/CLI.hpp>

namespace swima::cli {

void AddSweepCommand(CLI::App& app, const char* self_path);

}  // namespace swima::cli
