// Child processes of `swarm sweep`: one `swarm run` per run, and the Slurm clients.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace swima::cli {

// Starts argv[0] with argv; its stdout and stderr go to the files named (appended). keep_fd,
// if >= 0, stays open in the child (a domain's lock). The child gets SIGTERM if we die.
pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& stdout_file,
                  const std::string& stderr_file, int keep_fd);

struct Captured {
  int exit_code = -1;  // -1: could not start, or killed
  std::string out;     // stdout and stderr together
};
// Runs argv[0] (looked up on PATH) to its end and returns what it printed.
Captured CaptureOutput(const std::vector<std::string>& argv);

// "exited with code 1", "was killed by signal 9".
std::string DescribeStatus(int wait_status);

// The last `lines` lines of a text file ("" when it cannot be read).
std::string TailOf(const std::string& file, int lines);

}  // namespace swima::cli
