#include "mission_commands.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "map_png.h"
#include "mission_args.h"
#include "mission_server/server.h"
#include "report_html.h"
#include "sim/mission_setup.h"
#include "sim/sim_host.h"

namespace swima::cli {
namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) {
  g_stop.store(true);
}

void InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

pid_t Spawn(const std::string& self, const std::string& sub,
            const std::vector<std::string>& flags) {
  std::vector<std::string> args = {self, sub};
  args.insert(args.end(), flags.begin(), flags.end());
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execv(self.c_str(), argv.data());
    std::perror("execv");
    _exit(127);
  }
  return pid;
}

std::string Describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended";
}

// Scores the server's map (map_estimate.csv) against the pond's truth: the collector is the
// only place where both meet; the server itself never sees the truth.
void ScoreMap(const mission::Mission& m, const std::string& out_dir, nlohmann::json& survey) {
  std::ifstream f(out_dir + "/map_estimate.csv");
  if (!f) return;
  const world::PollutionField field = sim::FieldFromMission(m);
  std::string line;
  std::getline(f, line);  // header
  double sum_sq = 0, lo = 1e300, hi = -1e300;
  size_t n = 0;
  while (std::getline(f, line)) {
    int ix, iy, in;
    double x, y, mean, var;
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%d,%lf,%lf", &ix, &iy, &x, &y, &in, &mean, &var) !=
            7 ||
        !in)
      continue;
    const double truth = world::Concentration(field, x, y, m.end.max_time_s);
    sum_sq += (mean - truth) * (mean - truth);
    lo = std::min(lo, truth);
    hi = std::max(hi, truth);
    ++n;
  }
  if (n == 0) return;
  const double rmse = std::sqrt(sum_sq / static_cast<double>(n));
  survey["map_rmse"] = rmse;
  survey["map_nrmse"] = hi > lo ? rmse / (hi - lo) : 0.0;
  nlohmann::json errors = nlohmann::json::array();
  const auto estimates = survey.value("sources_estimated", nlohmann::json::array());
  for (const auto& src : field.sources) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : estimates)
      best =
          std::min(best, std::hypot(e.value("x_m", 0.0) - src.x_m, e.value("y_m", 0.0) - src.y_m));
    errors.push_back(best);
  }
  survey["source_errors_m"] = errors;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream f(path);
  if (!f) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(f);
  } catch (...) {
    return nlohmann::json::object();
  }
}

