#include "sweep_slurm.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sweep_process.h"

namespace swima::cli {
namespace fs = std::filesystem;
namespace {

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string WriteBatchScript(const SweepPaths& p, const std::string& sweep_file, const Sweep& sweep,
                             const std::string& array, const SlurmOptions& o) {
  const std::string dir = p.out + "/slurm";
  fs::create_directories(dir);
  const std::string script = dir + "/sweep.sbatch";
  std::ofstream f(script);
  f << "#!/bin/bash\n"
    << "# written by swarm sweep --slurm; one array task per unfinished run\n"
    << "#SBATCH --job-name=sweep-" << sweep.name << "\n"
    << "#SBATCH --array=" << array;
  if (o.max_parallel > 0) f << '%' << o.max_parallel;
  f << "\n"
    << "#SBATCH --output=" << dir << "/task-%a.out\n"
    << "#SBATCH --error=" << dir << "/task-%a.err\n";
  if (!o.partition.empty()) f << "#SBATCH --partition=" << o.partition << "\n";
  f << "exec " << ShellQuote(p.self) << " sweep " << ShellQuote(sweep_file) << " --out "
    << ShellQuote(p.out) << " --run-index \"$SLURM_ARRAY_TASK_ID\"\n";
  return script;
}

// ArrayTaskId -> JobState from `scontrol -o show job JOB` (kept for MinJobAge after the end)
std::map<std::string, std::string> TaskStates(const std::string& job) {
  std::map<std::string, std::string> states;
  const Captured c = CaptureOutput({"scontrol", "-o", "show", "job", job});
  std::istringstream lines(c.out);
  for (std::string line; std::getline(lines, line);) {
    std::string task, state;
    std::istringstream words(line);
    for (std::string w; words >> w;) {
      if (w.rfind("ArrayTaskId=", 0) == 0) task = w.substr(12);
      if (w.rfind("JobState=", 0) == 0) state = w.substr(9);
    }
    if (!task.empty()) states[task] = state;
  }
  return states;
}

std::size_t CountFinished(const SweepPaths& p, const std::vector<const SweepRun*>& todo) {
  std::size_t n = 0;
  for (const auto* r : todo) n += RunFinished(p, *r) ? 1 : 0;
  return n;
}

// squeue until the job has left the queue; false when stopped (the job is cancelled)
bool WaitForJob(const SweepPaths& p, const Sweep& sweep, const std::string& job,
                const std::vector<const SweepRun*>& todo, const SlurmOptions& o,
                const std::atomic<bool>& stop) {
  for (;;) {
    const Captured q = CaptureOutput({"squeue", "-h", "-j", job, "-o", "%T"});
    std::size_t queued = 0;
    std::istringstream lines(q.out);
    for (std::string line; std::getline(lines, line);) queued += line.empty() ? 0 : 1;
    if (q.exit_code != 0 || queued == 0) break;  // gone: squeue forgets ended jobs
    std::fprintf(stderr, "\rswarm sweep %s (slurm job %s): %zu/%zu done, %zu in the queue   ",
                 sweep.name.c_str(), job.c_str(), CountFinished(p, todo), todo.size(), queued);
    for (double waited = 0; waited < o.poll_s; waited += 0.1) {
      if (stop.load()) {
        CaptureOutput({"scancel", job});
        std::fprintf(stderr, "\nswarm sweep: stopped; slurm job %s cancelled\n", job.c_str());
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  return true;
}

}  // namespace

std::string ArraySpec(const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && idx[j + 1] == idx[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(idx[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(idx[j]);
    }
    i = j + 1;
  }
  return out;
}

int RunSlurm(const SweepPaths& p, const std::string& sweep_file, const Sweep& sweep,
             const std::vector<SweepRun>& runs, const SlurmOptions& o,
             const std::atomic<bool>& stop) {
  std::vector<const SweepRun*> todo;
  std::vector<std::size_t> indexes;
  for (const auto& r : runs)
    if (!RunFinished(p, r)) {
      todo.push_back(&r);
      indexes.push_back(r.index);
    }
  std::fprintf(stderr, "swarm sweep %s: %zu runs, %zu already done, %zu to submit\n",
               sweep.name.c_str(), runs.size(), runs.size() - todo.size(), todo.size());
  if (todo.empty()) return 0;
  const std::string script = WriteBatchScript(p, sweep_file, sweep, ArraySpec(indexes), o);
  const Captured sub = CaptureOutput({"sbatch", "--parsable", script});
  if (sub.exit_code != 0) throw std::runtime_error("sbatch " + script + " failed: " + sub.out);
  const std::string job = sub.out.substr(0, sub.out.find_first_of(";\n"));
  std::fprintf(stderr, "swarm sweep: submitted slurm job %s (array %s)\n", job.c_str(),
               ArraySpec(indexes).c_str());
  if (!WaitForJob(p, sweep, job, todo, o, stop)) return 130;
  const auto states = TaskStates(job);
  std::size_t failed = 0;
  for (const auto* r : todo) {
    if (RunFinished(p, *r)) continue;
    ++failed;
    const std::string task = std::to_string(r->index);
    const auto st = states.find(task);
    std::fprintf(stderr, "\nswarm sweep: run %s (slurm task %s_%s): %s\n", r->id.c_str(),
                 job.c_str(), task.c_str(),
                 st == states.end() ? "state unknown (no longer in scontrol)"
                                    : ("Slurm state " + st->second).c_str());
    const std::string tail =
        TailOf(p.out + "/slurm/task-" + task + ".err", 5) + TailOf(p.RunDir(*r) + "/stderr.log", 5);
    if (!tail.empty()) std::fprintf(stderr, "  stderr tail:\n%s", tail.c_str());
  }
  std::fprintf(stderr, "\rswarm sweep %s (slurm job %s): %zu/%zu done, %zu failed\n",
               sweep.name.c_str(), job.c_str(), todo.size() - failed, todo.size(), failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace swima::cli
