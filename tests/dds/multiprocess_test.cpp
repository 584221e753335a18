// Separate processes on one domain discover each other with the project configuration.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/dds/test_domain.h"

extern char** environ;

namespace {

using swima::dds::testing::TestDomain;

std::filesystem::path ProbePath() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "dds_probe";
}

// Starts `count` probes expecting each other; returns their exit codes (-1: killed).
std::vector<int> RunProbes(uint32_t domain, uint32_t count, double timeout_s) {
  const std::string probe = ProbePath().string();
  std::vector<pid_t> pids;
  for (uint32_t id = 0; id < count; ++id) {
    std::vector<std::string> args = {probe,
                                     "--domain",
                                     std::to_string(domain),
                                     "--id",
                                     std::to_string(id),
                                     "--expect",
                                     std::to_string(count),
                                     "--timeout",
                                     std::to_string(timeout_s)};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, probe.c_str(), nullptr, nullptr, argv.data(), environ) == 0) {
      pids.push_back(pid);
    } else {
      ADD_FAILURE() << "cannot start " << probe;
    }
  }
  // Every probe ends by itself within timeout_s; kill stragglers after a margin.
  std::vector<int> codes(pids.size(), -1);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s + 10.0);
  std::size_t done = 0;
  while (done < pids.size()) {
    for (std::size_t i = 0; i < pids.size(); ++i) {
      if (pids[i] == 0) continue;
      int status = 0;
      if (waitpid(pids[i], &status, WNOHANG) == pids[i]) {
        codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        pids[i] = 0;
        ++done;
      }
    }
    if (std::chrono::steady_clock::now() > deadline) {
      for (pid_t pid : pids) {
        if (pid != 0) {
          kill(pid, SIGKILL);
          waitpid(pid, nullptr, 0);
        }
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return codes;
}

TEST(DdsMultiProcess, TwoProcessesDiscoverEachOther) {
  TestDomain domain;
  const auto codes = RunProbes(domain.id(), 2, 20.0);
  ASSERT_EQ(codes.size(), 2u);
  EXPECT_EQ(codes[0], 0);
  EXPECT_EQ(codes[1], 0);
}

// Cyclone's default MaxAutoParticipantIndex (9) refuses the 11th process on a domain when
// discovery is unicast (no multicast on lo); the project configuration allows 120.
TEST(DdsMultiProcess, TwelveProcessesJoinOneDomain) {
  TestDomain domain;
  const auto codes = RunProbes(domain.id(), 12, 30.0);
  ASSERT_EQ(codes.size(), 12u);
  for (std::size_t i = 0; i < codes.size(); ++i) EXPECT_EQ(codes[i], 0) << "probe " << i;
}

}  // namespace
