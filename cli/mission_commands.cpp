#include "mission_commands.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "agent_final_state.h"
#include "dds/security.h"
#include "map_png.h"
#include "mission_args.h"
#include "mission_metadata.h"
#include "mission_server/server.h"
#include "missionlog/mission_log.h"
#include "report_html.h"
#include "server_watch.h"
#include "sim/mission_setup.h"
#include "sim/sim_host.h"
#include "stop_signal.h"
#include "sweep_domain.h"

namespace swima::cli {
namespace {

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

// Scores the server's map (map_estimate.csv) against the pond's truth at truth_time_s (the
// run's end: the map is of the field the agents swam in, not of the field at end.max_time_s):
// the collector is the only place where both meet; the server itself never sees the truth.
void ScoreMap(const mission::Mission& m, const std::string& out_dir, double truth_time_s,
              nlohmann::json& survey) {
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
    const double truth = world::Concentration(field, x, y, truth_time_s);
    sum_sq += (mean - truth) * (mean - truth);
    lo = std::min(lo, truth);
    hi = std::max(hi, truth);
    ++n;
  }
  if (n == 0) return;
  survey["truth_time_s"] = truth_time_s;
  const double rmse = std::sqrt(sum_sq / static_cast<double>(n));
  survey["map_rmse"] = rmse;
  survey["map_nrmse"] = hi > lo ? rmse / (hi - lo) : 0.0;
  nlohmann::json errors = nlohmann::json::array();
  nlohmann::json active = nlohmann::json::array();  // the sources the truth at its time holds
  const auto estimates = survey.value("sources_estimated", nlohmann::json::array());
  for (const auto& src : field.sources) {
    active.push_back(truth_time_s >= src.start_s && truth_time_s <= src.stop_s);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : estimates)
      best =
          std::min(best, std::hypot(e.value("x_m", 0.0) - src.x_m, e.value("y_m", 0.0) - src.y_m));
    errors.push_back(best);
  }
  survey["source_errors_m"] = errors;
  survey["sources_active_at_end"] = active;
}

