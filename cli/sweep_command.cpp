#include "sweep_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "sweep_collect.h"
#include "sweep_domain.h"
#include "sweep_file.h"
#include "sweep_runner.h"
#include "sweep_slurm.h"

namespace swima::cli {
namespace fs = std::filesystem;
namespace {

std::atomic<bool> g_sweep_stop{false};
void OnStop(int) {
  g_sweep_stop.store(true);
}

struct SweepArgs {
  std::string file;
  std::string out;  // default: sweeps/NAME
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  bool slurm = false;
  std::string partition;
  std::size_t max_parallel = 0;
  bool collect = false;
  bool dry_run = false;
  std::optional<std::size_t> run_index;
};

// The table, the page and, for a sweep with a pass rule, why each failing run failed.
void Collect(const SweepPaths& p, const Sweep& sweep, const std::vector<SweepRun>& runs) {
  const nlohmann::json rows = WriteCollection(p, sweep, runs);
  std::size_t not_done = 0;
  for (const auto& r : rows) not_done += r["state"] == "done" ? 0 : 1;
  if (sweep.survey_pass || !sweep.pass.empty()) PrintFailures(sweep, rows);
  std::fprintf(stderr,
               "swarm sweep: %zu runs (%zu not done); %s/sweep.csv, %s/pass_rates.csv, "
               "%s/sweep.html\n",
               runs.size(), not_done, p.out.c_str(), p.out.c_str(), p.out.c_str());
}

int Execute(const std::string& self, const SweepArgs& a) {
  const Sweep sweep = LoadSweep(a.file);
  const std::vector<SweepRun> runs = ExpandSweep(sweep);  // every mission checked: exit 2 here
  const SweepPaths p{
      self,
      fs::absolute(a.out.empty() ? "sweeps/" + sweep.name : a.out).lexically_normal().string()};
  if (a.dry_run) {
    std::printf("%s: %zu runs, each checked by the mission loader; output in %s\n", a.file.c_str(),
                runs.size(), p.out.c_str());
    for (const auto& r : runs) {
      std::printf("  %s", r.id.c_str());
      for (const auto& v : r.axis_values)
        std::printf(" %s=%s", v.key_path.c_str(), FlowText(v.value).c_str());
      if (r.repetition > 0) std::printf(" repetition=%zu", r.repetition);
      std::printf("\n");
    }
    return 0;
  }
  if (a.collect) {
    Collect(p, sweep, runs);
    return 0;
  }
  struct sigaction sa {};
  sa.sa_handler = OnStop;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  if (a.run_index) {
    if (*a.run_index >= runs.size())
      throw std::invalid_argument("--run-index " + std::to_string(*a.run_index) +
                                  ": the sweep has " + std::to_string(runs.size()) + " runs");
    // a Slurm task's domain follows its task id; the lock moves it on if a neighbour holds it
    const unsigned preferred =
        kFirstSweepDomain +
        static_cast<unsigned>(*a.run_index % (kLastSweepDomain - kFirstSweepDomain + 1));
    return RunIndex(p, runs[*a.run_index], preferred, g_sweep_stop);
  }
  if (a.slurm) {
    SlurmOptions o;
    o.partition = a.partition;
    o.max_parallel = a.max_parallel;
    return RunSlurm(p, fs::canonical(a.file).string(), sweep, runs, o, g_sweep_stop);
  }
  const int rc = RunLocal(p, sweep, runs, a.jobs, g_sweep_stop);
  if (rc != 130) Collect(p, sweep, runs);  // every run has ended: the table is complete
  return rc;
}

}  // namespace

void AddSweepCommand(CLI::App& app, const char* self_path) {
  auto a = std::make_shared<SweepArgs>();
  const std::string self = self_path;
  auto* cmd = app.add_subcommand(
      "sweep", "Run a mission over seeds, agent counts and mission keys (docs/sweeps.md)");
  cmd->add_option("file", a->file, "Sweep file (YAML)")->required();
  cmd->add_option("--out", a->out, "Output directory (default: sweeps/NAME)");
  cmd->add_option("--jobs", a->jobs, "Runs at once (default: one per core)")
      ->check(CLI::Range(static_cast<std::size_t>(1), static_cast<std::size_t>(232)));
  auto* slurm = cmd->add_flag("--slurm", a->slurm,
                              "Submit the unfinished runs as one Slurm job array and wait");
  cmd->add_option("--partition", a->partition, "With --slurm: the partition")->needs(slurm);
  cmd->add_option("--max-parallel", a->max_parallel,
                  "With --slurm: at most K array tasks at once (--array=...%K)")
      ->needs(slurm)
      ->check(CLI::PositiveNumber);
  auto* collect = cmd->add_flag("--collect", a->collect,
                                "Write OUT/sweep.csv and OUT/sweep.html from the runs so far");
  cmd->add_flag("--dry-run", a->dry_run, "Check every run's mission and list the runs");
  cmd->add_option("--run-index", a->run_index, "Run only run I (what each Slurm array task does)")
      ->excludes(slurm)
      ->excludes(collect);
  slurm->excludes(collect);
  cmd->callback([a, self]() {
    const int rc = Execute(self, *a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swima::cli
