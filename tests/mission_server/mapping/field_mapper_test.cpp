#include "swima/mapping/field_mapper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "swima/mapping/metrics.h"
#include "swima/mapping/sources.h"
#include "test_fields.h"

namespace swima::mapping {
namespace {

using test::Lanes;
using test::LaneSurvey;
using test::RectGrid;
using test::TruthOn;
using test::TwoPlumes;

struct Recovery {
  double rmse = 0, nrmse = 0;
  std::vector<double> source_errors_m;
  std::vector<SourceEstimate> sources;
  UpdateReport report;
};

Recovery Recover(const LaneSurvey& survey, const MapperParams& params = MakeDefaultMapperParams()) {
  const test::PlumeField field = TwoPlumes();
  const Grid grid = RectGrid(survey.width_m, survey.height_m);
  FieldMapper mapper(grid, params);
  const std::vector<Sample> samples = Lanes(field, survey);
  EXPECT_EQ(mapper.AddSamples(samples), samples.size());
  Recovery r;
  r.report = mapper.Update();
  const std::vector<double> truth = TruthOn(grid, field);
  r.rmse = Rmse(grid, mapper.estimate().mean, truth);
  r.nrmse = NormalisedRmse(grid, mapper.estimate().mean, truth);
  r.sources = EstimateSources(grid, mapper.estimate());
  const std::vector<geom::Vec2> true_sources = field.Sources();
  r.source_errors_m = SourceErrors(true_sources, r.sources);
  return r;
}

void Print(const char* what, const Recovery& r) {
  std::printf("[mapping] %s: rmse %.4f, nrmse %.4f, source errors", what, r.rmse, r.nrmse);
  for (double e : r.source_errors_m) std::printf(" %.4f m", e);
  std::printf(", %zu estimates", r.sources.size());
  for (const SourceEstimate& s : r.sources) {
    std::printf(" (%.3f, %.3f) strength %.3f spread %.3f;", s.x_m, s.y_m, s.strength, s.spread_m);
  }
  std::printf(" background %.4f, %zu visited cells, %zu tiles\n", r.report.background,
              r.report.visited_cells, r.report.tiles_solved);
}

TEST(FieldMapper, NoSamplesGivesThePriorEverywhere) {
  const Grid grid = RectGrid(2.5, 1.7);
  MapperParams params;
  params.prior_mean = 0.3;
  FieldMapper mapper(grid, params);
  const UpdateReport report = mapper.Update();
  EXPECT_EQ(report.visited_cells, 0U);
  EXPECT_EQ(report.tiles_prior, report.tiles_total);
  double worst = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_DOUBLE_EQ(mapper.estimate().mean[i], 0.3);
    worst = std::max(worst, std::abs(mapper.estimate().variance[i] / params.signal_variance - 1));
  }
  std::printf("[mapping] prior variance: worst relative deviation %.2e\n", worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(FieldMapper, FarFromTheDataTheVarianceReturnsToThePrior) {
  // samples only in the left 0.5 m of a 3 m strip: cells 2 m away see the prior
  const Grid grid = RectGrid(3.0, 1.0);
  FieldMapper mapper(grid);
  for (double x = 0.01; x < 0.5; x += 0.004) {
    for (double y = 0.01; y < 1.0; y += 0.04) mapper.AddSample({x, y, 0.0, 0.5});
  }
  mapper.Update();
  const auto& est = mapper.estimate();
  const std::size_t near = *grid.CellAt({0.25, 0.5});
  const std::size_t far = *grid.CellAt({2.8, 0.5});
  EXPECT_LT(est.variance[near], 1e-3 * mapper.prior_variance());
  EXPECT_NEAR(est.variance[far], mapper.prior_variance(), 1e-3 * mapper.prior_variance());
  EXPECT_NEAR(est.mean[near], 0.5, 0.01);
  EXPECT_NEAR(est.mean[far], est.background, 1e-3);
}

TEST(FieldMapper, RecoversTwoPlumesFromBoustrophedonLanes) {
  LaneSurvey survey;  // 2.5 x 1.7 m, lanes 0.12 m apart, a sample every 2 mm, noise 0.01
  const Recovery r = Recover(survey);
  Print("two plumes, lanes 0.12 m, noise 0.01", r);
  EXPECT_LE(r.nrmse, 0.1);
  ASSERT_EQ(r.source_errors_m.size(), 2U);
  EXPECT_LE(r.source_errors_m[0], 0.1);
  EXPECT_LE(r.source_errors_m[1], 0.1);
  ASSERT_GE(r.sources.size(), 2U);
  EXPECT_NEAR(r.sources[0].strength, 1.0, 0.15);  // the stronger source first
  EXPECT_NEAR(r.report.background, 0.1, 0.05);
}

TEST(FieldMapper, RecoversTwoPlumesWithTrackerNoiseAndSensorLag) {
  LaneSurvey survey;
  survey.tracker_noise_m = 0.002;
  survey.lag_s = 0.5;
  const Recovery r = Recover(survey);
  Print("two plumes, tracker 2 mm, lag 0.5 s", r);
  EXPECT_LE(r.nrmse, 0.1);
  ASSERT_EQ(r.source_errors_m.size(), 2U);
  EXPECT_LE(r.source_errors_m[0], 0.1);
  EXPECT_LE(r.source_errors_m[1], 0.1);
}

TEST(FieldMapper, SampleCentroidsBeatCellCentres) {
  LaneSurvey survey;
  MapperParams centres;
  centres.use_sample_centroid = false;
  const Recovery with = Recover(survey);
  const Recovery without = Recover(survey, centres);
  Print("observations at cell centres", without);
  EXPECT_LT(with.rmse, without.rmse);
}

// The local solves against one solve over the whole region: the largest mean difference,
// absolute and in posterior standard deviations, and the largest sd difference.
struct TileAgreement {
  double mean_diff = 0.0, mean_diff_in_sd = 0.0, sd_diff = 0.0;
};

TileAgreement CompareTiledWithGlobal(double lane_spacing_m) {
  LaneSurvey survey;
  survey.lane_spacing_m = lane_spacing_m;
  const test::PlumeField field = TwoPlumes();
  const Grid grid = RectGrid(2.5, 1.7);
  const std::vector<Sample> samples = Lanes(field, survey);
  MapperParams one_tile;
  one_tile.tile_size_m = 10.0;
  FieldMapper tiled(grid);
  FieldMapper global(grid, one_tile);
  tiled.AddSamples(samples);
  global.AddSamples(samples);
  const UpdateReport rt = tiled.Update();
  const UpdateReport rg = global.Update();
  EXPECT_EQ(rt.tiles_solved, 6U);
  EXPECT_EQ(rg.tiles_solved, 1U);
  TileAgreement a;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double d = std::abs(tiled.estimate().mean[i] - global.estimate().mean[i]);
    const double sd = std::sqrt(global.estimate().variance[i]);
    a.mean_diff = std::max(a.mean_diff, d);
    a.mean_diff_in_sd = std::max(a.mean_diff_in_sd, d / sd);
    a.sd_diff = std::max(a.sd_diff, std::abs(std::sqrt(tiled.estimate().variance[i]) - sd));
  }
  std::printf(
      "[mapping] lanes %.2f m: %zu tiles (largest %zu basis functions) vs one tile (%zu): "
      "max |mean diff| %.2e (%.3f sd), max |sd diff| %.2e\n",
      lane_spacing_m, rt.tiles_solved, rt.max_tile_basis, rg.max_tile_basis, a.mean_diff,
      a.mean_diff_in_sd, a.sd_diff);
  return a;
}

TEST(FieldMapper, TilesAgreeWithOneBigTile) {
  const TileAgreement dense = CompareTiledWithGlobal(0.12);
  EXPECT_LT(dense.mean_diff, 5e-3);  // well below the sensor noise
  EXPECT_LT(dense.sd_diff, 5e-3);
  // lanes 1.6 length scales apart: larger differences, but only where the map is unsure
  const TileAgreement sparse = CompareTiledWithGlobal(0.24);
  EXPECT_LT(sparse.mean_diff_in_sd, 0.2);
  EXPECT_LT(sparse.sd_diff, 5e-3);
}

TEST(FieldMapper, UpdateResolvesOnlyTilesThatReceivedSamples) {
  const Grid grid = RectGrid(4.0, 4.0);
  FieldMapper mapper(grid);
  UpdateReport r = mapper.Update();
  EXPECT_EQ(r.tiles_prior, r.tiles_total);
  EXPECT_EQ(r.tiles_total, 16U);
  r = mapper.Update();
  EXPECT_EQ(r.tiles_solved + r.tiles_prior, 0U);
  mapper.AddSample({0.5, 0.5, 0.0, 1.0});  // deep inside the first tile
  r = mapper.Update();
  EXPECT_EQ(r.tiles_solved, 1U);
  mapper.AddSample({1.0, 1.0, 0.0, 1.0});  // on a corner: four windows
  r = mapper.Update();
  EXPECT_EQ(r.tiles_solved, 4U);
  mapper.MarkAllDirty();
  r = mapper.Update();
  EXPECT_EQ(r.tiles_solved + r.tiles_prior, r.tiles_total);
  mapper.Reset();
  r = mapper.Update();
  EXPECT_EQ(r.tiles_prior, r.tiles_total);
  EXPECT_NEAR(mapper.estimate().variance[grid.Index(10, 10)], mapper.prior_variance(), 1e-3);
}

TEST(FieldMapper, ThreadsGiveTheSameMapAsOne) {
  const test::PlumeField field = TwoPlumes();
  const Grid grid = RectGrid(4.0, 3.0);  // 12 tiles
  const std::vector<Sample> samples = Lanes(field, LaneSurvey{.width_m = 4.0, .height_m = 3.0});
  std::vector<FieldEstimate> maps;
  std::vector<UpdateReport> reports;
  for (unsigned threads : {1u, 2u, 5u}) {
    MapperParams p = MakeDefaultMapperParams();
    p.threads = threads;
    FieldMapper mapper(grid, p);
    mapper.AddSamples(samples);
    reports.push_back(mapper.Update());
    maps.push_back(mapper.estimate());
  }
  ASSERT_GT(reports[0].tiles_solved, 8u);  // 12 tiles: 5 threads get 2-3 each
  for (size_t k = 1; k < maps.size(); ++k) {
    EXPECT_EQ(maps[k].mean, maps[0].mean);  // bit for bit: each tile is solved alone
    EXPECT_EQ(maps[k].variance, maps[0].variance);
    EXPECT_EQ(reports[k].tiles_solved, reports[0].tiles_solved);
    EXPECT_EQ(reports[k].max_tile_basis, reports[0].max_tile_basis);
  }
}

TEST(FieldMapper, RejectsBadParameters) {
  const Grid grid = RectGrid(1.0, 1.0);
  MapperParams p;
  p.length_scale_m = 0.0;
  EXPECT_THROW(FieldMapper(grid, p), std::invalid_argument);
  p = {};
  p.background_quantile = 1.5;
  EXPECT_THROW(FieldMapper(grid, p), std::invalid_argument);
  p = {};
  p.noise_std = -1.0;
  EXPECT_THROW(FieldMapper(grid, p), std::invalid_argument);
  p = {};
  p.basis_spacing = 3.0;
  EXPECT_THROW(FieldMapper(grid, p), std::invalid_argument);
}

// Every cell of a square region visited, a few samples each: a full Update solves every tile
// and sees every cell (its cost is bench/mapping's FullUpdate).
TEST(FieldMapper, FullUpdateSeesEveryVisitedCell) {
  const double cell_m = 0.05;
  const Grid grid = RectGrid(1.6, 1.6, cell_m);  // 32 x 32 = 1,024 cells
  FieldMapper mapper(grid);
  test::PlumeField field = TwoPlumes();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const geom::Vec2 c = grid.CellCentre(i);
    for (int k = 0; k < 3; ++k) {
      const double dx = (k - 1) * 0.2 * cell_m;
      mapper.AddSample({c.x + dx, c.y, 0.0, field.At(c.x + dx, c.y)});
    }
  }
  mapper.Update();
  mapper.MarkAllDirty();
  const UpdateReport r = mapper.Update();
  EXPECT_EQ(r.visited_cells, grid.size());
  EXPECT_EQ(r.tiles_solved, r.tiles_total);
  EXPECT_EQ(r.tiles_failed, 0U);
}

// A mission's periodic update: after the lane survey, 3 s of 8 agents (30 samples each, 6.6 cm
// of track) re-solve only the tiles around them (its cost is bench/mapping's
// IncrementalUpdate).
TEST(FieldMapper, IncrementalUpdateResolvesTilesAroundTheAgents) {
  const test::PlumeField field = TwoPlumes();
  const Grid grid = RectGrid(2.5, 1.7);
  FieldMapper mapper(grid);
  mapper.AddSamples(Lanes(field, LaneSurvey{}));
  mapper.Update();
  const double starts[8][2] = {{0.3, 0.3}, {0.9, 0.3}, {1.5, 0.3}, {2.1, 0.3},
                               {0.3, 1.3}, {0.9, 1.3}, {1.5, 1.3}, {2.1, 1.3}};
  for (int u = 0; u < 5; ++u) {
    for (const auto& start : starts) {
      for (int k = 0; k < 30; ++k) {
        const double x = start[0] + 0.0022 * (30 * u + k);
        mapper.AddSample({x, start[1], 0.1 * k, field.At(x, start[1])});
      }
    }
    const UpdateReport r = mapper.Update();
    EXPECT_GE(r.tiles_solved, 1U);
    EXPECT_LE(r.tiles_solved, r.tiles_total);
    EXPECT_EQ(r.tiles_failed, 0U);
  }
}

}  // namespace
}  // namespace swima::mapping
