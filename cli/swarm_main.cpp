// `swarm`: the one user-facing command. Subcommands register themselves here; bad setup
// (flags, files) is caught here and becomes a message and exit code 2.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>

#include "experiment_command.h"
#include "mission/mission_error.h"
#include "mission_commands.h"
#include "replay_command.h"
#include "sweep_command.h"

int main(int argc, char** argv) {
  CLI::App app{"swima-swarm: a swarm of Swima microswimmers over DDS"};
  app.require_subcommand(1);
  swima::cli::AddExperimentCommand(app);
  swima::cli::AddSimCommand(app);
  swima::cli::AddServerCommand(app);
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  swima::cli::AddRunCommand(app, self.c_str());
  swima::cli::AddSweepCommand(app, self.c_str());
  swima::cli::AddEchoCommands(app);
  swima::cli::AddReplayCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarm: " << e.what() << "\n(run 'swarm --help' or 'swarm SUBCOMMAND --help')\n";
    return 2;
  } catch (const swima::mission::MissionError& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarm: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
