#include "swima/mapping/field_mapper.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace swima::mapping {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("mapping::FieldMapper: " + what);
}

bool PositiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

MapperParams MakeDefaultMapperParams() {
  return MapperParams{};
}

// Buffers reused from tile to tile within one Update.
struct FieldMapper::Workspace {
  std::vector<int> local_of;  // basis rect slot -> local index (own functions last)
  Eigen::MatrixXd a;          // posterior precision of the weights (lower triangle)
  Eigen::VectorXd b_y, b_1;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd c;  // L22^-1
  Eigen::MatrixXd m;  // A^-1 on the own functions, = C' C (lower triangle)
  // one point's stencil
  std::vector<int> idx;
  std::vector<double> phi;
  std::vector<double> fx, fy;
};

FieldMapper::FieldMapper(Grid survey_grid, const MapperParams& params)
    : params_(params), bins_(std::move(survey_grid)) {
  const MapperParams& p = params_;
  Require(PositiveFinite(p.length_scale_m), "length_scale_m must be positive");
  Require(PositiveFinite(p.signal_variance), "signal_variance must be positive");
  Require(PositiveFinite(p.noise_std), "noise_std must be positive");
  Require(std::isfinite(p.nugget_std) && p.nugget_std >= 0.0, "nugget_std must be >= 0");
  Require(p.background_quantile >= 0.0 && p.background_quantile <= 1.0,
          "background_quantile must be in [0, 1]");
  Require(std::isfinite(p.prior_mean), "prior_mean must be finite");
  Require(PositiveFinite(p.basis_spacing) && p.basis_spacing <= 2.0,
          "basis_spacing must be in (0, 2]");
  Require(PositiveFinite(p.basis_cutoff) && p.basis_cutoff >= 1.5 && p.basis_cutoff <= 8.0,
          "basis_cutoff must be in [1.5, 8]");
  Require(PositiveFinite(p.tile_size_m), "tile_size_m must be positive");
  Require(std::isfinite(p.halo_length_scales) && p.halo_length_scales >= 0.0,
          "halo_length_scales must be >= 0");

  // basis: phi(r) = exp(-r^2 / (2 lb^2)) with lb = l / sqrt(2); on a lattice of spacing h,
  // sigma_w^2 sum_j phi_j(x) phi_j(x') -> sigma_w^2 pi lb^2 / h^2 exp(-|x - x'|^2 / (2 l^2))
  basis_width_m_ = p.length_scale_m / std::sqrt(2.0);
  basis_spacing_m_ = p.basis_spacing * basis_width_m_;
  basis_cutoff_m_ = p.basis_cutoff * basis_width_m_;
  weight_variance_ = p.signal_variance * basis_spacing_m_ * basis_spacing_m_ /
                     (std::numbers::pi * basis_width_m_ * basis_width_m_);

  MakeTiles();
  const std::size_t n = grid().size();
  mean_y_.assign(n, 0.0);
  mean_1_.assign(n, 0.0);
  estimate_.mean.assign(n, p.prior_mean);
  estimate_.variance.assign(n, p.signal_variance);
  estimate_.background = p.prior_mean;
}

void FieldMapper::MakeTiles() {
  const Grid& g = grid();
  const double cell = g.cell_m();
  const int want = std::max(1, static_cast<int>(std::lround(params_.tile_size_m / cell)));
  // balance: as many tiles as tile_size_m asks for, cut evenly
  tiles_x_ = (g.nx() + want - 1) / want;
  tiles_y_ = (g.ny() + want - 1) / want;
  tile_cells_x_ = (g.nx() + tiles_x_ - 1) / tiles_x_;
  tile_cells_y_ = (g.ny() + tiles_y_ - 1) / tiles_y_;
  tiles_x_ = (g.nx() + tile_cells_x_ - 1) / tile_cells_x_;
  tiles_y_ = (g.ny() + tile_cells_y_ - 1) / tile_cells_y_;
  halo_cells_ =
      static_cast<int>(std::ceil(params_.halo_length_scales * params_.length_scale_m / cell));

  const double h = basis_spacing_m_;
  const double rc = basis_cutoff_m_;
  // lattice indices of the basis functions within the cutoff of [lo_m, hi_m] (offset from the
  // origin)
  auto lattice_range = [&](double lo_m, double hi_m, int& first, int& last) {
    first = static_cast<int>(std::ceil((lo_m - rc) / h));
    last = static_cast<int>(std::floor((hi_m + rc) / h));
  };
  tiles_.clear();
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      Tile t;
      t.interior = {tx * tile_cells_x_, ty * tile_cells_y_,
                    std::min(g.nx(), (tx + 1) * tile_cells_x_),
                    std::min(g.ny(), (ty + 1) * tile_cells_y_)};
      t.window = {std::max(0, t.interior.x0 - halo_cells_),
                  std::max(0, t.interior.y0 - halo_cells_),
                  std::min(g.nx(), t.interior.x1 + halo_cells_),
                  std::min(g.ny(), t.interior.y1 + halo_cells_)};
      lattice_range(t.window.x0 * cell, t.window.x1 * cell, t.basis.a0, t.basis.a1);
      lattice_range(t.window.y0 * cell, t.window.y1 * cell, t.basis.b0, t.basis.b1);
      lattice_range(t.interior.x0 * cell, t.interior.x1 * cell, t.own.a0, t.own.a1);
      lattice_range(t.interior.y0 * cell, t.interior.y1 * cell, t.own.b0, t.own.b1);
      tiles_.push_back(t);
    }
  }
  dirty_.assign(tiles_.size(), 1);
}

