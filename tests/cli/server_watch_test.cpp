#include "cli/server_watch.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>

namespace swima::cli {
namespace {

TEST(ServerWatch, ABusyServerIsNotStoppedAnIdleOneIs) {
  ServerWatch w(60.0, 3600.0);
  w.PondEnded(1000.0, 5.0);
  // mapping: a full core for 10 minutes
  double cpu = 5.0;
  for (double t = 1000.0; t <= 1600.0; t += 1.0, cpu += 1.0)
    EXPECT_FALSE(w.ShouldStop(t, cpu)) << t;
  // then it waits on something, using 1 % of a core: stopped 60 s (+ one window) later
  double stopped_at = -1;
  for (double t = 1601.0; t <= 1700.0 && stopped_at < 0; t += 1.0, cpu += 0.01) {
    if (w.ShouldStop(t, cpu)) stopped_at = t;
  }
  EXPECT_GT(stopped_at, 1660.0);
  EXPECT_LE(stopped_at, 1666.0);
}

TEST(ServerWatch, TheCapStopsEvenABusyServer) {
  ServerWatch w(60.0, 100.0);
  w.PondEnded(0.0, 0.0);
  EXPECT_FALSE(w.ShouldStop(99.0, 99.0));
  EXPECT_TRUE(w.ShouldStop(101.0, 101.0));
}

TEST(ServerWatch, UnreadableCpuCountsAsIdle) {
  ServerWatch w(60.0, 3600.0);
  w.PondEnded(0.0, -1.0);
  EXPECT_FALSE(w.ShouldStop(30.0, -1.0));
  EXPECT_TRUE(w.ShouldStop(61.0, -1.0));
}

TEST(ServerWatch, ReadsThisProcessCpuTime) {
  const double before = ProcessCpuS(getpid());
  ASSERT_GE(before, 0.0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  volatile double x = 0;
  while (std::chrono::steady_clock::now() < until) x = x + 1.0;
  EXPECT_GT(ProcessCpuS(getpid()), before + 0.05);
  EXPECT_LT(ProcessCpuS(999999999), 0.0);  // no such process
}

}  // namespace
}  // namespace swima::cli
