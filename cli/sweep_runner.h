// Running a sweep's runs: locally side by side (`--jobs N`), or one row (`--run-index I`, what
// each Slurm array task runs). Each run is a `swarm run` child process in OUT/runs/<id>/ with
// its own DDS domain; OUT/runs/<id>/status.json says how it ended.
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sweep_file.h"

namespace swima::cli {

struct SweepPaths {
  std::string self;  // the swarm binary
  std::string out;   // the sweep's output directory
  std::string RunDir(const SweepRun& run) const { return out + "/runs/" + run.id; }
};

// done: status.json says exit 0 and mission.yaml is this run's mission (the sweep file has not
// changed it since).
bool RunFinished(const SweepPaths& p, const SweepRun& run);

// Runs every unfinished run, at most `jobs` at once; prints a progress line. Returns 0 when all
// succeeded, 1 when some failed, 130 when stopped by `stop`.
int RunLocal(const SweepPaths& p, const Sweep& sweep, const std::vector<SweepRun>& runs,
             std::size_t jobs, const std::atomic<bool>& stop);

// Runs one run (skipped when finished) with a domain taken from `preferred_domain` on; the
// run's exit code.
int RunIndex(const SweepPaths& p, const SweepRun& run, unsigned preferred_domain,
             const std::atomic<bool>& stop);

}  // namespace swima::cli
