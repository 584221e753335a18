// CommandReplay over real mission logs (written by missionlog::LogWriter): a lockstep log must
// hold every step; a real-time one may skip steps (its server fell behind the pond), and over
// a skipped step the agents' radios hold the last command, not fresh (issue #17 item 10).
#include "sim/command_replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace swima::sim {
namespace {

class CommandReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/swima-command-replay.XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // the reader's minimum and the mode, as cli's LogHeader writes them
  static nlohmann::json Header(double realtime) {
    return {{"mission_file", "pond_survey.yaml"}, {"realtime", realtime}};
  }

  // steps 1, 3 and 4 of a two-agent run
  std::string WriteGappedLog(double realtime) {
    const std::string path = missionlog::LogPath(dir_);
    auto log = missionlog::LogWriter::Create(path, Header(realtime));
    log.EndStep(1, 0.1, false, {{0.5, 1}, {1.5, 1}});
    log.EndStep(3, 0.3, false, {{0.7, 1}, {1.7, 0}});
    log.EndStep(4, 0.4, true, {{0.8, 1}, {1.8, 1}});
    log.Close();
    return path;
  }

  std::string dir_;
};

TEST_F(CommandReplayTest, LockstepLogWithAGapIsRefused) {
  const std::string path = WriteGappedLog(0);
  try {
    CommandReplay replay(path, 2);
    FAIL() << "a lockstep log with a gap was accepted";
  } catch (const missionlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("step 3 follows step 1 (a lockstep log has no gaps)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CommandReplayTest, RealTimeLogMayHaveGaps) {
  const CommandReplay replay(WriteGappedLog(20), 2);
  EXPECT_EQ(replay.last_step(), 4u);
  EXPECT_DOUBLE_EQ(replay.last_time_s(), 0.4);
  for (uint64_t step : {1, 2, 3, 4}) EXPECT_TRUE(replay.Covers(step)) << step;
  EXPECT_FALSE(replay.Covers(5));
}

TEST_F(CommandReplayTest, SkippedStepHoldsTheLastCommandNotFresh) {
  const CommandReplay replay(WriteGappedLog(20), 2);
  const auto at1 = replay.Command(1, 1), at2 = replay.Command(2, 1), at3 = replay.Command(3, 1);
  EXPECT_TRUE(at1.fresh);
  EXPECT_EQ(at1.seq, 1u);
  EXPECT_DOUBLE_EQ(at1.heading_rad, 1.5);
  EXPECT_FALSE(at2.fresh);  // nothing arrived at step 2
  EXPECT_EQ(at2.seq, 1u);
  EXPECT_DOUBLE_EQ(at2.heading_rad, 1.5);
  EXPECT_TRUE(at2.enable);
  EXPECT_TRUE(at3.fresh);
  EXPECT_EQ(at3.seq, 3u);
  EXPECT_DOUBLE_EQ(at3.heading_rad, 1.7);
  EXPECT_FALSE(at3.enable);
  EXPECT_FALSE(replay.EndRun(2));
  EXPECT_FALSE(replay.EndRun(3));
  EXPECT_TRUE(replay.EndRun(4));
  EXPECT_THROW(replay.Command(5, 0), std::out_of_range);
}

TEST_F(CommandReplayTest, RealTimeLogStartingLateHasNothingBeforeItsFirstStep) {
  const std::string path = missionlog::LogPath(dir_);
  auto log = missionlog::LogWriter::Create(path, Header(4.0));
  log.EndStep(3, 0.3, false, {{0.7, 1}});
  log.Close();
  const CommandReplay replay(path, 1);
  EXPECT_FALSE(replay.Command(2, 0).fresh);
  EXPECT_FALSE(replay.Command(2, 0).enable);
  EXPECT_TRUE(replay.Command(3, 0).fresh);
}

}  // namespace
}  // namespace swima::sim
