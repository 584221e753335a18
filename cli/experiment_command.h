// `swarm experiment NAME`: the paper's Section III experiments with one agent.
#pragma once

#include <CLI/CLI.hpp>

namespace swima::cli {

void AddExperimentCommand(CLI::App& app);

}  // namespace swima::cli
