// Tests of the Section III experiments: each runs and gives finite metrics of the right sign,
// a seed fixes the series, bad names are refused. The paper bands are checked elsewhere
// (tests/paper), over several seeds.
#include "experiments/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swima::experiments {
namespace {

ExperimentResult RunNamed(const std::string& name, uint64_t seed) {
  ExperimentOptions opt;
  opt.name = name;
  opt.seed = seed;
  return RunExperiment(opt);
}

bool SameRow(const SeriesRow& a, const SeriesRow& b) {
  return a.t_s == b.t_s && a.x_m == b.x_m && a.y_m == b.y_m && a.psi_rad == b.psi_rad &&
         a.psi_hat_rad == b.psi_hat_rad && a.psi_d_rad == b.psi_d_rad && a.u1 == b.u1 &&
         a.u2 == b.u2 && a.battery_v == b.battery_v && a.soc == b.soc && a.state == b.state;
}

void ExpectFiniteSeries(const ExperimentResult& r) {
  ASSERT_FALSE(r.series.empty());
  for (const SeriesRow& row : r.series) {
    ASSERT_TRUE(std::isfinite(row.t_s) && std::isfinite(row.x_m) && std::isfinite(row.y_m) &&
                std::isfinite(row.psi_rad) && std::isfinite(row.psi_hat_rad) &&
                std::isfinite(row.u1) && std::isfinite(row.u2) && std::isfinite(row.battery_v) &&
                std::isfinite(row.soc))
        << "t " << row.t_s;
  }
  // time increases, at the sample period
  for (size_t i = 1; i < r.series.size(); ++i) ASSERT_GT(r.series[i].t_s, r.series[i - 1].t_s);
}

TEST(Experiments, Names) {
  const auto& names = ExperimentNames();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "open-loop-battery");
  EXPECT_EQ(names[1], "heading-hold");
  EXPECT_EQ(names[2], "turn-left");
  EXPECT_EQ(names[3], "turn-right");
}

TEST(Experiments, UnknownNameThrows) {
  ExperimentOptions opt;
  opt.name = "loop-the-loop";
  try {
    RunExperiment(opt);
    FAIL() << "unknown experiment accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop-the-loop"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("heading-hold"), std::string::npos) << e.what();
  }
}

TEST(Experiments, BadOptionsThrow) {
  ExperimentOptions opt;
  opt.name = "heading-hold";
  opt.capacity_mah = -3.0;
  EXPECT_THROW(RunExperiment(opt), std::invalid_argument);
  opt.capacity_mah = std::nan("");
  EXPECT_THROW(RunExperiment(opt), std::invalid_argument);
}

TEST(Experiments, HeadingHoldGivesFiniteMetrics) {
  const ExperimentResult r = RunNamed("heading-hold", 1);
  EXPECT_EQ(r.name, "heading-hold");
  EXPECT_EQ(r.seed, 1u);
  const double rms = r.sim.at("rms_heading_error_deg").get<double>();
  const double speed = r.sim.at("avg_speed_mm_s").get<double>();
  EXPECT_TRUE(std::isfinite(rms));
  EXPECT_GT(rms, 0.0);
  EXPECT_LT(rms, 90.0);  // it holds a heading, whatever the exact band
  EXPECT_TRUE(std::isfinite(speed));
  EXPECT_GT(speed, 0.0);
  EXPECT_DOUBLE_EQ(r.paper.at("rms_heading_error_deg").get<double>(), 6.5);
  ExpectFiniteSeries(r);
  // the series covers the boot (held, booting) and ~40 s of swimming
  EXPECT_EQ(r.series.front().state, AgentHealth::kBooting);
  EXPECT_EQ(r.series.back().state, AgentHealth::kRunning);
  EXPECT_GT(r.series.back().t_s, 40.0);
  EXPECT_DOUBLE_EQ(r.series.back().psi_d_rad, 0.0);
}

TEST(Experiments, TurnsHaveTheRightSign) {
  const ExperimentResult left = RunNamed("turn-left", 1);
  const ExperimentResult right = RunNamed("turn-right", 1);
  const double rate_l = left.sim.at("turn_rate_deg_s").get<double>();
  const double rate_r = right.sim.at("turn_rate_deg_s").get<double>();
  EXPECT_TRUE(std::isfinite(rate_l));
  EXPECT_TRUE(std::isfinite(rate_r));
  EXPECT_GT(rate_l, 0.0);
  EXPECT_LT(rate_r, 0.0);
  const double final_l = left.sim.at("final_heading_deg").get<double>();
  const double final_r = right.sim.at("final_heading_deg").get<double>();
  EXPECT_GT(final_l, 45.0);
  EXPECT_LT(final_r, -45.0);
  // the 10 % point comes before the 90 % point, both after the step
  for (const auto* r : {&left, &right}) {
    const double t10 = r->sim.at("t10_after_step_s").get<double>();
    const double t90 = r->sim.at("t90_after_step_s").get<double>();
    EXPECT_GE(t10, 0.0) << r->name;
    EXPECT_GT(t90, t10) << r->name;
    ExpectFiniteSeries(*r);
  }
  EXPECT_NEAR(left.series.back().psi_d_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(right.series.back().psi_d_rad, -std::numbers::pi / 2, 1e-12);
}

TEST(Experiments, SameSeedIdenticalSeries) {
  const ExperimentResult a = RunNamed("heading-hold", 3);
  const ExperimentResult b = RunNamed("heading-hold", 3);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (size_t i = 0; i < a.series.size(); ++i)
    ASSERT_TRUE(SameRow(a.series[i], b.series[i])) << "row " << i << " t " << a.series[i].t_s;
  EXPECT_EQ(a.sim.dump(), b.sim.dump());
  // a different seed, a different run
  const ExperimentResult c = RunNamed("heading-hold", 4);
  size_t differ = 0;
  const size_t n = std::min(a.series.size(), c.series.size());
  for (size_t i = 0; i < n; ++i) differ += !SameRow(a.series[i], c.series[i]);
  EXPECT_GT(differ, n / 2);
  EXPECT_NE(a.sim.at("rms_heading_error_deg").get<double>(),
            c.sim.at("rms_heading_error_deg").get<double>());
}

TEST(Experiments, WriteSeriesCsv) {
  ExperimentResult r;
  r.name = "x";
  r.series.push_back({0.05, 1.0, 2.0, 0.1, 0.2, 0.0, 0.14, 0.07, 4.1, 0.99, AgentHealth::kRunning});
  const std::string path = ::testing::TempDir() + "swima_series_test.csv";
  WriteSeriesCsv(r, path);
  std::ifstream f(path);
  std::string header, line;
  std::getline(f, header);
  std::getline(f, line);
  EXPECT_EQ(header, "t_s,x_m,y_m,psi_rad,psi_hat_rad,psi_d_rad,u1,u2,battery_v,soc,firmware_state");
  EXPECT_EQ(line, "0.05,1,2,0.1,0.2,0,0.14,0.07,4.1,0.99,running");
  std::remove(path.c_str());
  EXPECT_THROW(WriteSeriesCsv(r, "/nonexistent-dir/x.csv"), std::runtime_error);
}

}  // namespace
}  // namespace swima::experiments
