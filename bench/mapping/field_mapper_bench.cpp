// The field mapper's cost, moved out of the unit suite (no test prints or asserts a time):
//   FullUpdate/<side mm>/<cell mm>: every cell of a square region visited (3 samples each),
//     every tile re-solved; cost against the visited cells.
//   IncrementalUpdate: what a mission's periodic update costs: after the lane survey of the
//     default 2.5 m x 1.7 m region, 3 s of 8 agents (30 samples each, 6.6 cm of track)
//     re-solve only the tiles around them.
#include <benchmark/benchmark.h>

#include <cstddef>

#include "swima/mapping/field_mapper.h"
#include "test_fields.h"

namespace swima::mapping {
namespace {

void FullUpdate(benchmark::State& state) {
  const double side_m = static_cast<double>(state.range(0)) / 1000.0;
  const double cell_m = static_cast<double>(state.range(1)) / 1000.0;
  const Grid grid = test::RectGrid(side_m, side_m, cell_m);
  FieldMapper mapper(grid);
  const test::PlumeField field = test::TwoPlumes();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const geom::Vec2 c = grid.CellCentre(i);
    for (int k = 0; k < 3; ++k) {
      const double dx = (k - 1) * 0.2 * cell_m;
      mapper.AddSample({c.x + dx, c.y, 0.0, field.At(c.x + dx, c.y)});
    }
  }
  mapper.Update();  // warm-up (allocations)
  UpdateReport r;
  for (auto _ : state) {
    mapper.MarkAllDirty();
    r = mapper.Update();
    benchmark::DoNotOptimize(r);
  }
  state.counters["visited_cells"] = static_cast<double>(r.visited_cells);
  state.counters["tiles"] = static_cast<double>(r.tiles_solved);
  state.counters["max_tile_basis"] = static_cast<double>(r.max_tile_basis);
  state.counters["max_tile_observations"] = static_cast<double>(r.max_tile_observations);
}
BENCHMARK(FullUpdate)
    ->Args({1600, 50})  // 32 x 32 = 1,024 cells
    ->Args({5000, 50})  // 100 x 100 = 10,000 cells
    ->Args({2000, 20})  // 100 x 100 = 10,000 cells in a smaller region
    ->Unit(benchmark::kMillisecond);

void IncrementalUpdate(benchmark::State& state) {
  const test::PlumeField field = test::TwoPlumes();
  const Grid grid = test::RectGrid(2.5, 1.7);
  FieldMapper mapper(grid);
  mapper.AddSamples(test::Lanes(field, test::LaneSurvey{}));
  mapper.Update();
  const double starts[8][2] = {{0.3, 0.3}, {0.9, 0.3}, {1.5, 0.3}, {2.1, 0.3},
                               {0.3, 1.3}, {0.9, 1.3}, {1.5, 1.3}, {2.1, 1.3}};
  std::size_t tiles = 0, updates = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (const auto& start : starts) {
      for (int k = 0; k < 30; ++k) {  // the agents keep moving along +x, 2.2 mm per sample
        const double x = start[0] + 0.0022 * static_cast<double>((30 * updates + k) % 150);
        mapper.AddSample({x, start[1], 0.1 * k, field.At(x, start[1])});
      }
    }
    state.ResumeTiming();
    const UpdateReport r = mapper.Update();
    tiles += r.tiles_solved;
    ++updates;
  }
  state.counters["tiles_resolved"] =
      static_cast<double>(tiles) / static_cast<double>(updates ? updates : 1);
  state.counters["tiles_total"] = static_cast<double>(mapper.tile_count());
  state.counters["visited_cells"] = static_cast<double>(mapper.bins().visited().size());
}
BENCHMARK(IncrementalUpdate)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swima::mapping

BENCHMARK_MAIN();