int RunBoth(const std::string& self, const MissionArgs& a) {
  const mission::Mission m = LoadWithOverrides(a);  // fail fast, exit 2, before any process
  std::filesystem::create_directories(a.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const auto flags = ForwardedFlags(a);
  auto server_flags = flags;
  if (!a.serve.empty()) server_flags.insert(server_flags.end(), {"--serve", a.serve});
  if (!a.url_file.empty()) server_flags.insert(server_flags.end(), {"--url-file", a.url_file});
  const pid_t server = Spawn(self, "server", server_flags);
  const pid_t sim = Spawn(self, "sim", flags);
  int sim_status = 0, server_status = 0;
  bool sim_done = false, server_done = false;
  std::chrono::steady_clock::time_point sim_end;
  std::chrono::steady_clock::time_point stopping{};  // when we asked a child to stop
  auto ask_to_stop = [&](pid_t pid) {
    kill(pid, SIGTERM);
    if (stopping == std::chrono::steady_clock::time_point{})
      stopping = std::chrono::steady_clock::now();
  };
  while (!(sim_done && server_done)) {
    if (!sim_done && waitpid(sim, &sim_status, WNOHANG) == sim) {
      sim_done = true;
      sim_end = std::chrono::steady_clock::now();
      if (!(WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0)) {
        std::fprintf(stderr, "swarm run: the pond process (swarm sim) %s; stopping the server\n",
                     Describe(sim_status).c_str());
        if (!server_done) ask_to_stop(server);
      }
    }
    if (!server_done && waitpid(server, &server_status, WNOHANG) == server) {
      server_done = true;
      if (!(WIFEXITED(server_status) && WEXITSTATUS(server_status) == 0)) {
        std::fprintf(stderr, "swarm run: the mission server (swarm server) %s; stopping the pond\n",
                     Describe(server_status).c_str());
        if (!sim_done) ask_to_stop(sim);
      }
    }
    // a child that ignores SIGTERM for 5 s is killed: swarm run never hangs
    if (stopping != std::chrono::steady_clock::time_point{} &&
        std::chrono::steady_clock::now() - stopping > std::chrono::seconds(5)) {
      if (!sim_done) kill(sim, SIGKILL);
      if (!server_done) kill(server, SIGKILL);
    }
    if (sim_done && !server_done &&
        std::chrono::steady_clock::now() - sim_end > std::chrono::seconds(15))
      ask_to_stop(server);
    if (g_stop.load()) {
      if (!sim_done) ask_to_stop(sim);
      if (!server_done) ask_to_stop(server);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool ok = WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0 &&
                  WIFEXITED(server_status) && WEXITSTATUS(server_status) == 0;
  // one report: the pond's truth, the server's view; wall-clock figures under timing only
  nlohmann::json sim_r = ReadJson(a.out_dir + "/sim_report.json");
  nlohmann::json srv_r = ReadJson(a.out_dir + "/server_report.json");
  nlohmann::json report = sim_r;
  report["survey"] = srv_r.value("survey", nlohmann::json::object());
  ScoreMap(m, a.out_dir, report["survey"]);
  if (m.outputs.render) {
    try {
      WriteMapPng(m, a.out_dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "swarm run: map.png not written: %s\n", e.what());
    }
  }
  for (auto it = srv_r["timing"].begin(); srv_r.contains("timing") && it != srv_r["timing"].end();
       ++it)
    report["timing"][it.key()] = it.value();
  nlohmann::json dds = sim_r.value("dds", nlohmann::json::object());
  const nlohmann::json srv_dds = srv_r.value("dds", nlohmann::json::object());
  for (auto it = srv_dds.begin(); it != srv_dds.end(); ++it) dds[it.key()] = it.value();
  dds["participants"] = m.agents.count + 2;
  report["dds"] = dds;
  report["timing"]["run_wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream(a.out_dir + "/report.json") << report.dump(2) << '\n';
  WriteReportHtml(report, a.out_dir);
  if (!a.quiet)
    std::fprintf(stderr,
                 "swarm run: %s, results in %s/ (report.json, telemetry.csv, samples.csv)\n",
                 ok ? "done" : "FAILED", a.out_dir.c_str());
  return ok ? 0 : 1;
}

}  // namespace

void AddSimCommand(CLI::App& app) {
  auto a = std::make_shared<MissionArgs>();
  auto free_run = std::make_shared<bool>(false);
  auto* cmd =
      app.add_subcommand("sim", "Host the pond and its agents (each its own DDS participant)");
  AddMissionOptions(cmd, *a);
  cmd->add_flag("--free-run", *free_run, "Lockstep without a server: do not wait for StepAck");
  cmd->callback([a, free_run]() {
    InstallStopHandlers();
    const auto m = LoadWithOverrides(*a);
    sim::SimOptions o;
    o.domain_id = a->domain;
    o.realtime_factor = a->realtime;
    o.out_dir = a->out_dir;
    o.quiet = a->quiet;
    o.wait_for_server = !*free_run;
    sim::RunSim(m, o, g_stop);
  });
}

void AddServerCommand(CLI::App& app) {
  auto a = std::make_shared<MissionArgs>();
  auto* cmd = app.add_subcommand("server", "Run the mission server");
  AddMissionOptions(cmd, *a);
  cmd->callback([a]() {
    InstallStopHandlers();
    const auto m = LoadWithOverrides(*a);
    server::ServerOptions o;
    o.domain_id = a->domain;
    o.lockstep = a->realtime <= 0;
    o.out_dir = a->out_dir;
    o.quiet = a->quiet;
    o.serve = a->serve;
    o.url_file = a->url_file;
    server::RunServer(m, o, g_stop);
  });
}

void AddRunCommand(CLI::App& app, const char* self_path) {
  auto a = std::make_shared<MissionArgs>();
  std::string self = self_path;
  auto* cmd = app.add_subcommand("run", "Run a mission: the pond and the server as two processes");
  AddMissionOptions(cmd, *a);
  cmd->callback([a, self]() {
    InstallStopHandlers();
    const int rc = RunBoth(self, *a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swima::cli
