#include "sweep_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sweep_domain.h"
#include "sweep_process.h"

namespace swima::cli {
namespace fs = std::filesystem;
namespace {

double UnixNowS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string ReadAll(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Running {
  const SweepRun* run = nullptr;
  DomainLock lock;
  double started_unix_s = 0;
};

// A fresh directory with the run's mission, and `swarm run` started on it.
pid_t Start(const SweepPaths& p, const SweepRun& run, const DomainLock& lock) {
  const std::string dir = p.RunDir(run);
  fs::remove_all(dir);  // what an unfinished earlier attempt left
  fs::create_directories(dir);
  std::ofstream(dir + "/mission.yaml") << run.mission_yaml;
  return SpawnLogged({p.self, "run", dir + "/mission.yaml", "--out", dir, "--domain",
                      std::to_string(lock.domain()), "--quiet"},
                     dir + "/stdout.log", dir + "/stderr.log", lock.fd());
}

void WriteStatus(const SweepPaths& p, const Running& r, int wait_status) {
  const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
  nlohmann::json j;
  j["run"] = r.run->id;
  j["state"] = ok ? "done" : "failed";
  j["exit_code"] = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  j["ended"] = DescribeStatus(wait_status);
  j["domain"] = r.lock.domain();
  j["started_unix_s"] = r.started_unix_s;
  j["ended_unix_s"] = UnixNowS();
  j["wall_s"] = j["ended_unix_s"].get<double>() - r.started_unix_s;
  if (const char* task = std::getenv("SLURM_ARRAY_TASK_ID")) j["slurm_task"] = task;
  const std::string dir = p.RunDir(*r.run);
  std::ofstream(dir + "/status.json.tmp") << j.dump(2) << '\n';
  fs::rename(dir + "/status.json.tmp", dir + "/status.json");
}

std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

struct Progress {
  std::size_t total = 0, skipped = 0, done = 0, failed = 0, running = 0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void Print(const std::string& name, bool final) const {
    const std::size_t finished_now = done + failed;
    const std::size_t left = total - skipped - finished_now;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string eta = "ETA --";
    if (finished_now > 0)
      eta = "ETA " +
            Duration(elapsed / static_cast<double>(finished_now) * static_cast<double>(left));
    std::fprintf(stderr, "\rswarm sweep %s: %zu/%zu done, %zu failed, %zu running, %s   %s",
                 name.c_str(), skipped + done, total, failed, running,
                 final ? ("in " + Duration(elapsed)).c_str() : eta.c_str(), final ? "\n" : "");
  }
};

void Stop(std::map<pid_t, Running>& running) {
  for (auto& [pid, r] : running) kill(pid, SIGTERM);
  for (auto& [pid, r] : running) waitpid(pid, nullptr, 0);
  running.clear();
}

}  // namespace

bool RunFinished(const SweepPaths& p, const SweepRun& run) {
  const std::string dir = p.RunDir(run);
  if (!fs::exists(dir + "/status.json") || ReadAll(dir + "/mission.yaml") != run.mission_yaml)
    return false;
  try {
    const auto j = nlohmann::json::parse(ReadAll(dir + "/status.json"));
    return j.value("state", "") == "done" && fs::exists(dir + "/report.json");
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

int RunLocal(const SweepPaths& p, const Sweep& sweep, const std::vector<SweepRun>& runs,
             std::size_t jobs, const std::atomic<bool>& stop) {
  std::vector<const SweepRun*> todo;
  Progress progress;
  progress.total = runs.size();
  for (const auto& r : runs) {
    if (RunFinished(p, r))
      ++progress.skipped;
    else
      todo.push_back(&r);
  }
  std::fprintf(stderr, "swarm sweep %s: %zu runs, %zu already done, %zu to run, %zu at once\n",
               sweep.name.c_str(), runs.size(), progress.skipped, todo.size(), jobs);
  std::map<pid_t, Running> running;
  std::vector<std::string> failures;
  std::size_t next = 0;
  auto last_print = std::chrono::steady_clock::now();
  while (next < todo.size() || !running.empty()) {
    if (stop.load()) {
      Stop(running);
      std::fprintf(stderr, "\nswarm sweep: stopped; run it again to continue\n");
      return 130;
    }
    while (next < todo.size() && running.size() < jobs) {
      auto lock = DomainLock::TakeFree();
      if (!lock) break;  // every domain is held: wait for one of ours to end
      const pid_t pid = Start(p, *todo[next], *lock);
      running.emplace(pid, Running{todo[next], std::move(*lock), UnixNowS()});
      ++next;
    }
    if (running.empty() && next < todo.size())
      throw std::runtime_error("no free DDS domain in 1-232 (every lock file is held)");
    int status = 0;
    const pid_t pid = running.empty() ? 0 : waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running& r = running.at(pid);
      WriteStatus(p, r, status);
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      (ok ? progress.done : progress.failed)++;
      if (!ok)
        failures.push_back("run " + r.run->id + " " + DescribeStatus(status) + ": " +
                           p.RunDir(*r.run) + "/stderr.log");
      running.erase(pid);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    progress.running = running.size();
    // at most once a second, and when something changed
    const auto now = std::chrono::steady_clock::now();
    if (pid > 0 || now - last_print > std::chrono::seconds(1)) {
      progress.Print(sweep.name, false);
      last_print = now;
    }
  }
  progress.Print(sweep.name, true);
  for (const auto& f : failures) std::fprintf(stderr, "swarm sweep: %s\n", f.c_str());
  return failures.empty() ? 0 : 1;
}

int RunIndex(const SweepPaths& p, const SweepRun& run, unsigned preferred_domain,
             const std::atomic<bool>& stop) {
  if (RunFinished(p, run)) {
    std::fprintf(stderr, "swarm sweep: run %s is already done\n", run.id.c_str());
    return 0;
  }
  auto lock = DomainLock::TakeFree(preferred_domain);
  if (!lock) throw std::runtime_error("no free DDS domain in 1-232 (every lock file is held)");
  Running r{&run, std::move(*lock), UnixNowS()};
  const pid_t pid = Start(p, run, r.lock);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (stop.load()) kill(pid, SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  WriteStatus(p, r, status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace swima::cli
