#include "experiment_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace swima::cli {
namespace {

struct ExperimentArgs {
  std::vector<std::string> names;
  uint64_t seed = 1;
  bool json = false;
  std::string out_dir;
  double capacity_mah = 0;
  bool ideal_regulator = false;
};

void PrintTable(const experiments::ExperimentResult& r) {
  std::printf("experiment %s (seed %llu)\n", r.name.c_str(),
              static_cast<unsigned long long>(r.seed));
  std::printf("  %-28s %12s %12s\n", "quantity", "paper", "sim");
  for (auto it = r.sim.begin(); it != r.sim.end(); ++it) {
    if (!it->is_number()) continue;
    const auto p = r.paper.find(it.key());
    char paper[32] = "-";
    if (p != r.paper.end()) std::snprintf(paper, sizeof paper, "%.2f", p->get<double>());
    std::printf("  %-28s %12s %12.2f\n", it.key().c_str(), paper, it->get<double>());
  }
}

int Run(const ExperimentArgs& a) {
  int status = 0;
  for (const auto& name : a.names) {
    experiments::ExperimentOptions opt;
    opt.name = name;
    opt.seed = a.seed;
    opt.capacity_mah = a.capacity_mah;
    opt.ideal_regulator = a.ideal_regulator;
    const auto r = experiments::RunExperiment(opt);
    if (a.json) {
      nlohmann::json j = {
          {"experiment", r.name}, {"seed", r.seed}, {"paper", r.paper}, {"sim", r.sim}};
      std::cout << j.dump() << std::endl;
    } else {
      PrintTable(r);
    }
    if (!a.out_dir.empty()) {
      std::filesystem::create_directories(a.out_dir);
      const std::string path = a.out_dir + "/" + name + "_seed" + std::to_string(a.seed) + ".csv";
      experiments::WriteSeriesCsv(r, path);
      if (!a.json) std::printf("  series: %s\n", path.c_str());
    }
  }
  return status;
}

}  // namespace

void AddExperimentCommand(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  auto* cmd = app.add_subcommand(
      "experiment", "Run the paper's Section III experiments with one simulated Swima");
  std::vector<std::string> allowed = experiments::ExperimentNames();
  allowed.push_back("all");
  cmd->add_option("name", args->names,
                  "Experiment(s): open-loop-battery, heading-hold, "
                  "turn-left, turn-right, or all")
      ->required()
      ->check(CLI::IsMember(allowed));
  cmd->add_option("--seed", args->seed, "Random seed (non-negative integer)");
  cmd->add_flag("--json", args->json, "Print one JSON object per experiment");
  cmd->add_option("--out", args->out_dir, "Write each run's time series as CSV into DIR");
  cmd->add_option("--capacity-mah", args->capacity_mah, "Cell capacity in mAh (default 14)")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            double x = 0;
            try {
              x = std::stod(v);
            } catch (...) {
              return "capacity must be a number of mAh, got '" + v + "'";
            }
            return (x > 0 && x < 1e6) ? "" : "capacity must be positive mAh, got " + v;
          },
          "MAH"));
  cmd->add_flag("--ideal-regulator", args->ideal_regulator,
                "A power path that uses the whole charge (no brown-out resets)");
  cmd->callback([args]() {
    if (args->names.size() == 1 && args->names[0] == "all")
      args->names = experiments::ExperimentNames();
    const int rc = Run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swima::cli