// When the run ended: the pond's sim_time_s; without a pond report (the pond died), the time of
// the last sample the server kept (samples.csv), else end.max_time_s.
double RunEndTimeS(const mission::Mission& m, const nlohmann::json& report,
                   const std::string& out_dir) {
  if (report.contains("sim_time_s")) return report["sim_time_s"].get<double>();
  std::ifstream f(out_dir + "/samples.csv");
  std::string line;
  std::getline(f, line);  // header
  double last_s = -1;
  while (std::getline(f, line)) {
    unsigned agent = 0, seq = 0;
    double t_s = 0;
    if (std::sscanf(line.c_str(), "%u,%u,%lf", &agent, &seq, &t_s) == 3)
      last_s = std::max(last_s, t_s);
  }
  return last_s >= 0 ? last_s : m.end.max_time_s;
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

// --secure DIR: a DIR that does not exist yet is made by scripts/make_security.sh for this
// mission's agents; an existing one must hold every file the run needs (the message names the
// first missing one). Both children get DIR as an absolute path.
void PrepareSecurity(MissionArgs& a, size_t agent_count) {
  if (a.secure_dir.empty()) return;
  if (!std::filesystem::exists(a.secure_dir)) {
    std::string script = std::string(SWIMA_SOURCE_DIR) + "/scripts/make_security.sh";
    std::string agents = std::to_string(agent_count);
    std::string bash = "/bin/bash", flag = "--agents";
    if (!a.quiet)
      std::fprintf(stderr, "swarm run: %s does not exist: creating DDS Security credentials\n",
                   a.secure_dir.c_str());
    char* argv[] = {bash.data(), script.data(), a.secure_dir.data(),
                    flag.data(), agents.data(), nullptr};
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      execv(bash.c_str(), argv);
      std::perror("execv /bin/bash");
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      throw std::runtime_error("swarm run: " + script + " " + a.secure_dir + " " +
                               Describe(status));
  }
  a.secure_dir = std::filesystem::absolute(a.secure_dir).lexically_normal().string();
  dds::CheckSecurityDir(a.secure_dir, agent_count);
}

// --- the mission log's header: what `swarm run --resume DIR` needs to start the same mission

uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string FileText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

nlohmann::json LogHeader(const MissionArgs& a, const mission::Mission& m) {
  const std::string file =
      std::filesystem::absolute(ResolveMissionPath(a.mission_file)).lexically_normal().string();
  nlohmann::json h = {
      {"mission_file", file},      {"mission_fnv1a", std::to_string(Fnv1a(FileText(file)))},
      {"mission", m.name},         {"seed", m.seed},
      {"agents", m.agents.count},  {"domain", a.domain},
      {"realtime", a.realtime},    {"lockstep", a.lockstep},
      {"faults", a.faults},        {"no_render", a.no_render},
      {"secure_dir", a.secure_dir}};
  h["overrides"] = nlohmann::json::object();
  if (a.seed) h["overrides"]["seed"] = *a.seed;
  if (a.agents) h["overrides"]["agents"] = *a.agents;
  if (a.duration_s) h["overrides"]["duration_s"] = *a.duration_s;
  if (a.screenshot_every_s) h["overrides"]["screenshot_every_s"] = *a.screenshot_every_s;
  return h;
}

// The mission of DIR/mission.log. Throws std::invalid_argument (exit 2) naming the file and the
// problem: no DIR, no log, a log of another version, a corrupt header, a changed mission file.
MissionArgs ArgsFromLog(const std::string& dir) {
  if (!std::filesystem::is_directory(dir))
    throw std::invalid_argument("--resume " + dir + ": no such directory");
  const std::string path = missionlog::LogPath(dir);
  nlohmann::json h;
  try {
    h = missionlog::ReadMissionLog(path).header;
  } catch (const missionlog::LogError& e) {
    throw std::invalid_argument(std::string("--resume: ") + e.what());
  }
  MissionArgs a;
  try {
    a.mission_file = h.at("mission_file").get<std::string>();
    a.domain = h.value("domain", 0u);
    a.realtime = h.value("realtime", 0.0);
    a.lockstep = h.value("lockstep", false);
    a.faults = h.value("faults", std::vector<std::string>{});
    a.no_render = h.value("no_render", false);
    a.secure_dir = h.value("secure_dir", std::string());
    const nlohmann::json o = h.value("overrides", nlohmann::json::object());
    if (o.contains("seed")) a.seed = o.at("seed").get<uint64_t>();
    if (o.contains("agents")) a.agents = o.at("agents").get<size_t>();
    if (o.contains("duration_s")) a.duration_s = o.at("duration_s").get<double>();
    if (o.contains("screenshot_every_s"))
      a.screenshot_every_s = o.at("screenshot_every_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--resume: " + path + ": corrupt header (" + e.what() + ")");
  }
  if (!std::filesystem::is_regular_file(a.mission_file))
    throw std::invalid_argument("--resume: " + path + ": its mission file " + a.mission_file +
                                " does not exist");
  if (h.value("mission_fnv1a", std::string()) != std::to_string(Fnv1a(FileText(a.mission_file))))
    throw std::invalid_argument("--resume: " + path + ": the mission file " + a.mission_file +
                                " changed since the log was written");
  a.out_dir = dir;
  return a;
}

// SIGUSR1 from the pond: a server_crash fault is due (si_value: the fault's index)
// and the server is killed right here, so that it dies at the fault's simulated time
std::atomic<int> g_crash_fault{-1};
std::atomic<int> g_crashes_signalled{0};
std::atomic<pid_t> g_server_pid{0};
void OnServerCrash(int, siginfo_t* info, void*) {
  const pid_t server = g_server_pid.load();
  if (server > 0) kill(server, SIGKILL);  // async-signal-safe
  g_crash_fault.store(info->si_value.sival_int);
  g_crashes_signalled.fetch_add(1);
}

int RunBoth(const std::string& self, const MissionArgs& args, bool resume) {
  const mission::Mission m = LoadWithOverrides(args);  // fail fast, exit 2, before any process
  MissionArgs a = args;
  PrepareSecurity(a, m.agents.count);
  std::filesystem::create_directories(a.out_dir);
  // the run's DDS domain is held with the lock file sweeps and tests take (cli/sweep_domain.h),
  // so a sweep started beside this run never picks it; held already (a sweep's own run, a test
  // that locked it, or a user's second run on purpose): the run goes on, told so
  const std::optional<DomainLock> domain_lock = DomainLock::TryTake(a.domain);
  if (!domain_lock && !a.quiet)
    std::fprintf(stderr,
                 "swarm run: DDS domain %u is held by another swima process on this machine "
                 "(a sweep, a test or another run): they will hear each other\n",
                 a.domain);
  const auto t0 = std::chrono::steady_clock::now();
  const auto flags = ForwardedFlags(a);
  auto server_flags = flags;
  if (!a.serve.empty()) server_flags.insert(server_flags.end(), {"--serve", a.serve});
  if (!a.url_file.empty()) server_flags.insert(server_flags.end(), {"--url-file", a.url_file});
  if (!a.foxglove.empty()) server_flags.insert(server_flags.end(), {"--foxglove", a.foxglove});
  if (!a.foxglove_url_file.empty())
    server_flags.insert(server_flags.end(), {"--foxglove-url-file", a.foxglove_url_file});
  auto sim_flags = flags;
  sim_flags.insert(sim_flags.end(), {"--notify-pid", std::to_string(getpid())});
  if (resume) {
    server_flags.push_back("--resume");
    sim_flags.push_back("--resume");
  }
  struct sigaction sa {};
  sa.sa_sigaction = OnServerCrash;
  sa.sa_flags = SA_SIGINFO;
  sigaction(SIGUSR1, &sa, nullptr);
  int crashes_seen = g_crashes_signalled.load();

  pid_t server = Spawn(self, "server", server_flags);
  g_server_pid.store(server);
  const pid_t sim = Spawn(self, "sim", sim_flags);
  int sim_status = 0, server_status = 0;
  bool sim_done = false, server_done = false;
  // after the pond's last step the server maps and writes its report: minutes for a large
  // run, so it is stopped only when idle for 60 s, or an hour after the pond ended
  ServerWatch server_watch(60.0, 3600.0);
  auto now_s = []() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  std::chrono::steady_clock::time_point stopping{};                 // when we asked a child to stop
  std::optional<std::chrono::steady_clock::time_point> restart_at;  // server_crash: a restart due
  uint32_t server_crashes = 0, server_restarts = 0;
  bool crashed_for_good = false;  // a server_crash without restart_after_s
  auto ask_to_stop = [&](pid_t pid) {
    kill(pid, SIGTERM);
    if (stopping == std::chrono::steady_clock::time_point{})
      stopping = std::chrono::steady_clock::now();
  };
  auto resume_hint = [&]() {
    std::fprintf(stderr, "swarm run: continue the mission with: swarm run --resume %s\n",
                 a.out_dir.c_str());
  };
  bool server_reaped = false;  // by the waitpid below, before the crash was seen here
  while (!(sim_done && server_done)) {
    // a server_crash fault: kill -9 the server now; restart it resuming from the log when due
    if (g_crashes_signalled.load() != crashes_seen && (!server_done || server_reaped) &&
        !restart_at) {
      crashes_seen = g_crashes_signalled.load();
      const int idx = g_crash_fault.load();
      const mission::ServerCrash* crash =
          idx >= 0 && static_cast<size_t>(idx) < m.faults.size()
              ? std::get_if<mission::ServerCrash>(&m.faults[static_cast<size_t>(idx)].effect)
              : nullptr;
      const double restart_s =
          crash ? crash->restart_after_s : std::numeric_limits<double>::infinity();
      g_server_pid.store(0);
      if (!server_reaped) {
        kill(server, SIGKILL);  // the handler did; this covers a signal that came before spawn
        waitpid(server, &server_status, 0);
      }
      server_reaped = false;
      server_done = false;
      ++server_crashes;
      if (std::isfinite(restart_s)) {
        // lockstep: the pond waits, so the delay is wall time; real time: simulated seconds
        // and not before the dead server's DDS lease is out (missionlog::kDeadServerLeaseS)
        const double wall_s = RealtimeFactor(m) > 0
                                  ? restart_s / RealtimeFactor(m)
                                  : std::max(restart_s, missionlog::kDeadServerLeaseS);
        if (!a.quiet)
          std::fprintf(stderr,
                       "swarm run: server_crash fault: mission server killed (SIGKILL), "
                       "restarting it from %s in %.1f s\n",
                       missionlog::LogPath(a.out_dir).c_str(), wall_s);
        restart_at = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(wall_s));
      } else {
        server_done = true;
        crashed_for_good = true;
        std::fprintf(stderr,
                     "swarm run: server_crash fault without restart_after_s: mission server "
                     "killed (SIGKILL); stopping the pond\n");
        if (!sim_done) ask_to_stop(sim);
      }
    }
    if (restart_at && std::chrono::steady_clock::now() >= *restart_at) {
      restart_at.reset();
      auto flags_resume = server_flags;
      if (!resume) flags_resume.push_back("--resume");
      server = Spawn(self, "server", flags_resume);
      g_server_pid.store(server);
      ++server_restarts;
      if (sim_done) server_watch.PondEnded(now_s(), ProcessCpuS(server));  // its watch starts now
    }
    if (!sim_done && waitpid(sim, &sim_status, WNOHANG) == sim) {
      sim_done = true;
      server_watch.PondEnded(now_s(), ProcessCpuS(server));
      if (!(WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0)) {
        std::fprintf(stderr, "swarm run: the pond process (swarm sim) %s; stopping the server\n",
                     Describe(sim_status).c_str());
        if (!server_done && !restart_at) ask_to_stop(server);
        if (restart_at) {  // nobody to restart it for
          restart_at.reset();
          server_done = true;
        }
      }
    }
    if (!server_done && !restart_at && waitpid(server, &server_status, WNOHANG) == server) {
      server_done = true;
      if (g_crashes_signalled.load() != crashes_seen) {
        server_reaped = true;  // killed by the handler: the crash block above takes it next
        continue;
      }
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
      if (!server_done && !restart_at) kill(server, SIGKILL);
    }
    if (sim_done && !server_done && !restart_at &&
        stopping == std::chrono::steady_clock::time_point{} &&
        server_watch.ShouldStop(now_s(), ProcessCpuS(server))) {
      std::fprintf(stderr,
                   "swarm run: the mission server is idle (or still busy an hour) after the "
                   "pond ended; stopping it\n");
      ask_to_stop(server);
    }
    if (StopRequested().load()) {
      if (!sim_done) ask_to_stop(sim);
      if (!server_done && !restart_at) ask_to_stop(server);
      if (restart_at) {
        restart_at.reset();
        server_done = true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool server_ok =
      !crashed_for_good && WIFEXITED(server_status) && WEXITSTATUS(server_status) == 0;
  const bool ok = WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0 && server_ok;
  // one report: the pond's truth, the server's view; wall-clock figures under timing only
  nlohmann::json sim_r = ReadJson(a.out_dir + "/sim_report.json");
  nlohmann::json srv_r = ReadJson(a.out_dir + "/server_report.json");
  nlohmann::json report = sim_r;
  report["survey"] = srv_r.value("survey", nlohmann::json::object());
  const double truth_time_s = RunEndTimeS(m, report, a.out_dir);
  ScoreMap(m, a.out_dir, truth_time_s, report["survey"]);
  AddFinalStates(report);
  if (m.outputs.render) {
    try {
      WriteMapPng(m, a.out_dir, truth_time_s);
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
  // resumes: from the log by --resume, or by a restarted server after a server_crash fault
  nlohmann::json res = report.value("resume", nlohmann::json::object());
  res["server"] = srv_r.value("resume", nlohmann::json(nullptr));
  res["server_crashes"] = server_crashes;
  res["server_restarts"] = server_restarts;
  report["resume"] = res;
  if (srv_r.contains("resume"))
    report["resumed_from_step"] = srv_r["resume"].value("resumed_from_step", 0);
  report["timing"]["mission_log"] = srv_r.value("log", nlohmann::json::object());
  if (srv_r.contains("record")) report["record"] = srv_r["record"];
  report["timing"]["run_wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream(a.out_dir + "/report.json") << report.dump(2) << '\n';
  WriteReportHtml(m, report, a.out_dir);
  if (!a.quiet || !ok)
    std::fprintf(stderr,
                 "swarm run: %s, results in %s/ (report.json, telemetry.csv, samples.csv)\n",
                 ok ? "done" : "FAILED", a.out_dir.c_str());
  if (!server_ok && std::filesystem::exists(missionlog::LogPath(a.out_dir))) resume_hint();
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
  auto resume = std::make_shared<bool>(false);
  auto notify_pid = std::make_shared<int>(0);
  cmd->add_flag("--resume", *resume,
                "Re-simulate the steps of OUT/mission.log with its commands, then go live");
  cmd->add_option("--notify-pid", *notify_pid,
                  "At a server_crash fault, send SIGUSR1 to this process (swarm run does)")
      ->group("");
  cmd->callback([a, free_run, resume, notify_pid]() {
    InstallStopHandlers();
    const auto m = LoadWithOverrides(*a);
    sim::SimOptions o;
    o.domain_id = a->domain;
    o.realtime_factor = RealtimeFactor(m);
    o.out_dir = a->out_dir;
    o.quiet = a->quiet;
    o.wait_for_server = !*free_run;
    o.security_dir = a->secure_dir;
    o.resume = *resume;
    o.notify_pid = *notify_pid;
    o.threads = a->threads.value_or(0);
    sim::RunSim(m, o, StopRequested());
  });
}

void AddServerCommand(CLI::App& app) {
  auto a = std::make_shared<MissionArgs>();
  auto* cmd = app.add_subcommand("server", "Run the mission server");
  AddMissionOptions(cmd, *a);
  auto resume = std::make_shared<bool>(false);
  cmd->add_flag("--resume", *resume,
                "Replay OUT/mission.log (the inputs and decisions of a killed server), then go "
                "live");
  auto log_sync_s = std::make_shared<double>(0.5);
  cmd->add_option("--log-sync", *log_sync_s,
                  "fdatasync OUT/mission.log at most every S wall seconds (0: every step; "
                  "negative: no log, no resume)")
      ->group("");
  cmd->callback([a, resume, log_sync_s]() {
    InstallStopHandlers();
    const auto m = LoadWithOverrides(*a);
    server::ServerOptions o;
    o.domain_id = a->domain;
    o.lockstep = RealtimeFactor(m) <= 0;
    if (!o.lockstep) o.realtime_factor = RealtimeFactor(m);
    o.out_dir = a->out_dir;
    o.quiet = a->quiet;
    o.serve = a->serve;
    o.url_file = a->url_file;
    o.foxglove = m.outputs.foxglove;  // --foxglove, else the mission file's
    o.foxglove_url_file = a->foxglove_url_file;
    o.security_dir = a->secure_dir;
    o.threads = a->threads.value_or(0);
    o.resume = *resume;
    o.log_header = LogHeader(*a, m);
    o.log_sync_every_s = *log_sync_s;
    if (!m.outputs.record.empty()) o.record_metadata[kMissionMetadataName] = MissionMetadata(*a, m);
    server::RunServer(m, o, StopRequested());
  });
}

void AddRunCommand(CLI::App& app, const char* self_path) {
  auto a = std::make_shared<MissionArgs>();
  std::string self = self_path;
  auto* cmd = app.add_subcommand("run", "Run a mission: the pond and the server as two processes");
  AddMissionOptions(cmd, *a);
  auto resume_dir = std::make_shared<std::string>();
  cmd->add_option("--resume", *resume_dir,
                  "Continue the mission of DIR (killed server, server_crash fault, Ctrl-C) from "
                  "DIR/mission.log; the mission and its overrides come from the log "
                  "(docs/resume.md)");
  cmd->callback([a, self, resume_dir, cmd]() {
    InstallStopHandlers();
    if (!resume_dir->empty()) {
      for (const char* name : {"mission", "--seed", "--agents", "--duration", "--realtime", "--out",
                               "--fault", "--no-render", "--screenshot-every", "--secure"}) {
        const CLI::Option* o = cmd->get_option_no_throw(name);
        if (o && o->count() > 0)
          throw std::invalid_argument(std::string("--resume DIR takes the mission from "
                                                  "DIR/mission.log: drop ") +
                                      name);
      }
      MissionArgs r = ArgsFromLog(*resume_dir);
      if (cmd->get_option("--domain")->count() > 0) r.domain = a->domain;
      r.quiet = a->quiet;
      r.serve = a->serve;
      r.url_file = a->url_file;
      r.foxglove = a->foxglove;
      r.foxglove_url_file = a->foxglove_url_file;
      r.threads = a->threads;  // the outputs do not depend on it: not in the log
      const int rc = RunBoth(self, r, true);
      if (rc != 0) throw CLI::RuntimeError(rc);
      return;
    }
    const int rc = RunBoth(self, *a, false);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swima::cli
