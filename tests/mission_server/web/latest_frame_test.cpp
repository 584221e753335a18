#include "latest_frame.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace swima::web::detail {
namespace {

using Clock = std::chrono::steady_clock;

TEST(LatestFrame, KeepsOnlyTheNewest) {
  LatestFrame frames;
  EXPECT_EQ(frames.Latest(), nullptr);
  for (int i = 1; i <= 100; ++i) {
    frames.Publish(std::vector<std::uint8_t>(1000, static_cast<std::uint8_t>(i)), i * 0.1);
    EXPECT_EQ(frames.BuffersAlive(), 1);
  }
  const auto latest = frames.Latest();
  ASSERT_NE(latest, nullptr);
  EXPECT_EQ(latest->sequence, 100u);
  EXPECT_EQ(latest->jpeg.front(), 100);
  EXPECT_DOUBLE_EQ(latest->sim_time_s, 10.0);
  EXPECT_EQ(frames.Published(), 100u);
}

TEST(LatestFrame, AHeldFrameIsOneMoreBuffer) {
  LatestFrame frames;
  frames.Publish({1}, 0.0);
  const auto held = frames.Latest();  // a viewer still sending it
  for (int i = 0; i < 50; ++i) frames.Publish({2}, 0.0);
  EXPECT_EQ(frames.BuffersAlive(), 2);
  EXPECT_EQ(held->jpeg.front(), 1);
}

TEST(LatestFrame, WaitNewerReturnsOnlyNewerFrames) {
  LatestFrame frames;
  const auto now = Clock::now();
  EXPECT_EQ(frames.WaitNewer(0, now, now), nullptr);  // nothing yet
  frames.Publish({7}, 1.0);
  const auto first = frames.WaitNewer(0, now, now);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->sequence, 1u);
  EXPECT_EQ(frames.WaitNewer(1, now, now), nullptr);  // already seen
}

TEST(LatestFrame, WaitNewerWakesOnPublish) {
  LatestFrame frames;
  std::thread publisher([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    frames.Publish({9}, 2.0);
  });
  const auto frame = frames.WaitNewer(0, Clock::now(), Clock::now() + std::chrono::seconds(30));
  publisher.join();
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->jpeg.front(), 9);
}

TEST(LatestFrame, ShutdownWakesWaiters) {
  LatestFrame frames;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    frames.Shutdown();
  });
  EXPECT_EQ(frames.WaitNewer(0, Clock::now(), Clock::now() + std::chrono::seconds(30)), nullptr);
  stopper.join();
  EXPECT_TRUE(frames.ShuttingDown());
}

}  // namespace
}  // namespace swima::web::detail
