// SIGTERM and SIGINT as a flag the long-running commands (run, sim, server, replay --serve)
// poll, so that they stop at a step boundary and write what they have.
#pragma once

#include <atomic>

namespace swima::cli {

// Installs the handlers (again is harmless); the flag becomes true at the first signal.
void InstallStopHandlers();
const std::atomic<bool>& StopRequested();

}  // namespace swima::cli
