// Survey metrics against the pond's truth: map error, coverage, source localisation.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "swima/mapping/grid.h"
#include "swima/mapping/sample_bins.h"
#include "swima/mapping/sources.h"

namespace swima::mapping {

// Root-mean-square of estimate - truth over the masked cells; both hold one value per grid
// cell (index as Grid). NaN when no cell is masked. Throws std::invalid_argument on a size
// mismatch.
double Rmse(const Grid& grid, std::span<const double> estimate, std::span<const double> truth);
// Rmse / (max(truth) - min(truth)) over the masked cells; NaN when the truth is flat.
double NormalisedRmse(const Grid& grid, std::span<const double> estimate,
                      std::span<const double> truth);

// Which masked cells have a sample position within swath_m / 2 of their centre. O(1) per
// position for a swath of a few cells (it stamps a disc of cells).
class CoverageMap {
 public:
  // Throws std::invalid_argument when swath_m is negative or not finite.
  CoverageMap(Grid grid, double swath_m);
  void Add(geom::Vec2 position);
  // covered masked cells / masked cells (NaN without masked cells)
  double Fraction() const;
  bool Covered(std::size_t index) const { return covered_[index] != 0; }
  double swath_m() const { return swath_m_; }

 private:
  Grid grid_;
  double swath_m_;
  std::vector<std::uint8_t> covered_;
  std::size_t covered_masked_ = 0;
};

double CoverageFraction(const Grid& grid, std::span<const geom::Vec2> positions, double swath_m);
double CoverageFraction(const Grid& grid, std::span<const Sample> samples, double swath_m);

// For each true source, the distance to the nearest estimate (infinity without estimates).
std::vector<double> SourceErrors(std::span<const geom::Vec2> true_sources,
                                 std::span<const SourceEstimate> estimates);

struct MapMetrics {
  double rmse = 0.0;
  double normalised_rmse = 0.0;
  double coverage_fraction = 0.0;
  std::vector<double> source_errors_m;
};

MapMetrics ComputeMetrics(const Grid& grid, std::span<const double> estimate,
                          std::span<const double> truth, const CoverageMap& coverage,
                          std::span<const geom::Vec2> true_sources,
                          std::span<const SourceEstimate> estimates);

}  // namespace swima::mapping
