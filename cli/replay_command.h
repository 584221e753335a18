// `swarm replay FILE.mcap`: a recorded run published on DDS again (recorder/player.h).
#pragma once

#include <CLI/CLI.hpp>

namespace swima::cli {

void AddReplayCommand(CLI::App& app);

}  // namespace swima::cli
