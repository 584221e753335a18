// The pollution mapper: binned samples -> Gaussian-process posterior mean and variance at
// every grid cell.
//
// Model: c(x) = mu + f(x), mu a constant (a robust background estimate: a low quantile of the
// visited cells' means), f a zero-mean GP with a squared-exponential kernel
// k(x, x') = signal_variance * exp(-|x - x'|^2 / (2 length_scale^2)). Each visited cell is one
// observation: its samples' mean, at their centroid, with noise variance
// noise_std^2 / count + nugget_std^2 (the nugget stands for what binning, the tracker's 2 mm
// and the sensor's lag leave).
//
// Approximation (scales with the area and the number of visited cells, not with the samples):
// 1. Process convolution on inducing points. f = sum_j w_j phi_j(x), with Gaussian basis
//    functions phi_j of width length_scale / sqrt(2) on a square lattice of that spacing and
//    w ~ N(0, sigma_w^2 I). Its kernel is the SE kernel above (prior variance exact to 2e-4
//    between lattice points), so the GP is exact for it; unlike subset-of-regressors with
//    K_uu^-1 the posterior precision A = Phi' Lambda^-1 Phi + I / sigma_w^2 is well
//    conditioned and the basis can be truncated at basis_cutoff widths (each observation
//    touches about 38 basis functions).
// 2. Local solves on tiles. The grid is cut into tiles of about tile_size_m; a tile uses the
//    observations within halo_length_scales * length_scale of it and the basis functions
//    that reach them, one dense Cholesky per tile (about 600 basis functions for a 1 m tile at
//    the default 0.15 m length scale). The variance needs only the block of A^-1 on the basis
//    functions that reach the tile's own cells: ordered last, it is L22^-T L22^-1.
// Update() re-solves only the tiles whose window received samples since the last update, on
// MapperParams::threads threads; a change of the background estimate alone costs O(cells).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "swima/mapping/grid.h"
#include "swima/mapping/sample_bins.h"

namespace swima::mapping {

struct MapperParams {
  // the GP
  double length_scale_m = 0.15;      // plumes spread 0.15-0.3 m
  double signal_variance = 0.25;     // prior std 0.5 about the background (strengths ~1)
  double noise_std = 0.01;           // the sensor's per-sample noise
  double nugget_std = 0.005;         // per-cell model error
  double background_quantile = 0.1;  // mu = this quantile of the visited cells' means
  double prior_mean = 0.0;           // mu before the first sample
  bool use_sample_centroid = true;   // false: observations at cell centres

  // the approximation
  // lattice spacing / basis width: 1.0 keeps the prior variance within 2e-4 of
  // signal_variance; 1.25 (ripple 0.7 %) is 3-5x faster at the same map error
  double basis_spacing = 1.0;
  double basis_cutoff = 3.5;  // basis functions are zero beyond this many widths
  double tile_size_m = 1.0;
  double halo_length_scales = 3.0;  // data window around a tile, in length scales
  // threads for Update's tile solves (tiles are independent, so the map is the same for any
  // count); 0: one per core
  unsigned threads = 0;
};

// The defaults above, for a pond a few metres across and plumes of strength ~1.
MapperParams MakeDefaultMapperParams();

// The posterior on the grid: values for every cell of the bounding box (index as Grid);
// only masked cells belong to the survey.
struct FieldEstimate {
  std::vector<double> mean;
  std::vector<double> variance;  // of the field itself (the sensor noise not added)
  double background = 0.0;       // the constant mean mu
};

struct UpdateReport {
  std::size_t visited_cells = 0;  // observations in the regression
  std::size_t tiles_total = 0;
  std::size_t tiles_solved = 0;    // tiles re-solved with a Cholesky factorisation
  std::size_t tiles_prior = 0;     // tiles re-set to the prior (no data in their window)
  std::size_t tiles_failed = 0;    // factorisation failed (kept their previous values)
  std::size_t max_tile_basis = 0;  // largest system solved
  std::size_t max_tile_observations = 0;
  double background = 0.0;
};

class FieldMapper {
 public:
  // Throws std::invalid_argument for a non-positive or non-finite parameter, a quantile
  // outside [0, 1] or basis_spacing above 2.
  explicit FieldMapper(Grid grid, const MapperParams& params = MakeDefaultMapperParams());

  // O(1): bins the sample and marks the tiles whose window holds its cell. Returns false for
  // a sample the bins reject (see SampleBins::Add).
  bool AddSample(const Sample& sample);
  std::size_t AddSamples(std::span<const Sample> samples);  // returns the number accepted

  // Re-solves the tiles that received data and recomputes the posterior mean everywhere.
  UpdateReport Update();
  // Marks every tile for the next Update (a full re-solve, e.g. to time one).
  void MarkAllDirty();
  // Drops all samples; the next Update returns the prior.
  void Reset();

  const Grid& grid() const { return bins_.grid(); }
  const MapperParams& params() const { return params_; }
  const SampleBins& bins() const { return bins_; }
  const FieldEstimate& estimate() const { return estimate_; }
  double prior_variance() const { return params_.signal_variance; }
  std::size_t tile_count() const { return tiles_.size(); }

 private:
  struct CellRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  };
  struct BasisRect {
    int a0 = 0, b0 = 0, a1 = 0, b1 = 0;  // [a0, a1] x [b0, b1], lattice indices
  };
  struct Tile {
    CellRect interior;  // the cells this tile predicts
    CellRect window;    // the cells whose observations it uses
    BasisRect basis;    // every basis function an observation of the window touches
    BasisRect own;      // those that touch the interior's cells (ordered last)
  };
  struct Workspace;

  void MakeTiles();
  void SolveTile(const Tile& tile, Workspace& work, UpdateReport& report);
  double BackgroundEstimate() const;

  MapperParams params_;
  SampleBins bins_;
  // basis lattice: u_ab = (origin_x + a h, origin_y + b h)
  double basis_width_m_ = 0.0;
  double basis_spacing_m_ = 0.0;
  double basis_cutoff_m_ = 0.0;
  double weight_variance_ = 0.0;  // sigma_w^2
  int tile_cells_x_ = 1, tile_cells_y_ = 1, tiles_x_ = 1, tiles_y_ = 1, halo_cells_ = 0;
  std::vector<Tile> tiles_;
  std::vector<std::uint8_t> dirty_;
  // per cell: phi' A^-1 Phi' Lambda^-1 y and phi' A^-1 Phi' Lambda^-1 1, so that
  // mean = mu + mean_y - mu * mean_1 for any mu
  std::vector<double> mean_y_, mean_1_;
  FieldEstimate estimate_;
};

}  // namespace swima::mapping