bool FieldMapper::AddSample(const Sample& sample) {
  if (!bins_.Add(sample)) return false;
  // the tiles whose window holds this cell: their interior meets [ix - halo, ix + halo]
  const Grid& g = grid();
  const int ix = std::clamp(g.ColumnOf(sample.x_m), 0, g.nx() - 1);
  const int iy = std::clamp(g.RowOf(sample.y_m), 0, g.ny() - 1);
  const int tx0 = std::max(0, ix - halo_cells_) / tile_cells_x_;
  const int tx1 = std::min(g.nx() - 1, ix + halo_cells_) / tile_cells_x_;
  const int ty0 = std::max(0, iy - halo_cells_) / tile_cells_y_;
  const int ty1 = std::min(g.ny() - 1, iy + halo_cells_) / tile_cells_y_;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) dirty_[static_cast<std::size_t>(ty * tiles_x_ + tx)] = 1;
  }
  return true;
}

std::size_t FieldMapper::AddSamples(std::span<const Sample> samples) {
  std::size_t accepted = 0;
  for (const Sample& s : samples) accepted += AddSample(s) ? 1 : 0;
  return accepted;
}

void FieldMapper::MarkAllDirty() {
  std::fill(dirty_.begin(), dirty_.end(), 1);
}

void FieldMapper::Reset() {
  bins_.Clear();
  MarkAllDirty();
}

double FieldMapper::BackgroundEstimate() const {
  const std::vector<std::size_t>& visited = bins_.visited();
  if (visited.empty()) return params_.prior_mean;
  std::vector<double> means;
  means.reserve(visited.size());
  for (std::size_t i : visited) means.push_back(bins_.cell(i).Mean());
  const auto k = static_cast<std::size_t>(
      std::floor(params_.background_quantile * static_cast<double>(means.size() - 1)));
  std::nth_element(means.begin(), means.begin() + static_cast<std::ptrdiff_t>(k), means.end());
  return means[k];
}

