// SimHost (sim/sim_host.h) on a real DDS test domain with no server: the step publishes its
// clock and telemetry, counts them, and moves the agents the commands tell to swim.
#include "sim/sim_host.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "mission/load_mission.h"
#include "tests/dds/test_domain.h"

namespace swima::sim {
namespace {

using namespace std::chrono_literals;

constexpr auto kTimeout = 10s;  // a bound on discovery and delivery, not a timing assertion
constexpr size_t kAgents = 2;

mission::Mission TwoAgentPond() {
  mission::Mission m = mission::LoadMission(SWIMA_MISSIONS_DIR "/pond_survey.yaml");
  m.agents.count = kAgents;
  return m;
}

SimOptions FreeRun(uint32_t domain_id) {
  SimOptions o;
  o.domain_id = domain_id;
  o.wait_for_server = false;
  o.quiet = true;
  o.threads = 1;
  return o;
}

TEST(SimHost, RealTimeStepsPublishAndMoveCommandedAgents) {
  dds::testing::TestDomain domain;
  const mission::Mission m = TwoAgentPond();
  SimOptions o = FreeRun(domain.id());
  o.realtime_factor = 50;  // 3 s of pond in 60 ms
  const std::atomic<bool> stop{false};
  dds::Participant server(domain.id(), "server");
  dds::Writer<dds::HeadingCommand> commands(server);
  dds::Reader<dds::Clock> clock(server);
  SimHost host(m, o, stop);
  ASSERT_TRUE(commands.WaitForSubscriptions(1, kTimeout));
  ASSERT_TRUE(clock.WaitForPublications(1, kTimeout));
  constexpr uint64_t kSteps = 30;
  for (uint32_t k = 1; k <= kSteps; ++k) {
    for (uint32_t i = 0; i < kAgents; ++i) {
      dds::HeadingCommand c{};
      c.agent_id = i;
      c.seq = k;
      c.heading_rad = 0.5 * i;
      c.enable = true;
      commands.Write(c);
    }
    ASSERT_TRUE(host.Step());
  }
  const SimState& s = host.state();
  EXPECT_EQ(s.step, kSteps);
  EXPECT_DOUBLE_EQ(s.t, static_cast<double>(kSteps) * kControlStepS);
  EXPECT_EQ(s.counters.telemetry_sent, kSteps * kAgents);  // one per agent and step
  EXPECT_GT(s.counters.tracker_sent, 0u);
  EXPECT_EQ(s.end_reason, "time_limit");
  for (const AgentSlot& a : s.agents) {
    EXPECT_GT(a.state.fw.counters.commands_accepted, 0u);
    EXPECT_GT(a.distance_m, 0.005);  // ~2.4 s of swimming after the 0.56 s boot
  }
  // the clock of the last step left on DDS, with its counts
  bool last_seen = false;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (!last_seen && std::chrono::steady_clock::now() < deadline) {
    clock.WaitForData(100ms);
    for (const auto& c : clock.Take()) {
      if (!c.valid() || c.data().step != kSteps) continue;
      last_seen = true;
      EXPECT_EQ(c.data().telemetry_published, kAgents);
      EXPECT_DOUBLE_EQ(c.data().time_s, s.t);
    }
  }
  EXPECT_TRUE(last_seen);
}

// A directory of this test's own (mkdtemp), for a run's outputs; the test removes it.
std::string MakeTempDir() {
  char tmpl[] = "/tmp/swima-sim-host-test-XXXXXX";
  if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

SimOptions FreeRunInto(uint32_t domain_id, const std::string& dir, double duration_s) {
  SimOptions o = FreeRun(domain_id);
  o.duration_s = duration_s;
  o.out_dir = dir;
  return o;
}

TEST(SimHost, FreeRunToTheEndWritesTheReport) {
  dds::testing::TestDomain domain;
  const std::string dir = MakeTempDir();
  SimOptions o = FreeRunInto(domain.id(), dir, 1.0);
  const std::atomic<bool> stop{false};
  const SimSummary summary = RunSim(TwoAgentPond(), o, stop);
  EXPECT_EQ(summary.end_reason, "time_limit");
  EXPECT_DOUBLE_EQ(summary.sim_time_s, 1.0);
  std::ifstream f(dir + "/sim_report.json");
  ASSERT_TRUE(f.good());
  const nlohmann::json r = nlohmann::json::parse(f);
  EXPECT_EQ(r["mode"], "lockstep");
  EXPECT_EQ(r["dds"]["telemetry_sent"], 10 * kAgents);
  EXPECT_EQ(r["agents"].size(), kAgents);
  EXPECT_EQ(r["faults_applied"], 0);
  EXPECT_FALSE(r["resume"]["resumed"].get<bool>());
  std::ifstream csv(dir + "/telemetry.csv");
  size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 10 * kAgents);  // the header, a row per agent and step
  std::filesystem::remove_all(dir);    // made by this test (mkdtemp)
}

// outputs.telemetry_every_s thins telemetry.csv to the steps on or just past each multiple
// (0 included: the first step), not the telemetry published (the server still gets each step's)
TEST(SimHost, TelemetryEverySThinsTheCsvRows) {
  dds::testing::TestDomain domain;
  const std::string dir = MakeTempDir();
  SimOptions o = FreeRunInto(domain.id(), dir, 2.0);
  mission::Mission m = TwoAgentPond();
  m.outputs.telemetry_every_s = 0.5;
  const std::atomic<bool> stop{false};
  RunSim(m, o, stop);
  std::ifstream f(dir + "/sim_report.json");
  ASSERT_TRUE(f.good());
  EXPECT_EQ(nlohmann::json::parse(f)["dds"]["telemetry_sent"], 20 * kAgents);
  std::ifstream csv(dir + "/telemetry.csv");
  std::vector<std::string> times;
  std::string line;
  std::getline(csv, line);  // the header
  while (std::getline(csv, line)) {
    const size_t a = line.find(',') + 1, b = line.find(',', a) + 1;
    times.push_back(line.substr(b, line.find(',', b) - b));  // time_s, the third column
  }
  const std::vector<std::string> want = {"0.1", "0.1", "0.5", "0.5", "1",
                                         "1",   "1.5", "1.5", "2",   "2"};
  EXPECT_EQ(times, want);
  std::filesystem::remove_all(dir);  // made by this test (mkdtemp)
}

}  // namespace
}  // namespace swima::sim
