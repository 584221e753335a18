#include "mission_server/sample_locator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace swima::server {
namespace {

using Pose = SampleLocator::Pose;

// The window and the waiting list change nothing: each sample gets the position the whole
// track gives (what the server computed at the end of the run before it kept a window).
TEST(SampleLocator, LocatesExactlyAsTheWholeTrackDoesWithDelaysAndDropouts) {
  const double lag_s = 0.5, keep_s = 20.0;
  constexpr uint32_t kAgents = 3;
  SampleLocator locator(kAgents, lag_s, keep_s);
  std::vector<std::deque<Pose>> tracks(kAgents);  // whole tracks, the reference
  std::map<std::pair<uint32_t, uint32_t>, double> sample_time;
  std::map<std::pair<uint32_t, uint32_t>, std::pair<double, double>> got;
  std::vector<SampleLocator::Located> out;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // samples of the last few seconds that are held back and delivered late (a dds_delay fault)
  std::vector<std::pair<uint32_t, std::pair<uint32_t, double>>> delayed;
  uint32_t seq[kAgents] = {0, 0, 0};
  for (int step = 1; step <= 6000; ++step) {  // 10 ms steps, 60 s
    const double t = step * 0.01;
    for (uint32_t a = 0; a < kAgents; ++a) {
      const bool dropout = a == 1 && t > 20 && t < 26;  // the tracker loses agent 1 for 6 s
      if (step % 10 == 0 && !dropout) {
        const Pose p{t - 0.1, std::sin(t + a) + 0.01 * u(rng), std::cos(1.3 * t) + a};
        tracks[a].push_back(p);
        locator.AddPose(a, p.stamp_s, p.x_m, p.y_m, out);
      }
      if (step % 20 == 0) {
        const uint32_t s = ++seq[a];
        sample_time[{a, s}] = t;
        if (a == 2 && t > 30 && t < 35) {
          delayed.push_back({a, {s, t}});
        } else {
          locator.AddSample(a, s, t, out);
        }
      }
    }
    if (std::abs(t - 40.0) < 1e-9) {  // the delayed samples arrive 5-10 s late
      for (const auto& [a, st] : delayed) locator.AddSample(a, st.first, st.second, out);
    }
    for (const auto& l : out) {
      EXPECT_TRUE(
          got.emplace(std::make_pair(l.agent_id, l.seq), std::make_pair(l.x_m, l.y_m)).second)
          << "located twice";
    }
    out.clear();
  }
  size_t reference_located = 0;
  for (const auto& [key, time_s] : sample_time) {
    double x = 0, y = 0;
    const bool ok = SampleLocator::PoseAt(tracks[key.first], time_s - lag_s, x, y);
    const auto it = got.find(key);
    if (!ok) {
      EXPECT_EQ(it, got.end()) << "agent " << key.first << " seq " << key.second;
      continue;
    }
    ++reference_located;
    ASSERT_NE(it, got.end()) << "agent " << key.first << " seq " << key.second;
    EXPECT_EQ(it->second.first, x);  // bit for bit: the same two poses, the same formula
    EXPECT_EQ(it->second.second, y);
  }
  EXPECT_EQ(got.size(), reference_located);
  EXPECT_GT(reference_located, 850u);  // of 900: not the first (before any pose) nor the last
  // the last samples wait for a pose after their time; none lost track of otherwise
  EXPECT_EQ(locator.waiting() + locator.unlocatable() + got.size(), sample_time.size());
}

TEST(SampleLocator, SamplesOlderThanTheWindowAreCountedNotLocated) {
  SampleLocator locator(1, 0.5, 10.0);
  std::vector<SampleLocator::Located> out;
  for (int i = 0; i <= 300; ++i) locator.AddPose(0, 0.1 * i, i, 0, out);  // 0 .. 30 s
  locator.AddSample(0, 1, 5.0, out);  // measured at 4.5 s: 25.5 s behind, outside 10 s
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(locator.unlocatable(), 1u);
  locator.AddSample(0, 2, 25.0, out);  // 24.5 s: inside
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x_m, 245.0, 1e-9);
  locator.AddPose(0, 29.0, 1e9, 0, out);  // not newer than the newest: ignored
  locator.AddSample(0, 3, 40.0, out);     // after the newest pose: waits
  EXPECT_EQ(locator.waiting(), 1u);
  locator.AddPose(0, 40.0, 400, 0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[1].x_m, 300 + (39.5 - 30.0) / 10.0 * 100, 1e-9);
  EXPECT_EQ(locator.waiting(), 0u);
}

TEST(SampleLocator, AtThePrunedWindowsFirstPoseNothingIsLocatedAndEqualStampsAreIgnored) {
  SampleLocator locator(1, 0.0, 10.0);
  std::vector<SampleLocator::Located> out;
  for (int i = 0; i <= 300; ++i) locator.AddPose(0, 0.1 * i, i, 0, out);  // 0 .. 30 s
  // the window's first pose is the last at or before 30 - 10 = 20 s; the whole track would
  // interpolate there between 19.9 and 20 s: not located rather than located differently
  locator.AddSample(0, 1, 0.1 * 200, out);
  EXPECT_TRUE(out.empty());
  locator.AddSample(0, 2, 20.05, out);  // just after it: located between 20.0 and 20.1 s
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x_m, 200.5, 1e-9);
  out.clear();
  locator.AddPose(0, 30.0, -1e9, 0, out);  // the same stamp again: ignored
  locator.AddSample(0, 3, 30.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x_m, 300.0, 1e-9);
}

TEST(SampleLocator, HugeFiniteCoordinatesAreNotAPlace) {
  SampleLocator locator(1, 0.0, 10.0);
  std::vector<SampleLocator::Located> out;
  locator.AddPose(0, 1.0, -1e308, 0, out);
  locator.AddPose(0, 2.0, 1e308, 0, out);  // b - a overflows: inf, then NaN in the sum
  locator.AddSample(0, 1, 1.5, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(locator.unlocatable(), 1u);
}

}  // namespace
}  // namespace swima::server
