// Per-cell accumulation of concentration samples: O(1) per sample, memory O(cells), so the
// regression downstream costs what the number of visited cells costs, not the sample count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swima/mapping/grid.h"

namespace swima::mapping {

// One reading: where the tracker saw the agent, when, and what the sensor said.
struct Sample {
  double x_m = 0.0;
  double y_m = 0.0;
  double time_s = 0.0;
  double value = 0.0;
};

// Sums over the samples that fell in one cell. Besides count, sum and sum of squares it
// keeps the sum of the sample positions: the regression places a cell's mean at the samples'
// centroid, not at the cell centre (on a plume flank the field changes by up to 0.2 across a
// 5 cm cell, twenty times the sensor noise, and a lane crosses a cell off-centre).
struct CellStats {
  std::uint32_t count = 0;
  double sum = 0.0;
  double sum_sq = 0.0;
  double sum_x_m = 0.0;
  double sum_y_m = 0.0;

  double Mean() const { return count > 0 ? sum / count : 0.0; }
  // Sample variance of the readings (population form, >= 0); 0 for fewer than 2 samples.
  double Variance() const;
  geom::Vec2 Centroid() const;
};

class SampleBins {
 public:
  explicit SampleBins(Grid grid);

  const Grid& grid() const { return grid_; }

  // Adds a sample to its cell. Returns false (and counts it) for a non-finite sample or one
  // outside the grid's bounding box. Samples in unmasked cells of the box are kept: they
  // are real readings next to an obstacle or the region's edge.
  bool Add(const Sample& sample);
  // Drops every sample (the counters too).
  void Clear();

  const CellStats& cell(std::size_t index) const { return cells_[index]; }
  const std::vector<CellStats>& cells() const { return cells_; }
  // Indices of the cells with at least one sample, in the order they were first visited.
  const std::vector<std::size_t>& visited() const { return visited_; }

  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected_outside() const { return rejected_outside_; }
  std::uint64_t rejected_non_finite() const { return rejected_non_finite_; }

 private:
  Grid grid_;
  std::vector<CellStats> cells_;
  std::vector<std::size_t> visited_;
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_outside_ = 0;
  std::uint64_t rejected_non_finite_ = 0;
};

}  // namespace swima::mapping
