// The checkpoint file and the log's compaction (missionlog/log_compaction.cpp): what a
// compacted log keeps (every step's commands, one step in ten's poses), that writing goes on
// after it, and that a damaged checkpoint is refused with the file named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "missionlog/mission_log.h"

namespace swima::missionlog {
namespace {

struct TempDir {
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "swima_compact_XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }  // made by mkdtemp here
  std::string path;
};

// steps first..first+count-1 of two agents: a pose of each, telemetry and a sample of agent 0
void WriteSteps(LogWriter& w, uint64_t first, uint64_t count) {
  for (uint64_t s = first; s < first + count; ++s) {
    for (uint32_t a = 0; a < 2; ++a) {
      dds::TrackerPose p{};
      p.agent_id = a;
      p.seq = static_cast<uint32_t>(s);  // the tracker's seq is the step
      p.x_m = 0.01 * static_cast<double>(s);
      w.AddPose(p);
    }
    dds::AgentTelemetry t{};
    t.seq = static_cast<uint32_t>(s);
    w.AddTelemetry(t);
    dds::PollutionSample ps{};
    ps.seq = static_cast<uint32_t>(s);
    w.AddSample(ps);
    w.EndStep(s, 0.1 * static_cast<double>(s), false,
              {{0.001 * static_cast<double>(s), 1}, {-1.0, 0}});
  }
}

TEST(LogCompaction, KeepsEveryStepsCommandsAndOneStepInTensPoses) {
  TempDir dir;
  const std::string path = LogPath(dir.path);
  LogWriter w = LogWriter::Create(path, {{"mission_file", "/x/pond.yaml"}, {"seed", 7}});
  WriteSteps(w, 1, 25);
  const auto before = std::filesystem::file_size(path);
  w.Compact(25);
  EXPECT_LT(std::filesystem::file_size(path), before);
  EXPECT_EQ(w.bytes(), std::filesystem::file_size(path));
  WriteSteps(w, 26, 5);  // appending goes on after the compaction
  w.Close();

  const MissionLog log = ReadMissionLog(path);
  EXPECT_EQ(CompactedThroughStep(log), 25u);
  EXPECT_EQ(log.header["seed"], 7);
  EXPECT_EQ(log.dropped_bytes, 0u);
  ASSERT_EQ(log.steps.size(), 30u);
  for (const LoggedStep& s : log.steps) {
    ASSERT_EQ(s.commands.size(), 2u);
    EXPECT_DOUBLE_EQ(s.commands[0].heading_rad, 0.001 * static_cast<double>(s.step));
    EXPECT_EQ(s.commands[1].enable, 0);
    const bool compacted = s.step <= 25;
    const size_t poses = !compacted || s.step % kCompactedPoseEverySteps == 0 ? 2 : 0;
    EXPECT_EQ(s.poses.size(), poses) << "step " << s.step;
    EXPECT_EQ(s.telemetry.size(), compacted ? 0u : 1u) << "step " << s.step;
    EXPECT_EQ(s.samples.size(), compacted ? 0u : 1u) << "step " << s.step;
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(LogCompaction, CompactingTwiceKeepsTheFirstCompactedSteps) {
  TempDir dir;
  const std::string path = LogPath(dir.path);
  LogWriter w = LogWriter::Create(path, {{"mission_file", "/x/pond.yaml"}});
  WriteSteps(w, 1, 20);
  w.Compact(20);
  WriteSteps(w, 21, 20);
  w.Compact(40);
  w.Close();
  const MissionLog log = ReadMissionLog(path);
  EXPECT_EQ(CompactedThroughStep(log), 40u);
  ASSERT_EQ(log.steps.size(), 40u);
  EXPECT_EQ(log.steps[9].poses.size(), 2u);   // step 10
  EXPECT_EQ(log.steps[29].poses.size(), 2u);  // step 30
  EXPECT_TRUE(log.steps[30].poses.empty());   // step 31
}

TEST(Checkpoint, RoundTripsAndIsReplacedWhole) {
  TempDir dir;
  const std::string path = CheckpointPath(dir.path);
  WriteCheckpoint(path, {12, 1.2, {1, 2, 3}});
  WriteCheckpoint(path, {40, 4.0, {9, 8, 7, 6}});
  const Checkpoint c = ReadCheckpoint(path);
  EXPECT_EQ(c.step, 40u);
  EXPECT_DOUBLE_EQ(c.time_s, 4.0);
  EXPECT_EQ(c.state, (std::vector<uint8_t>{9, 8, 7, 6}));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Checkpoint, ADamagedOrMissingOneIsRefusedWithTheFileNamed) {
  TempDir dir;
  const std::string path = CheckpointPath(dir.path);
  EXPECT_THROW(
      {
        try {
          ReadCheckpoint(path);
        } catch (const LogError& e) {
          EXPECT_NE(std::string(e.what()).find(path + ": no checkpoint"), std::string::npos);
          throw;
        }
      },
      LogError);
  WriteCheckpoint(path, {5, 0.5, std::vector<uint8_t>(100, 42)});
  {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(60);
    f.put(0);  // one byte of the state
  }
  try {
    ReadCheckpoint(path);
    ADD_FAILURE() << "a damaged checkpoint was read";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": corrupt checkpoint"), std::string::npos);
  }
}

}  // namespace
}  // namespace swima::missionlog
