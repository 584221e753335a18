#include "missionlog/mission_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swima::missionlog {
namespace {

std::string TempLog(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swima_log_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

nlohmann::json Header() {
  return {{"mission_file", "/x/pond.yaml"}, {"seed", 7}};
}

// three steps, two agents: a pose, a telemetry sample and a sample each
void WriteSteps(LogWriter& w, uint64_t first, uint64_t count) {
  for (uint64_t s = first; s < first + count; ++s) {
    dds::TrackerPose p{};
    p.agent_id = 1;
    p.seq = static_cast<uint32_t>(s);
    p.x_m = 0.5 * static_cast<double>(s);
    w.AddPose(p);
    dds::AgentTelemetry t{};
    t.agent_id = 0;
    t.seq = static_cast<uint32_t>(s);
    t.soc = 0.9;
    w.AddTelemetry(t);
    dds::PollutionSample ps{};
    ps.agent_id = 1;
    ps.seq = static_cast<uint32_t>(s);
    ps.reading = 1.25;
    w.AddSample(ps);
    w.EndStep(s, 0.1 * static_cast<double>(s), s == 3, {{0.5, 1}, {-1.0, 0}});
  }
}

std::vector<char> Bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void Put(const std::string& path, const std::vector<char>& b, size_t n) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(b.data(), static_cast<long>(n));
}

TEST(MissionLog, RoundTripsHeaderInputsAndCommands) {
  const std::string path = TempLog("round.log");
  {
    LogWriter w = LogWriter::Create(path, Header());
    WriteSteps(w, 1, 3);
  }
  const MissionLog log = ReadMissionLog(path);
  EXPECT_EQ(log.header.at("seed"), 7);
  EXPECT_EQ(log.header.at("version"), kFormatVersion);
  ASSERT_EQ(log.steps.size(), 3u);
  EXPECT_EQ(log.dropped_bytes, 0u);
  const LoggedStep& s2 = log.steps[1];
  EXPECT_EQ(s2.step, 2u);
  EXPECT_DOUBLE_EQ(s2.time_s, 0.2);
  EXPECT_FALSE(s2.end_run);
  EXPECT_TRUE(log.steps[2].end_run);
  ASSERT_EQ(s2.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(s2.poses[0].x_m, 1.0);
  ASSERT_EQ(s2.telemetry.size(), 1u);
  EXPECT_DOUBLE_EQ(s2.telemetry[0].soc, 0.9);
  ASSERT_EQ(s2.samples.size(), 1u);
  EXPECT_EQ(s2.samples[0].seq, 2u);
  ASSERT_EQ(s2.commands.size(), 2u);
  EXPECT_DOUBLE_EQ(s2.commands[1].heading_rad, -1.0);
  EXPECT_EQ(s2.commands[0].enable, 1);
}

TEST(MissionLog, EveryTornTailIsDroppedNeverMisread) {
  const std::string path = TempLog("torn.log");
  {
    LogWriter w = LogWriter::Create(path, Header());
    WriteSteps(w, 1, 2);
  }
  const std::vector<char> full = Bytes(path);
  const uint64_t two = ReadMissionLog(path).valid_bytes;
  ASSERT_EQ(two, full.size());
  {
    LogWriter w = LogWriter::Create(path, Header());
    WriteSteps(w, 1, 1);
  }
  const uint64_t one = ReadMissionLog(path).valid_bytes;
  // cut the two-step log at every length inside its second step: one step, the rest dropped
  for (size_t n = one; n < full.size(); ++n) {
    Put(path, full, n);
    const MissionLog log = ReadMissionLog(path);
    ASSERT_EQ(log.steps.size(), 1u) << "cut at " << n;
    EXPECT_EQ(log.valid_bytes, one);
    EXPECT_EQ(log.dropped_bytes, n - one);
  }
  // a flipped bit in the second step's command record: its CRC drops it
  std::vector<char> bad = full;
  bad[full.size() - 6] ^= 0x10;
  Put(path, bad, bad.size());
  EXPECT_EQ(ReadMissionLog(path).steps.size(), 1u);
}

TEST(MissionLog, AppendCutsTheTornTailAndContinues) {
  const std::string path = TempLog("append.log");
  {
    LogWriter w = LogWriter::Create(path, Header());
    WriteSteps(w, 1, 2);
    w.AddPose(dds::TrackerPose{});  // inputs of a step that never ended
  }
  std::ofstream(path, std::ios::binary | std::ios::app) << "torn";
  const MissionLog before = ReadMissionLog(path);
  ASSERT_EQ(before.steps.size(), 2u);
  EXPECT_GT(before.dropped_bytes, 4u);
  {
    LogWriter w = LogWriter::Append(path, before.valid_bytes);
    WriteSteps(w, 3, 2);
  }
  const MissionLog after = ReadMissionLog(path);
  ASSERT_EQ(after.steps.size(), 4u);
  EXPECT_EQ(after.steps[3].step, 4u);
  EXPECT_EQ(after.dropped_bytes, 0u);
}

TEST(MissionLog, BadFilesThrowNamingFileAndProblem) {
  const std::string path = TempLog("bad.log");
  auto expect_error = [&](const std::string& want) {
    try {
      ReadMissionLog(path);
      ADD_FAILURE() << "no error, wanted: " << want;
    } catch (const LogError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  std::filesystem::remove(path);
  expect_error("no mission log");
  std::ofstream(path) << "SWIMALOX and more bytes";
  expect_error("bad magic");
  { LogWriter w = LogWriter::Create(path, Header()); }
  std::vector<char> b = Bytes(path);
  b[8] = 2;  // version 2
  Put(path, b, b.size());
  expect_error("format version 2");
  b[8] = 1;
  Put(path, b, 20);  // the header record cut short
  expect_error("corrupt header");
}

}  // namespace
}  // namespace swima::missionlog
