// `swarm sim`, `swarm server`, `swarm run`, `swarm echo`, `swarm topics`.
#pragma once

#include <CLI/CLI.hpp>

namespace swima::cli {

void AddSimCommand(CLI::App& app);
void AddServerCommand(CLI::App& app);
void AddRunCommand(CLI::App& app, const char* self_path);
void AddEchoCommands(CLI::App& app);

}  // namespace swima::cli