UpdateReport FieldMapper::Update() {
  UpdateReport report;
  report.tiles_total = tiles_.size();
  report.visited_cells = bins_.visited().size();
  std::vector<std::size_t> dirty_tiles;
  for (std::size_t t = 0; t < tiles_.size(); ++t) {
    if (dirty_[t]) dirty_tiles.push_back(t);
  }
  // each tile writes only its own interior cells and reads the bins: the tiles are shared
  // out over the threads, each with its own workspace and report, merged after
  unsigned threads = params_.threads != 0 ? params_.threads : std::thread::hardware_concurrency();
  threads = std::clamp<unsigned>(
      threads, 1u, static_cast<unsigned>(std::max<std::size_t>(1, dirty_tiles.size())));
  std::vector<UpdateReport> part(threads);
  std::vector<std::exception_ptr> failed(threads);
  std::atomic<std::size_t> next{0};
  auto worker = [&](unsigned w) {
    try {
      Workspace work;
      for (std::size_t i = next++; i < dirty_tiles.size(); i = next++)
        SolveTile(tiles_[dirty_tiles[i]], work, part[w]);
    } catch (...) {  // e.g. std::bad_alloc: to the caller, once the other threads are done
      failed[w] = std::current_exception();
      next = dirty_tiles.size();
    }
  };
  std::vector<std::thread> team;
  for (unsigned w = 1; w < threads; ++w) team.emplace_back(worker, w);
  worker(0);
  for (auto& th : team) th.join();
  for (const auto& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  for (const UpdateReport& r : part) {
    report.tiles_solved += r.tiles_solved;
    report.tiles_prior += r.tiles_prior;
    report.tiles_failed += r.tiles_failed;
    report.max_tile_basis = std::max(report.max_tile_basis, r.max_tile_basis);
    report.max_tile_observations = std::max(report.max_tile_observations, r.max_tile_observations);
  }
  for (std::size_t t : dirty_tiles) dirty_[t] = 0;
  // the constant mean, then mean = mu + phi' A^-1 Phi' Lambda^-1 (y - mu 1)
  const double mu = BackgroundEstimate();
  for (std::size_t i = 0; i < estimate_.mean.size(); ++i) {
    estimate_.mean[i] = mu + mean_y_[i] - mu * mean_1_[i];
  }
  estimate_.background = mu;
  report.background = mu;
  return report;
}

void FieldMapper::SolveTile(const Tile& tile, Workspace& work, UpdateReport& report) {
  const Grid& g = grid();
  const double ox = g.origin_x_m();
  const double oy = g.origin_y_m();
  const double h = basis_spacing_m_;
  const double rc2 = basis_cutoff_m_ * basis_cutoff_m_;
  const double inv_2lb2 = 1.0 / (2.0 * basis_width_m_ * basis_width_m_);
  const BasisRect& br = tile.basis;
  const int na = br.a1 - br.a0 + 1;
  const int nb = br.b1 - br.b0 + 1;
  const auto slot = [&](int a, int b) {
    return static_cast<std::size_t>((b - br.b0) * na + (a - br.a0));
  };

  // local numbering: the functions outside `own` first, `own` last (for the L22 block)
  const BasisRect& own = tile.own;
  const int n_own = (own.a1 - own.a0 + 1) * (own.b1 - own.b0 + 1);
  const int n_basis = na * nb;
  const int n_other = n_basis - n_own;
  work.local_of.assign(static_cast<std::size_t>(n_basis), 0);
  {
    int next_other = 0;
    int next_own = n_other;
    for (int b = br.b0; b <= br.b1; ++b) {
      for (int a = br.a0; a <= br.a1; ++a) {
        const bool is_own = a >= own.a0 && a <= own.a1 && b >= own.b0 && b <= own.b1;
        work.local_of[slot(a, b)] = is_own ? next_own++ : next_other++;
      }
    }
  }

  // the stencil of a point: basis functions within the cutoff, phi = exp(-r^2 / (2 lb^2))
  const auto stencil = [&](geom::Vec2 p) {
    work.idx.clear();
    work.phi.clear();
    const double px = p.x - ox;
    const double py = p.y - oy;
    const int a0 = std::max(br.a0, static_cast<int>(std::ceil((px - basis_cutoff_m_) / h)));
    const int a1 = std::min(br.a1, static_cast<int>(std::floor((px + basis_cutoff_m_) / h)));
    const int b0 = std::max(br.b0, static_cast<int>(std::ceil((py - basis_cutoff_m_) / h)));
    const int b1 = std::min(br.b1, static_cast<int>(std::floor((py + basis_cutoff_m_) / h)));
    work.fx.resize(static_cast<std::size_t>(std::max(0, a1 - a0 + 1)));
    for (int a = a0; a <= a1; ++a) {
      const double d = px - a * h;
      work.fx[static_cast<std::size_t>(a - a0)] = d * d;
    }
    for (int b = b0; b <= b1; ++b) {
      const double dy = py - b * h;
      const double dy2 = dy * dy;
      for (int a = a0; a <= a1; ++a) {
        const double r2 = work.fx[static_cast<std::size_t>(a - a0)] + dy2;
        if (r2 > rc2) continue;
        work.idx.push_back(work.local_of[slot(a, b)]);
        work.phi.push_back(std::exp(-r2 * inv_2lb2));
      }
    }
  };

  // observations of the window: Lambda_i = noise^2 / n_i + nugget^2
  const double noise_var = params_.noise_std * params_.noise_std;
  const double nugget_var = params_.nugget_std * params_.nugget_std;
  bool window_has_data = false;
  for (int iy = tile.window.y0; iy < tile.window.y1 && !window_has_data; ++iy) {
    for (int ix = tile.window.x0; ix < tile.window.x1 && !window_has_data; ++ix) {
      window_has_data = bins_.cell(g.Index(ix, iy)).count > 0;
    }
  }

  const CellRect& in = tile.interior;
  if (!window_has_data) {
    // no data: the prior, sigma_w^2 sum_j phi_j^2, mean terms zero
    for (int iy = in.y0; iy < in.y1; ++iy) {
      for (int ix = in.x0; ix < in.x1; ++ix) {
        const std::size_t c = g.Index(ix, iy);
        stencil(g.CellCentre(ix, iy));
        double s = 0.0;
        for (double v : work.phi) s += v * v;
        mean_y_[c] = 0.0;
        mean_1_[c] = 0.0;
        estimate_.variance[c] = weight_variance_ * s;
      }
    }
    ++report.tiles_prior;
    return;
  }

  // A = Phi' Lambda^-1 Phi + I / sigma_w^2 (lower triangle), b = Phi' Lambda^-1 (y, 1)
  const auto m = static_cast<Eigen::Index>(n_basis);
  work.a.setZero(m, m);
  work.b_y.setZero(m);
  work.b_1.setZero(m);
  std::size_t n_obs = 0;
  for (int iy = tile.window.y0; iy < tile.window.y1; ++iy) {
    for (int ix = tile.window.x0; ix < tile.window.x1; ++ix) {
      const CellStats& cs = bins_.cell(g.Index(ix, iy));
      if (cs.count == 0) continue;
      ++n_obs;
      const double w = 1.0 / (noise_var / cs.count + nugget_var);
      const double y = cs.Mean();
      stencil(params_.use_sample_centroid ? cs.Centroid() : g.CellCentre(ix, iy));
      const std::size_t k = work.idx.size();
      for (std::size_t p = 0; p < k; ++p) {
        const int ip = work.idx[p];
        const double wp = w * work.phi[p];
        work.b_y(ip) += wp * y;
        work.b_1(ip) += wp;
        for (std::size_t q = 0; q < k; ++q) {
          const int iq = work.idx[q];
          if (iq <= ip) work.a(ip, iq) += wp * work.phi[q];
        }
      }
    }
  }
  work.a.diagonal().array() += 1.0 / weight_variance_;
  report.max_tile_basis = std::max(report.max_tile_basis, static_cast<std::size_t>(n_basis));
  report.max_tile_observations = std::max(report.max_tile_observations, n_obs);

  work.llt.compute(work.a);
  if (work.llt.info() != Eigen::Success) {
    ++report.tiles_failed;
    return;
  }
  const Eigen::VectorXd w_y = work.llt.solve(work.b_y);
  const Eigen::VectorXd w_1 = work.llt.solve(work.b_1);

  // A^-1 on the own functions: L22^-T L22^-1
  const auto s = static_cast<Eigen::Index>(n_own);
  work.c.setIdentity(s, s);
  work.llt.matrixLLT().bottomRightCorner(s, s).triangularView<Eigen::Lower>().solveInPlace(work.c);
  work.m.setZero(s, s);
  work.m.selfadjointView<Eigen::Lower>().rankUpdate(work.c.transpose());

  // every interior cell: mean terms phi' w, variance phi' A^-1 phi
  for (int iy = in.y0; iy < in.y1; ++iy) {
    for (int ix = in.x0; ix < in.x1; ++ix) {
      const std::size_t c = g.Index(ix, iy);
      stencil(g.CellCentre(ix, iy));
      const std::size_t k = work.idx.size();
      double my = 0.0, m1 = 0.0, var = 0.0;
      for (std::size_t p = 0; p < k; ++p) {
        const int ip = work.idx[p];
        my += work.phi[p] * w_y(ip);
        m1 += work.phi[p] * w_1(ip);
        const Eigen::Index jp = ip - n_other;
        double row = 0.0;
        for (std::size_t q = 0; q < k; ++q) {
          const Eigen::Index jq = work.idx[q] - n_other;
          row += work.phi[q] * (jp >= jq ? work.m(jp, jq) : work.m(jq, jp));
        }
        var += work.phi[p] * row;
      }
      mean_y_[c] = my;
      mean_1_[c] = m1;
      estimate_.variance[c] = std::max(0.0, var);
    }
  }
  ++report.tiles_solved;
}

}  // namespace swima::mapping
