// `swarm sweep FILE --slurm`: one Slurm job array over the unfinished runs. Each array task runs
// `swarm sweep FILE --out OUT --run-index $SLURM_ARRAY_TASK_ID`; Slurm does the scheduling,
// this waits with squeue and reports failed tasks with their Slurm state and stderr tail.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "sweep_file.h"
#include "sweep_runner.h"

namespace swima::cli {

struct SlurmOptions {
  std::string partition;         // empty: the cluster's default
  std::size_t max_parallel = 0;  // %K of --array; 0: no limit
  double poll_s = 2;             // squeue every this many seconds
};

// "0-5,7,9-12": the array indexes of `indexes` (sorted).
std::string ArraySpec(const std::vector<std::size_t>& indexes);

// sweep_file and p.out must be absolute paths on a file system every node shares.
int RunSlurm(const SweepPaths& p, const std::string& sweep_file, const Sweep& sweep,
             const std::vector<SweepRun>& runs, const SlurmOptions& o,
             const std::atomic<bool>& stop);

}  // namespace swima::cli
